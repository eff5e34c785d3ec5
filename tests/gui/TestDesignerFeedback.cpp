// Feedback loops that drive parameters of several blocks, made in the Designer's property dock:
// the criterion y1 + y2 = (x1 - 3)^2 + 2 + (x2 + 4)^2 + 5 of two Test/Function blocks, whose
// minimum 7 at x1 = 3, x2 = -4 is known in closed form.

#include <QApplication>
#include <QComboBox>
#include <QMenu>
#include <QPushButton>
#include <QTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <memory>

#include "GuiTestMain.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "NetScene.h"
#include "NetView.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"

using namespace inet;
using namespace inet::designer;

namespace {

// f1 and f2 feed 'sum', whose value comes back into f1's feedback input; the rule on f1 drives
// f1's x only. 'side' is not upstream of the criterion.
const char* kNet = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Function" name="f1" x="0" y="0">
    <param name="a">3</param>
    <param name="b">2</param>
  </block>
  <block id="2" type="Test/Function" name="f2" x="0" y="200">
    <param name="a">-4</param>
    <param name="b">5</param>
  </block>
  <block id="3" type="Test/Add" name="sum" x="300" y="100"/>
  <block id="4" type="Test/Function" name="side" x="300" y="300"/>
  <link from="1" out="y" to="3" in="a"/>
  <link from="2" out="y" to="3" in="b"/>
  <link from="3" out="sum" to="1" in="feedback" feedback="true"/>
  <feedback block="1" objective="minimize" strategy="nelder-mead" max-iterations="300">
    <param name="x" from="-20" to="20" step="0.5"/>
  </feedback>
</inet>
)";

// A strategy of the test's own (the example of docs/feedback.md): from the best point so far,
// one grid step down and up along each parameter, until no neighbour is new.
class Compass : public FeedbackStrategy {
 public:
  std::string name() const override { return "compass"; }
  std::string description() const override { return "grid neighbours of the best point"; }
  bool supports(Objective o) const override { return o != Objective::None; }
  std::size_t maxParameters() const override { return 16; }
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override { return std::make_unique<Search>(loop); }

 private:
  struct Search : FeedbackSearch {
    FeedbackLoop& loop;
    explicit Search(FeedbackLoop& l) : loop(l) {}
    std::optional<FeedbackLoop::Point> propose() override {
      const auto& params = loop.rule().params;
      for (std::size_t k = 0; k < 2 * params.size(); ++k) {
        FeedbackLoop::Point x = loop.best();
        x[k / 2] += (k % 2 ? 1 : -1) * params[k / 2].step;
        x = loop.snap(x);
        if (!loop.score(x)) return x;
      }
      return std::nullopt;
    }
  };
};

/// Registers Compass for the scope of a test.
struct CompassRegistered {
  CompassRegistered() { FeedbackStrategyRegistry::global().add(std::make_shared<Compass>()); }
  ~CompassRegistered() { FeedbackStrategyRegistry::global().remove("compass"); }
};

}  // namespace

class DesignerFeedbackGui : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w_;
  QTemporaryDir dir_;

  template <class T>
  T* editor(const QString& name) const {
    return test::visibleChild<T>(w_->properties(), name);
  }
  bool open() {
    const QString file = dir_.filePath("two-blocks.inet");
    QFile f(file);
    if (!f.open(QIODevice::WriteOnly)) return false;
    f.write(kNet);
    f.close();
    return w_->openFile(file, true);
  }
  void select(int id) {
    w_->scene()->selectBlocks({id});
    QTest::qWait(30);
  }
  /// The entries of the "drive another parameter" menu.
  QStringList offered() const {
    QStringList out;
    auto* button = editor<QPushButton>("feedback-add-param");
    if (button && button->menu())
      for (QAction* a : button->menu()->actions()) out << a->text();
    return out;
  }
  /// Opens the "drive another parameter" menu with a click and clicks its entry `text`.
  bool chooseDriven(const QString& text) {
    auto* button = editor<QPushButton>("feedback-add-param");
    if (!button || !button->menu()) return false;
    bool clicked = false;
    QTimer::singleShot(200, this, [&] {  // the menu runs its own event loop once open
      auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
      if (!menu) return;
      for (QAction* a : menu->actions())
        if (a->text() == text) {
          QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
          clicked = true;
          return;
        }
      menu->close();
    });
    QTest::mouseClick(button, Qt::LeftButton);
    QTest::qWait(300);
    return clicked;
  }
  bool run() { return test::runAndWait(w_.get()); }

 private slots:
  void initTestCase() {
    test::startDesignerTests();
    QVERIFY2(BlockRegistry::global().find("Test/Function"), "the test plug-in is not loaded (INET_PLUGIN_PATH)");
    QVERIFY(dir_.isValid());
  }
  void init() {
    w_ = std::make_unique<MainWindow>();
    w_->setIsolatedRuns(qEnvironmentVariableIntValue("INET_DESIGNER_ISOLATED") == 1);
    QVERIFY(test::showAndActivate(w_.get()));
  }
  void cleanup() { test::closeWindow(w_); }

  void ruleDrivesAParameterOfAnotherBlock() {
    QVERIFY(open());
    const Net& n = *w_->net();
    const int f1 = n.blockByName("f1")->id(), f2 = n.blockByName("f2")->id();
    select(f1);
    const int undoBefore = w_->undoStack()->index();
    QVERIFY2(chooseDriven("f2.x"), qPrintable("f2.x is not offered: " + offered().join(", ")));
    QTRY_COMPARE(w_->net()->feedback(f1)->params.size(), std::size_t{2});
    const FeedbackParam& added = w_->net()->feedback(f1)->params[1];
    QCOMPARE(added.block, f2);
    QCOMPARE(added.name, std::string("x"));
    QCOMPARE(w_->undoStack()->index(), undoBefore + 1);  // one edit
    // The dock lists it with the other block's name, and its range is editable like the first.
    QVERIFY(editor<QWidget>("feedback-from-f2.x"));
    QVERIFY2(w_->net()->linkInto(f1, "feedback"), "the edit cut the loop's feedback link");

    QVERIFY(run());
    const RunResult& r = w_->runner()->lastResult();
    QString problems;
    for (const Problem& p : r.problems) problems += QString::fromStdString(p.text) + "; ";
    for (const Problem& p : r.failures) problems += QString::fromStdString(p.text) + "; ";
    QVERIFY2(r.status == RunStatus::Done, qPrintable(problems));
    QCOMPARE(r.feedback.size(), std::size_t{1});
    QCOMPARE(r.feedback[0].outcome, FeedbackOutcome::Converged);
    QCOMPARE(r.feedback[0].chosen, (std::vector<double>{3, -4}));  // the closed-form minimum
    QCOMPARE(r.feedback[0].criterion.value_or(-1), 7.0);
    QCOMPARE(w_->net()->block(f2)->param<double>("x"), -4.0);

    // Saved as the core writes it: the other block's parameter by its block id.
    const std::string text = saveNetToString(*w_->net());
    QVERIFY2(text.find("<param block=\"" + std::to_string(f2) + "\" name=\"x\"") != std::string::npos, text.c_str());
    // Undo takes the driven parameter away again.
    while (w_->undoStack()->index() > undoBefore) QTest::keyClick(w_->view(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w_->net()->feedback(f1)->params.size(), std::size_t{1});
  }

  // The strategy box lists the registry: a strategy registered here is offered, chosen, run
  // and saved with no edit of the Designer.
  void strategyBoxListsEveryRegisteredStrategy() {
    CompassRegistered compass;
    // Registered in this process only (a plug-in's strategy would be in the engine process too).
    w_->setIsolatedRuns(false);
    QVERIFY(open());
    const int f1 = w_->net()->blockByName("f1")->id(), f2 = w_->net()->blockByName("f2")->id();
    select(f1);
    auto* box = editor<QComboBox>("feedback-strategy");
    QVERIFY(box);
    QStringList items, registered;
    for (int i = 0; i < box->count(); ++i) items << box->itemText(i);
    for (const std::string& n : FeedbackStrategyRegistry::global().names()) registered << QString::fromStdString(n);
    QCOMPARE(items, registered);
    QCOMPARE(items, (QStringList{"sweep", "bisect", "golden", "nelder-mead", "compass"}));
    QCOMPARE(box->currentText(), QString("nelder-mead"));
    QCOMPARE(box->itemData(items.indexOf("compass"), Qt::ToolTipRole).toString(),
             QString("grid neighbours of the best point"));

    const int undoBefore = w_->undoStack()->index();
    box->setCurrentText("compass");
    QTRY_COMPARE(w_->net()->feedback(f1)->strategy, std::string("compass"));
    QCOMPARE(w_->undoStack()->index(), undoBefore + 1);  // one edit
    QVERIFY(run());
    const RunResult& r = w_->runner()->lastResult();
    QVERIFY(r.status == RunStatus::Done);
    QCOMPARE(r.feedback.size(), std::size_t{1});
    QCOMPARE(r.feedback[0].outcome, FeedbackOutcome::Converged);
    QCOMPARE(r.feedback[0].chosen, (std::vector<double>{3}));  // x1 = 3; f2's x stays 0
    QCOMPARE(r.feedback[0].criterion.value_or(-1), 2.0 + 16.0 + 5.0);
    const std::string text = saveNetToString(*w_->net());
    QVERIFY2(text.find("strategy=\"compass\"") != std::string::npos, text.c_str());

    // A second driven parameter keeps a strategy that can drive it (nelder-mead is not forced).
    select(f1);
    QVERIFY2(chooseDriven("f2.x"), qPrintable("f2.x is not offered: " + offered().join(", ")));
    QTRY_COMPARE(w_->net()->feedback(f1)->params.size(), std::size_t{2});
    QCOMPARE(w_->net()->feedback(f1)->strategy, std::string("compass"));
    QVERIFY(run());
    const RunResult& r2 = w_->runner()->lastResult();
    QCOMPARE(r2.feedback.size(), std::size_t{1});
    QCOMPARE(r2.feedback[0].chosen, (std::vector<double>{3, -4}));  // the closed-form minimum
    QCOMPARE(r2.feedback[0].criterion.value_or(-1), 7.0);
    QCOMPARE(w_->net()->block(f2)->param<double>("x"), -4.0);
  }

  void onlyBlocksTheCriterionDependsOnAreOffered() {
    QVERIFY(open());
    select(w_->net()->blockByName("f1")->id());
    const QStringList items = offered();
    // f1's own other numeric parameters, then f2's; never 'side' (the loop does not reach it),
    // nor the evaluator 'sum' (it defines the criterion), nor f1's x, which is driven already.
    QVERIFY2(items.contains("f2.x") && items.contains("f2.a"), qPrintable(items.join(", ")));
    QVERIFY2(items.contains("a") && !items.contains("x"), qPrintable(items.join(", ")));
    for (const QString& i : items) QVERIFY2(!i.startsWith("side.") && !i.startsWith("sum."), qPrintable(i));
  }
};

INET_GUI_TEST_CLASS(DesignerFeedbackGui)
#include "TestDesignerFeedback.moc"
