// The Designer's runs and what they show: a failing block's message and badge, the event loop
// kept responsive by long and CPU-heavy runs (RUN_SERIAL: they measure its gaps), the viewers and
// the 3D view following the results, block thumbnails. Pictures are checked against plain OpenCV.

#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QGraphicsPathItem>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <ctime>
#include <set>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "EngineProcess.h"
#include "NetScene.h"
#include "NetView.h"
#include "ResultViews.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/NetFile.h"
#include "logicnet/Pose.h"
#include "view3d/Scene3D.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerRunsGui : public DesignerFixture {
  Q_OBJECT

 private slots:
  // e. LoadImage of a missing file: its message in the event log, the red badge on its block.
  void failingBlockShowsMessageAndBadge() {
    int load = addFromPalette("LoadImage");
    QVERIFY(load);
    const QString missing = "/no/such/folder/missing.png";
    typeInto(editor<QLineEdit>("param-path"), missing);
    QCOMPARE(formatParam(w_->net()->block(load)->paramValue("path")), missing.toStdString());
    QVERIFY(run());
    settle(100);
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Failed);
    BlockItem* item = w_->scene()->blockItem(load);
    QCOMPARE(item->status(), BlockStatus::Failed);
    QTableWidget* log = w_->logTable();
    int found = -1;
    for (int r = 0; r < log->rowCount(); ++r)
      if (log->item(r, 3)->text().contains(missing) && log->item(r, 1)->text() == "error") found = r;
    QVERIFY2(found >= 0, "no error naming the file in the event log");
    qInfo("event log: [%s] %s: %s", qPrintable(log->item(found, 1)->text()), qPrintable(log->item(found, 2)->text()),
          qPrintable(log->item(found, 3)->text()));
    QCOMPARE(log->item(found, 2)->data(Qt::UserRole).toInt(), load);
    // The badge as drawn on the screen is red.
    QImage screen = viewport()->grab().toImage();
    QPoint badge = toView(item->mapToScene(item->badgeCentre())) * screen.devicePixelRatio();
    QColor c = screen.pixelColor(badge);
    qInfo("badge pixel %s", qPrintable(c.name()));
    QColor red("#e53935");
    QVERIFY2(std::abs(c.red() - red.red()) < 12 && std::abs(c.green() - red.green()) < 12 && std::abs(c.blue() - red.blue()) < 12,
             qPrintable(c.name()));
  }

  // Live mode, then an undo and a redo (the paper's Table 4 net): each is an edit like any
  // other and re-runs only what it changed, the other blocks keep their results, and the viewer
  // shows the threshold at the level the net has, pixel for pixel as OpenCV computes it.
  void liveUndoAndRedoRunWhatTheyChanged() {
    QVERIFY(w_->openFile(QString(INET_SOURCE_DIR) + "/nets/gray-threshold.inet", true));
    QVERIFY(run());
    const Net& n = *w_->net();
    const int load = n.blockByName("load")->id(), gray = n.blockByName("gray")->id();
    const int thr = n.blockByName("threshold")->id();
    w_->showPort(thr, "image");
    cv::Mat g, at128, at60, rgb128, rgb60;
    cv::cvtColor(cv::imread(kFruits.toStdString()), g, cv::COLOR_BGR2GRAY);
    cv::threshold(g, at128, 128, 255, cv::THRESH_BINARY);
    cv::threshold(g, at60, 60, 255, cv::THRESH_BINARY);
    cv::cvtColor(at128, rgb128, cv::COLOR_GRAY2RGB);
    cv::cvtColor(at60, rgb60, cv::COLOR_GRAY2RGB);
    QCOMPARE(differingRows(w_->viewer()->image(), rgb128), 0);
    w_->liveCheckBox()->setChecked(true);
    // What the last pass ran, as the blocks show it (in this process or in the engine process).
    auto onlyThresholdRan = [&] {
      NetScene* scene = w_->scene();
      const bool shown = scene->blockItem(load)->status() == BlockStatus::Cached &&
                         scene->blockItem(gray)->status() == BlockStatus::Cached &&
                         scene->blockItem(thr)->status() == BlockStatus::Done;
      if (Executor* ex = w_->runner()->executor())
        return shown && ex->runCount(load) == 0 && ex->runCount(gray) == 0 && ex->runCount(thr) == 1;
      return shown;
    };
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    QCOMPARE(w_->setParam(thr, "value", "60"), QString());
    QTRY_VERIFY_WITH_TIMEOUT(done.size() == 1, 20000);  // (the run may end within key())
    QVERIFY(onlyThresholdRan());
    QCOMPARE(differingRows(w_->viewer()->image(), rgb60), 0);
    done.clear();
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(n.block(thr)->param<double>("value"), 128.0);
    QTRY_VERIFY_WITH_TIMEOUT(done.size() == 1, 20000);  // (the run may end within key())
    QVERIFY2(onlyThresholdRan(), "the undo re-ran more than the threshold");
    QCOMPARE(differingRows(w_->viewer()->image(), rgb128), 0);
    QVERIFY(!n.block(gray)->output("image").empty());  // the untouched blocks kept their results
    done.clear();
    w_->undoStack()->redo();
    QCOMPARE(n.block(thr)->param<double>("value"), 60.0);
    QTRY_VERIFY_WITH_TIMEOUT(done.size() == 1, 20000);  // (the run may end within key())
    QVERIFY(onlyThresholdRan());
    QCOMPARE(differingRows(w_->viewer()->image(), rgb60), 0);
    // Without Live, an undo leaves the threshold without a value: its viewer keeps the picture
    // of the level undone, greyed and marked out of date, until the net runs again.
    w_->liveCheckBox()->setChecked(false);
    key(Qt::Key_Z, Qt::ControlModifier);
    settle(100);
    QVERIFY(w_->viewer()->isOutOfDate());
    QVERIFY2(w_->viewer()->outOfDateText().contains("Out of date"), qPrintable(w_->viewer()->outOfDateText()));
    QVERIFY(run());
    QVERIFY(!w_->viewer()->isOutOfDate());
    QCOMPARE(differingRows(w_->viewer()->image(), rgb128), 0);
  }

  // The 3D view is a window of its own inside its dock: it is on the screen only while its tab
  // is raised, it keeps drawing when the dock floats and when it docks again, and the main
  // window's screenshot has its frame in it.
  void view3DWindowFollowsItsDock() {
    QVERIFY(w_->openFile(QString(INET_SOURCE_DIR) + "/nets/robot-scene.inet", true));
    QVERIFY(run());
    const int kin = w_->net()->blockByName("kinematics")->id();
    w_->showPort(kin, "robot", true);
    ResultViews* r = w_->results();
    QDockWidget* dock = r->view3DDock();
    View3DWindow* view = r->view3D()->view();
    QTRY_VERIFY(view->isExposed());
    QVERIFY(!view->grabFramebuffer().isNull());
    auto* viewerDock = qobject_cast<QDockWidget*>(w_->viewer()->parentWidget());
    QVERIFY(viewerDock);
    QTRY_VERIFY(view->shown());
    viewerDock->raise();  // the viewer's tab: the 3D view is out of sight and draws nothing
    QTRY_VERIFY(!view->shown());
    settle(100);
    const int frames = view->framesDrawn();
    r->view3D()->showValue("again", w_->net()->block(kin)->output("robot"));
    settle(100);
    QCOMPARE(view->framesDrawn(), frames);
    dock->raise();
    QTRY_VERIFY(view->shown());
    QTRY_VERIFY(view->framesDrawn() > frames);
    dock->setFloating(true);
    QTRY_VERIFY(view->isExposed() && view->shown());
    QVERIFY(!view->grabFramebuffer().isNull());
    dock->setFloating(false);
    QTRY_VERIFY(view->isExposed() && view->shown());
    // The window's picture has the 3D frame where the view is (not the empty place a plain grab
    // leaves): many colours there, not the background alone.
    settle(100);
    const QImage shot = View3DPanel::grabWithViews(w_.get());
    const QRect place(r->view3D()->viewBox()->mapTo(w_.get(), QPoint(0, 0)), r->view3D()->viewBox()->size());
    std::set<QRgb> colours;
    const QImage part = shot.copy(place);
    for (int y = 0; y < part.height(); y += 3)
      for (int x = 0; x < part.width(); x += 3) colours.insert(part.pixel(x, y));
    qInfo("3D frame in the screenshot: %zu colours", colours.size());
    QVERIFY(colours.size() > 20);
  }

  // A viewer never passes off a value the net no longer has as current: a cut link, a removed
  // block and the net loaded again each leave what it shows greyed under a banner that says so,
  // and the next run brings the current value back.
  void viewersSayWhenTheirValueIsOutOfDate() {
    QTemporaryDir dir;
    const QString path = writeFile(dir, "chain.inet", chainNet());
    QVERIFY(w_->openFile(path, true));
    QVERIFY(run());
    const Net& n = *w_->net();
    const int gray = n.blockByName("gray")->id(), thr = n.blockByName("threshold")->id();
    const int count = n.blockByName("count")->id();
    cv::Mat g, mask, rgb;
    cv::cvtColor(cv::imread(kFruits.toStdString()), g, cv::COLOR_BGR2GRAY);
    cv::threshold(g, mask, 97, 255, cv::THRESH_BINARY);
    cv::cvtColor(mask, rgb, cv::COLOR_GRAY2RGB);
    const auto pixels = static_cast<std::int64_t>(cv::countNonZero(mask));
    ViewerWidget* picture = w_->viewer();
    w_->showPort(thr, "image");
    picture->setPinned(true);
    w_->showPort(count, "count");  // every viewer pinned: a second one
    ViewerWidget* number = w_->results()->viewers().back();
    QVERIFY(number != picture);
    QCOMPARE(number->what(), QString("count.count"));
    settle();
    QVERIFY2(!number->visibleRegion().isEmpty(), "the new viewer is not on the screen");  // a tab beside the first, raised
    QCOMPARE(number->valueLabel()->text().toLongLong(), pixels);
    QCOMPARE(differingRows(picture->image(), rgb), 0);
    QVERIFY(!picture->isOutOfDate() && !number->isOutOfDate());
    auto canvasMean = [&] {  // the picture as the screen shows it (greyed or not)
      settle(50);
      const QImage shot = picture->grab(QRect(picture->canvas()->mapTo(picture, QPoint(0, 0)), picture->canvas()->size())).toImage();
      cv::Mat m(shot.height(), shot.width(), CV_8UC4, const_cast<uchar*>(shot.constBits()), static_cast<std::size_t>(shot.bytesPerLine()));
      cv::Mat grayShot;
      cv::cvtColor(m, grayShot, cv::COLOR_BGRA2GRAY);
      return cv::mean(grayShot)[0];
    };
    const double current = canvasMean();

    // The link gray -> threshold, clicked and deleted: the threshold and the count after it are
    // out of date; the picture stays, greyed.
    QGraphicsPathItem* link = w_->scene()->linkItem(thr, "image");
    QVERIFY(link);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, toView(link->mapToScene(link->path().pointAtPercent(0.5))));
    settle();
    QCOMPARE(w_->scene()->selectedLinks().size(), std::size_t(1));
    key(Qt::Key_Delete);
    QVERIFY(!n.linkInto(thr, "image"));
    QCOMPARE(w_->undoStack()->undoText(), QString("Remove link"));
    settle(50);
    QVERIFY(picture->isOutOfDate());
    QVERIFY(number->isOutOfDate());
    QCOMPARE(picture->page(), ViewerWidget::Page::Image);
    QCOMPARE(differingRows(picture->image(), rgb), 0);  // the same picture...
    const double greyed = canvasMean();
    qInfo("canvas mean %.1f current, %.1f out of date", current, greyed);
    QVERIFY2(std::abs(greyed - current) > 10, "the out-of-date picture is not drawn greyed");
    shot(picture, "viewer-out-of-date");
    shot(w_.get(), "designer-out-of-date");
    // Back, and run: current again, pixel for pixel.
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(n.linkInto(thr, "image") && n.linkInto(thr, "image")->fromBlock == gray);
    settle(50);
    QVERIFY(picture->isOutOfDate());  // the net is as it was, but the threshold has not run since
    QVERIFY(run());
    QVERIFY(!picture->isOutOfDate() && !number->isOutOfDate());
    QCOMPARE(differingRows(picture->image(), rgb), 0);
    QCOMPARE(number->valueLabel()->text().toLongLong(), pixels);

    // The threshold removed: its viewer says so, the count's is out of date.
    clickBlock(thr);
    key(Qt::Key_Delete);
    QVERIFY(!n.block(thr));
    settle(50);
    QVERIFY(picture->isOutOfDate());
    QVERIFY2(picture->outOfDateText().contains("threshold.image is no longer there"), qPrintable(picture->outOfDateText()));
    QVERIFY(number->isOutOfDate());
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(n.block(thr));

    // The net loaded again: the count's viewer keeps its port, out of date until the run.
    QVERIFY(w_->openFile(path, true));
    QVERIFY(number->isOutOfDate());
    QVERIFY2(number->outOfDateText().contains("loaded again"), qPrintable(number->outOfDateText()));
    QCOMPARE(number->what(), QString("count.count"));
    QVERIFY(run());
    QVERIFY(!number->isOutOfDate());
    QCOMPARE(number->valueLabel()->text().toLongLong(), pixels);
  }

  // f. A run of 1.5 s (Test/Sleep) off the GUI thread: the event loop keeps ticking every 10 ms.
  INET_RUN_SERIAL void guiStaysResponsiveDuringLongRun() {
    int sleep = addFromPalette("Test/Sleep");
    QVERIFY(sleep);
    const std::string shortSleep = formatParam(w_->net()->block(sleep)->paramValue("ms"));
    typeInto(editor<QSpinBox>("param-ms"), "1500");
    QCOMPARE(formatParam(w_->net()->block(sleep)->paramValue("ms")), std::string("1500"));
    QElapsedTimer total;
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    EventLoopGaps gaps;
    total.start();
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    // Editing goes on while the run goes on, undo too: the run has a copy of the net of its own.
    const std::string before = saveNetToString(*w_->net());
    clickBlock(sleep);
    key(Qt::Key_Delete);
    QCOMPARE(w_->net()->blockCount(), std::size_t(0));
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), before);
    QVERIFY(w_->runner()->isRunning());  // the pass went on meanwhile
    QVERIFY(done.wait(30000));
    gaps.stop();
    double ms = static_cast<double>(total.nsecsElapsed()) / 1e6;
    qInfo("run %.0f ms, %d ticks of 10 ms, largest gap of the event loop %.1f ms", ms, gaps.ticks, gaps.worstMs());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QVERIFY(ms >= 1450);
    QVERIFY(gaps.ticks > 50);
    QVERIFY2(gaps.worstMs() < 50, "the event loop stalled for 50 ms or more");
    key(Qt::Key_Z, Qt::ControlModifier);  // one step further back: the 1500 ms go
    QCOMPARE(formatParam(w_->net()->block(sleep)->paramValue("ms")), shortSleep);
  }

  // A CPU-heavy net (four chains of two bilateral filters on a full-HD image, most of a second of
  // work for both cores): the event loop keeps answering while the run takes the cores, and the
  // full-HD result shown at the end costs it only milliseconds.
  INET_RUN_SERIAL void guiStaysResponsiveDuringHeavyRun() {
    QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/MakeImage" name="image" x="0" y="0"/>
)";
    for (int k = 0; k < 4; ++k) {
      const QByteArray a = QByteArray::number(2 + 2 * k), b = QByteArray::number(3 + 2 * k), y = QByteArray::number(200 * k);
      net += "  <block id=\"" + a + "\" type=\"Filter/Bilateral\" name=\"first" + a + "\" x=\"275\" y=\"" + y +
             "\"><param name=\"d\">17</param></block>\n";
      net += "  <block id=\"" + b + "\" type=\"Filter/Bilateral\" name=\"second" + b + "\" x=\"550\" y=\"" + y +
             "\"><param name=\"d\">17</param></block>\n";
      net += "  <link from=\"1\" out=\"image\" to=\"" + a + "\" in=\"image\"/>\n";
      net += "  <link from=\"" + a + "\" out=\"image\" to=\"" + b + "\" in=\"image\"/>\n";
    }
    net += "</inet>\n";
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "heavy.inet", net), true));
    QCOMPARE(w_->net()->blockCount(), std::size_t(9));
    settle(300);
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    // The CPU time of the process that runs the net: this one, and its engine process if any.
    auto engineCpuMs = [&]() -> double {
      const int pid = w_->engineProcess() ? w_->engineProcess()->pid() : 0;
      if (pid <= 0) return 0;
      QFile f(QString("/proc/%1/stat").arg(pid));
      if (!f.open(QIODevice::ReadOnly)) return 0;
      const QList<QByteArray> fields = f.readAll().split(')').last().trimmed().split(' ');
      // After the name: state is field 3, utime 14 and stime 15 (so 11 and 12 from here).
      return fields.size() > 12 ? (fields[11].toDouble() + fields[12].toDouble()) * 1000.0 / sysconf(_SC_CLK_TCK) : 0;
    };
    const double engine0 = engineCpuMs();
    timespec cpu0{}, cpu1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
    QElapsedTimer wall;
    wall.start();
    EventLoopGaps gaps;
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    QVERIFY(done.wait(60000));
    gaps.stop();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
    const double ms = static_cast<double>(wall.nsecsElapsed()) / 1e6;
    const double cpuMs = (cpu1.tv_sec - cpu0.tv_sec) * 1e3 + (cpu1.tv_nsec - cpu0.tv_nsec) / 1e6 + engineCpuMs() - engine0;
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    qInfo("heavy run %.0f ms, %.2f cores busy on average, %d ticks of 10 ms, largest gap of the event loop %.1f ms "
          "(ending %.0f ms after the start)", ms, cpuMs / ms, gaps.ticks, gaps.worstMs(), gaps.worstAtMs());
    QVERIFY2(ms > 500, "the net is not heavy enough to show anything");
    QVERIFY2(cpuMs > 0.9 * ms, "the run did not keep a core busy");
    QVERIFY(gaps.ticks > 30);
    QVERIFY2(gaps.worstMs() < 50, "the event loop stalled for 50 ms or more");
  }

  // Views follow the results as they come: while a slow branch (a 1.5 s sleep) still runs, the
  // viewer of the threshold shows the new mask and the viewer of FAST's corners draws the new
  // corners on the gray image, both as OpenCV computes them; a port clicked during the run whose
  // block has not run yet says so, and shows its value when the run is over.
  void viewsFollowResultsDuringTheRun() {
    const QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">)" + kFruits.toUtf8() + R"(</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="550" y="0"/>
  <block id="4" type="Features/FAST" name="fast" x="550" y="200"/>
  <block id="5" type="Test/Sleep" name="sleep" x="550" y="400">
    <param name="ms">0</param>
  </block>
  <block id="6" type="PointCloud/LoadCloud" name="cloud" x="0" y="400">
    <param name="path">three.ply</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="2" out="image" to="4" in="image"/>
  <link from="2" out="image" to="5" in="in"/>
</inet>
)";
    QTemporaryDir dir;
    auto ply = [](int n) {
      QByteArray t = "ply\nformat ascii 1.0\nelement vertex " + QByteArray::number(n) +
                     "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
      for (int k = 0; k < n; ++k) t += QByteArray::number(k) + " 0 1\n";
      return t;
    };
    writeFile(dir, "three.ply", ply(3));
    writeFile(dir, "five.ply", ply(5));
    QVERIFY(w_->openFile(writeFile(dir, "live.inet", net), true));
    QVERIFY(run());
    const Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id(), fast = n.blockByName("fast")->id(), sleep = n.blockByName("sleep")->id();
    const int cloud = n.blockByName("cloud")->id();
    w_->showPort(cloud, "cloud", true);
    const Scene3D& scene = w_->results()->view3D()->view()->scene();
    QVERIFY(scene.layer("cloud.cloud"));
    QCOMPARE(scene.layer("cloud.cloud")->geometry.points.size(), std::size_t(3));
    w_->showPort(thr, "image");
    ViewerWidget* masks = w_->viewer();
    masks->setPinned(true);
    w_->showPort(fast, "keypoints");
    QCOMPARE(w_->results()->viewers().size(), std::size_t(2));
    ViewerWidget* corners = w_->results()->viewers().back();
    QVERIFY(corners->title().startsWith("fast.keypoints"));
    corners->setPinned(true);

    cv::Mat gray, mask;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, mask, 150, 255, cv::THRESH_BINARY);
    std::vector<cv::KeyPoint> kp;
    cv::FAST(gray, kp, 40, true);
    cv::Mat maskRgb;
    cv::cvtColor(mask, maskRgb, cv::COLOR_GRAY2RGB);
    QVERIFY(differingRows(masks->image(), maskRgb) > 0);  // the mask of 97 is shown now

    QVERIFY(w_->setParam(thr, "value", "150").isEmpty());
    QVERIFY(w_->setParam(fast, "threshold", "40").isEmpty());
    QVERIFY(w_->setParam(sleep, "ms", "1500").isEmpty());
    QVERIFY(w_->setParam(cloud, "path", "five.ply").isEmpty());
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    QElapsedTimer clock;
    clock.start();
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(differingRows(masks->image(), maskRgb) == 0, 1200);
    const double maskAfter = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    QVERIFY2(w_->runner()->isRunning(), "the mask was shown only at the end of the run");
    const QString drawn = QString("   %1 keypoints drawn").arg(kp.size());
    QTRY_VERIFY_WITH_TIMEOUT(corners->infoLabel()->text().endsWith(drawn), 1200);
    QVERIFY(w_->runner()->isRunning());
    QCOMPARE(corners->value().get<cv::Mat>().size(), gray.size());  // drawn on the gray image
    QTRY_COMPARE_WITH_TIMEOUT(scene.layer("cloud.cloud")->geometry.points.size(), std::size_t(5), 1200);
    QVERIFY(w_->runner()->isRunning());
    // The badges say which block runs and which are done.
    QTRY_COMPARE_WITH_TIMEOUT(w_->scene()->blockItem(sleep)->status(), BlockStatus::Running, 1200);
    QCOMPARE(w_->scene()->blockItem(thr)->status(), BlockStatus::Done);
    QVERIFY(w_->runner()->isRunning());
    qInfo("the new mask was shown %.0f ms after F5, the run lasted 1500 ms; %zu corners drawn", maskAfter, kp.size());

    // The sleep has not finished: its port says so until the run is over.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(sleep, false, "out"));
    settle();
    ViewerWidget* third = w_->results()->viewers().back();
    QVERIFY(third != masks && third != corners);
    QVERIFY2(third->title().startsWith("sleep.out"), qPrintable(third->title()));
    QCOMPARE(third->page(), ViewerWidget::Page::Message);
    QVERIFY(w_->runner()->isRunning());
    QVERIFY(done.wait(10000));
    QCOMPARE(third->page(), ViewerWidget::Page::Scalar);
    QCOMPARE(third->valueLabel()->text(), QString("1"));
    QCOMPARE(differingRows(masks->image(), maskRgb), 0);  // and after the run, the same
  }

  // Port clicks: images to the viewer, 3D values to the 3D view too; after a run every viewer
  // and every 3D layer shows the new value of its port; a pinned viewer keeps its port and the
  // next click opens a second viewer beside it.
  void resultsGoToViewersAndThe3DView() {
    QTemporaryDir dir;
    const QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Robot/LoadRobot" name="robot" x="0" y="300">
    <param name="path">)" + QByteArray(INET_SOURCE_DIR) + R"(/nets/robots/imagenets-arm.urdf</param>
  </block>
  <block id="2" type="Robot/ForwardKinematics" name="kinematics" x="275" y="300">
    <param name="joints">shoulder_lift=0.6, elbow=0.9</param>
    <param name="link">gripper_camera</param>
  </block>
  <block id="3" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/usr/share/doc/opencv-doc/examples/data/fruits.jpg</param>
  </block>
  <block id="4" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <link from="1" out="robot" to="2" in="robot"/>
  <link from="3" out="image" to="4" in="image"/>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "results.inet", net), true));
    key(Qt::Key_F);
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const Net& n = *w_->net();
    const int kin = n.blockByName("kinematics")->id(), robot = n.blockByName("robot")->id();
    const int load = n.blockByName("load")->id(), gray = n.blockByName("gray")->id();
    ResultViews* r = w_->results();
    View3DPanel* p3 = r->view3D();
    QVERIFY(p3->layerKeys().isEmpty());

    // An image port: the viewer only.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(gray, false, "image"));
    settle();
    QVERIFY2(w_->viewer()->title().startsWith("gray.image"), qPrintable(w_->viewer()->title()));
    QVERIFY(p3->layerKeys().isEmpty());
    // A pose and a robot: the 3D view too, raised; the layers hold the ports' values.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(kin, false, "pose"));
    settle();
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(robot, false, "robot"));
    settle();
    QCOMPARE(p3->layerKeys(), (QStringList{"kinematics.pose", "robot.robot"}));
    QVERIFY(r->view3DDock()->isVisible());
    const Pose before = p3->view()->scene().layer("kinematics.pose")->value.get<Pose>();
    QVERIFY(before.isApprox(n.block(kin)->output("pose").get<Pose>()));
    // Numbers go to the 3D view only when asked (Shift): the joint values are not a plane.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(kin, false, "joints"));
    settle();
    QCOMPARE(p3->layerKeys().size(), 2);

    // A new joint value and a run: the layer follows.
    QCOMPARE(w_->setParam(kin, "joints", "shoulder_lift=0.2, elbow=0.4"), QString());
    QVERIFY(run());
    const Pose after = p3->view()->scene().layer("kinematics.pose")->value.get<Pose>();
    QVERIFY(after.isApprox(w_->net()->block(kin)->output("pose").get<Pose>()));
    QVERIFY(!after.isApprox(before));

    // Pinning: the main viewer keeps gray.image; a click elsewhere opens a second viewer.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(gray, false, "image"));
    settle();
    w_->viewer()->setPinned(true);
    QCOMPARE(r->viewers().size(), std::size_t{1});
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(load, false, "image"));
    settle();
    QCOMPARE(r->viewers().size(), std::size_t{2});
    QVERIFY(w_->viewer()->title().startsWith("gray.image"));
    QVERIFY2(r->viewers()[1]->title().startsWith("load.image"), qPrintable(r->viewers()[1]->title()));
    QVERIFY(r->viewers()[1]->isVisible());
    // After a run both still show their own ports, with the new values.
    QVERIFY(run());
    QVERIFY(w_->viewer()->title().startsWith("gray.image"));
    QVERIFY(r->viewers()[1]->title().startsWith("load.image"));
    QCOMPARE(r->viewers()[1]->image().size(), QSize(512, 480));

    // Another file: the views start empty.
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QVERIFY(p3->layerKeys().isEmpty());
    QVERIFY(!w_->viewer()->isPinned());
  }

  // View > Block thumbnails: after a run, each block whose first output is an image shows it
  // shrunk (INTER_AREA) under its ports, and is taller; off again, the blocks are as before.
  void blockThumbnails() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int load = n.blockByName("load")->id(), thr = n.blockByName("threshold")->id(), count = n.blockByName("count")->id();
    QAction* thumbs = w_->thumbnailsAction();
    QVERIFY(thumbs && thumbs->isCheckable() && !thumbs->isChecked());
    auto height = [&](int id) { return w_->scene()->blockItem(id)->boundingRect().height(); };
    const double hLoad = height(load), hThr = height(thr), hCount = height(count);
    QVERIFY(run());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());  // off by default
    thumbs->trigger();
    QVERIFY(QSettings("ImageNets", "Designer").value("thumbnails").toBool());
    QVERIFY(run());
    cv::Mat gray, mask, small, colour;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, mask, 97, 255, cv::THRESH_BINARY);
    // 512 x 480 fits 96 x 72 at 0.15: 77 x 72.
    cv::resize(mask, small, cv::Size(77, 72), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, colour, cv::COLOR_GRAY2RGB);
    const QImage t = w_->scene()->blockItem(thr)->thumbnail();
    QCOMPARE(t.size(), QSize(77, 72));
    QCOMPARE(differingRows(t.convertToFormat(QImage::Format_RGB888), colour), 0);
    cv::resize(cv::imread(kFruits.toStdString()), small, cv::Size(77, 72), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, colour, cv::COLOR_BGR2RGB);
    QCOMPARE(differingRows(w_->scene()->blockItem(load)->thumbnail().convertToFormat(QImage::Format_RGB888), colour), 0);
    QVERIFY(w_->scene()->blockItem(count)->thumbnail().isNull());  // a number, no picture
    QCOMPARE(height(thr), hThr + 72 + 6);
    QCOMPARE(height(load), hLoad + 72 + 6);
    QCOMPARE(height(count), hCount);
    // On the screen: the thumbnail's centre pixel is the mask's there.
    settle(100);
    BlockItem* item = w_->scene()->blockItem(thr);
    const QImage screen = viewport()->grab().toImage();
    saveShot(screen, "designer-thumbnails");
    // The thumbnail's rectangle on the screen shows the thumbnail (scaled as the canvas is
    // zoomed): nearly every pixel within a small difference, edges aside.
    const QRectF tr = item->thumbnailRect();
    const QPoint topLeft = toView(item->mapToScene(tr.topLeft())) * screen.devicePixelRatio();
    const QPoint bottomRight = toView(item->mapToScene(tr.bottomRight())) * screen.devicePixelRatio();
    const QRect shown = QRect(topLeft, bottomRight).adjusted(1, 1, -1, -1);
    QVERIFY(shown.width() > 20 && shown.height() > 20);
    const QImage drawn = screen.copy(shown).convertToFormat(QImage::Format_Grayscale8);
    const QImage want = t.scaled(shown.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation).convertToFormat(QImage::Format_Grayscale8);
    int agree = 0, tried = 0;
    for (int y = 0; y < drawn.height(); ++y)
      for (int x = 0; x < drawn.width(); ++x, ++tried) agree += std::abs(qGray(drawn.pixel(x, y)) - qGray(want.pixel(x, y))) < 64;
    qInfo("thumbnail %dx%d shown %dx%d; %d of %d screen pixels agree with it", t.width(), t.height(), shown.width(),
          shown.height(), agree, tried);
    QVERIFY(agree >= tried * 9 / 10);
    // An edit rebuilds the items: the thumbnails stay until the next run.
    QCOMPARE(w_->setParam(thr, "value", "150"), QString());
    QVERIFY(!w_->scene()->blockItem(thr)->thumbnail().isNull());
    // Off: gone, the sizes back.
    thumbs->trigger();
    QVERIFY(!QSettings("ImageNets", "Designer").value("thumbnails").toBool());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());
    QVERIFY(w_->scene()->blockItem(load)->thumbnail().isNull());
    QCOMPARE(height(thr), hThr);
    QCOMPARE(height(load), hLoad);
    QVERIFY(run());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());
  }
};

INET_GUI_TEST_CLASS(DesignerRunsGui)
#include "TestDesignerRuns.moc"
