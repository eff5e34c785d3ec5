// Editing never waits for a run: a thousand random edits (parameters, links, blocks, undo and
// redo) while the Designer runs the net continuously, and the same edits made in a second
// Designer that never runs. Both end with the same net, and the outputs the first one shows are
// those of that net computed afresh.

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <memory>
#include <random>

#include "GuiTestMain.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "NetScene.h"
#include "RunController.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Executor.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;

namespace {

// Two constants, then a chain of adders: add3 = c1 + bias, add4 = add3 + bias, ...
QByteArray chainNet() {
  QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Constant" name="c1" x="0" y="0"><param name="value">1</param></block>
  <block id="2" type="Test/Constant" name="c2" x="0" y="150"><param name="value">2</param></block>
)";
  for (int i = 3; i <= 8; ++i)
    net += "  <block id=\"" + QByteArray::number(i) + "\" type=\"Test/Add\" name=\"add" + QByteArray::number(i) +
           "\" x=\"" + QByteArray::number(200 * (i - 2)) + "\" y=\"0\"/>\n";
  for (int i = 3; i <= 8; ++i)
    net += "  <link from=\"" + QByteArray::number(i == 3 ? 1 : i - 1) + "\" out=\"" + (i == 3 ? "value" : "sum") +
           "\" to=\"" + QByteArray::number(i) + "\" in=\"a\"/>\n";
  return net + "</inet>\n";
}

std::vector<int> adders(const Net& net) {
  std::vector<int> ids;
  for (int id : net.blockIds())
    if (net.block(id)->type() == "Test/Add") ids.push_back(id);
  return ids;
}

// One random edit through the Designer's own operations (each one undoable step, as a user's).
void edit(MainWindow& w, std::uint32_t roll, std::uint32_t arg) {
  const std::vector<int> add = adders(*w.net());
  const int pick = add.empty() ? 0 : add[arg % add.size()];
  switch (roll % 6) {
    case 0:
    case 1:
      if (pick) w.setParam(pick, "bias", QString::number(static_cast<int>(arg % 200) - 100));
      break;
    case 2:  // the optional second term of an adder from one of the constants
      if (pick) w.link({arg % 2 ? 1 : 2, "value", pick, "b", false});
      break;
    case 3: {  // a new adder after the last one
      const int last = add.empty() ? 1 : add.back();
      w.addLinkedBlock("Test/Add", QPointF(200.0 * static_cast<double>(add.size() + 2), 300), last,
                       last == 1 ? "value" : "sum");
      break;
    }
    case 4:  // the last adder goes
      if (add.size() > 2) {
        w.scene()->selectBlocks({add.back()});
        w.deleteSelection();
      }
      break;
    case 5:
      if (arg % 3 == 0)
        w.undoStack()->redo();
      else
        w.undoStack()->undo();
      break;
  }
}

}  // namespace

class DesignerRunEditsGui : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    test::startDesignerTests();
    QVERIFY2(BlockRegistry::global().find("Test/Add"), "the test plug-in is not loaded (INET_PLUGIN_PATH)");
    QVERIFY(dir_.isValid());
  }

  void randomEditsDuringAContinuousRun() {
    const QString file = dir_.filePath("chain.inet");
    {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(chainNet());
    }
    auto running = std::make_unique<MainWindow>();
    auto still = std::make_unique<MainWindow>();  // the same edits, never run
    // In this process, or (INET_DESIGNER_ISOLATED=1) in an engine process of the Designer's own.
    running->setIsolatedRuns(qEnvironmentVariableIntValue("INET_DESIGNER_ISOLATED") == 1);
    QVERIFY(test::showAndActivate(running.get()));
    QVERIFY(running->openFile(file, true));
    QVERIFY(still->openFile(file, true));
    QSignalSpy ended(running->runner(), &RunController::continuousEnded);
    QTest::keyClick(running.get(), Qt::Key_F5, Qt::ControlModifier);
    QVERIFY(running->runner()->isContinuous());

    std::mt19937 rng(20261216);
    int edits = 0, duringAPass = 0;
    const int passesBefore = running->runner()->passes();
    QElapsedTimer clock;
    clock.start();
    while (edits < 1000 && clock.elapsed() < 60000) {
      const std::uint32_t roll = rng(), arg = rng();
      duringAPass += running->runner()->isRunning();
      edit(*running, roll, arg);
      edit(*still, roll, arg);
      ++edits;
      if (edits % 2 == 0) QTest::qWait(10);  // the event loop turns: passes end and start
    }
    const int passesDuring = running->runner()->passes() - passesBefore;
    qInfo("%d edits in %.1f s, %d of them while a pass ran; %d passes meanwhile", edits,
          static_cast<double>(clock.elapsed()) / 1000.0, duringAPass, passesDuring);
    QCOMPARE(edits, 1000);
    QVERIFY2(passesDuring > 50, "the run did not go on during the edits");
    QVERIFY2(duringAPass > 0, "no edit was made while a pass ran");
    QVERIFY(running->runner()->isContinuous());
    QVERIFY(running->runner()->lastResult().status == RunStatus::Done);

    // Stop; one more pass takes what the last edits changed.
    QTest::keyClick(running.get(), Qt::Key_F5, Qt::ShiftModifier);
    QVERIFY(ended.wait(10000) || ended.size() == 1);
    QVERIFY(test::runAndWait(running.get()));
    QCOMPARE(running->runner()->lastResult().status, RunStatus::Done);

    const std::string text = saveNetToString(*running->net());
    QCOMPARE(text, saveNetToString(*still->net()));  // no edit was lost
    std::unique_ptr<Net> fresh = loadNetFromString(text, "chain.inet", "");
    Executor reference(*fresh);
    QCOMPARE(reference.run().status, RunStatus::Done);
    const std::vector<int> ids = adders(*fresh);
    QVERIFY(ids.size() >= 3);
    for (int id : ids) {
      double shown = 0, computed = 0;
      QVERIFY2(running->net()->block(id)->output("sum").toDouble(shown), fresh->block(id)->name().c_str());
      QVERIFY(fresh->block(id)->output("sum").toDouble(computed));
      QCOMPARE(shown, computed);
    }
    qInfo("%zu adders at the end; the last one shows %s", ids.size(),
          running->net()->block(ids.back())->output("sum").describe().c_str());
    test::closeWindow(running);
    test::closeWindow(still);
  }
};

INET_GUI_TEST_CLASS(DesignerRunEditsGui)
#include "TestDesignerRunEdits.moc"
