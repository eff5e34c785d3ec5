// The Demos menu: every net of nets/ listed by name, its description as the tooltip once the
// menu opens, and choosing one opens it (its blocks on the canvas, ready to run).

#include <QAction>
#include <QDir>
#include <QTest>

#include "DemosMenu.h"
#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerDemosGui : public DesignerFixture {
  Q_OBJECT

 private slots:
  void demosMenuListsAndOpensTheDemoNets() {
    DemosMenu* menu = w_->demosMenu();
    QVERIFY(menu);
    const QStringList nets = QDir(INET_SOURCE_DIR "/nets").entryList({"*.inet"}, QDir::Files, QDir::Name);
    QVERIFY(nets.size() >= 10);
    QStringList listed;
    for (QAction* a : menu->actions()) listed << a->text() + ".inet";
    QCOMPARE(listed, nets);
    // The descriptions are read when the menu opens, not at start-up.
    QVERIFY(menu->actions().front()->toolTip() == menu->actions().front()->text());
    menu->describe();
    for (QAction* a : menu->actions()) {
      const std::string path = a->data().toString().toStdString();
      QCOMPARE(a->toolTip().toStdString(), loadNet(path)->description());
    }
    // Choosing one opens it.
    QAction* gray = nullptr;
    for (QAction* a : menu->actions())
      if (a->text() == "gray-threshold") gray = a;
    QVERIFY(gray);
    gray->trigger();
    QTRY_VERIFY(w_->net()->blockByName("threshold"));
    QCOMPARE(w_->fileName(), QDir(INET_SOURCE_DIR "/nets").absoluteFilePath("gray-threshold.inet"));
    QCOMPARE(w_->net()->blockCount(), std::size_t(3));
    QVERIFY(run());
  }
};

INET_GUI_TEST_CLASS(DesignerDemosGui)
#include "TestDesignerDemos.moc"
