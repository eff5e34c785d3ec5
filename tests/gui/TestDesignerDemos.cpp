// Opening nets: the Demos menu (every net of nets/ listed by name, its description as the
// tooltip once the menu opens, choosing one opens it), and the canvas framing what was opened.

#include <QAction>
#include <QDir>
#include <QApplication>
#include <QTest>
#include <QWheelEvent>

#include "DemosMenu.h"
#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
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

  // A net opened is framed, and stays framed while the window's docks settle or a dock comes
  // and goes, until the user zooms or clicks the canvas.
  void anOpenedNetStaysFramedUntilTheUserMovesIt() {
    QVERIFY(w_->openFile(INET_SOURCE_DIR "/nets/calibrate-camera-fig7.inet", true));
    NetView* view = w_->view();
    auto allVisible = [&] {
      const QRectF shown = view->mapToScene(view->viewport()->rect()).boundingRect();
      return shown.contains(w_->scene()->itemsBoundingRect());
    };
    QTRY_VERIFY(allVisible());
    QVERIFY(view->isFramed());
    // The canvas gets narrower (a dock widened beside it): the net is framed again.
    const QSize before = view->size();
    view->setMinimumWidth(0);
    w_->resize(w_->width() - 300, w_->height());
    QTRY_VERIFY(view->size() != before);
    QTRY_VERIFY(allVisible());
    // A zoom of the user's: the view stays as the user left it through the next resize.
    QWheelEvent wheel(QPointF(view->viewport()->rect().center()), view->viewport()->mapToGlobal(view->viewport()->rect().center()),
                      QPoint(0, 0), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &wheel);
    QVERIFY(!view->isFramed());
    const QTransform zoomed = view->transform();
    w_->resize(w_->width() + 200, w_->height());
    QTest::qWait(50);
    QCOMPARE(view->transform(), zoomed);
  }
};

INET_GUI_TEST_CLASS(DesignerDemosGui)
#include "TestDesignerDemos.moc"
