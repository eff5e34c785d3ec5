// Continuous runs in the Designer (Ctrl+F5): pass after pass on a video, checked frame for frame
// against cv::VideoCapture and cv::threshold; parameter edits applied between passes, structural
// edits refused; the end of a stream or a failure ends it; a net without a stream paces itself.

#include <QDockWidget>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

namespace {
const QString kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
}  // namespace

class DesignerContinuousGui : public DesignerFixture {
  Q_OBJECT

  /// video -> gray -> threshold(97), and video -> a Test/Sleep of `sleepMs` (each pass lasts that long).
  static QByteArray videoNet(int sleepMs) {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/VideoFile" name="video" x="0" y="0">
    <param name="path">)" + kVideo.toUtf8() + R"(</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="550" y="0">
    <param name="value">97</param>
  </block>
  <block id="4" type="Test/Sleep" name="sleep" x="275" y="260">
    <param name="ms">)" + QByteArray::number(sleepMs) + R"(</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="1" out="image" to="4" in="in"/>
</inet>
)";
  }

 private slots:
  // Run continuously (Ctrl+F5) on a video: pass after pass, each pass the next frame as
  // cv::VideoCapture reads it, in the viewer pixel for pixel; a parameter edit made during a
  // pass is the net's at once and the run's from the next pass on; a block deleted during the
  // run and brought back by undo: the run goes on without it and then with it, the video where
  // it was; Stop (Shift+F5) ends it; the event loop keeps ticking.
  INET_RUN_SERIAL void runContinuouslyFollowsTheVideo() {
    QVERIFY(QFile::exists(kVideo));
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "video.inet", videoNet(40)), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int video = n.blockByName("video")->id(), thr = n.blockByName("threshold")->id();
    w_->showPort(video, "image");
    w_->viewer()->setPinned(true);  // selecting a block later must not change what it shows
    w_->thumbnailsAction()->setChecked(true);  // made every pass too
    for (QWidget* p = w_->viewer(); p; p = p->parentWidget())  // the viewer's tab in front
      if (auto* d = qobject_cast<QDockWidget*>(p)) d->raise();
    QAction* cont = w_->runContinuouslyAction();
    QVERIFY(cont && cont->isCheckable() && !cont->isChecked());
    QCOMPARE(cont->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_F5));

    struct Pass {
      std::int64_t index;
      QImage shown;
      cv::Mat mask;
      double value;  // threshold.value when the pass started
    };
    std::vector<Pass> passes;
    double valueAtStart = -1;
    QMetaObject::Connection c1 = connect(w_->runner(), &RunController::started, this, [&] {
      const Block* b = n.block(thr);
      valueAtStart = b ? b->param<double>("value") : -1;
    });
    QMetaObject::Connection c2 = connect(w_.get(), &MainWindow::runFinished, this, [&] {
      // Passes that ran without the threshold, or whose threshold was deleted meanwhile, are not kept.
      if (w_->runner()->lastResult().status != RunStatus::Done || valueAtStart < 0 || !n.block(thr)) return;
      passes.push_back({n.block(video)->output("index").get<std::int64_t>(), w_->viewer()->image().copy(),
                        imageAt(thr, "image"), valueAtStart});
    });
    // The event loop's gaps while only the run goes on (not while the test clicks and types).
    EventLoopGaps gaps;
    gaps.measuring = false;
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ControlModifier);
    QVERIFY(cont->isChecked());
    QVERIFY(w_->runner()->isContinuous());
    // From the third pass on: the video is open, the viewer has laid out its first picture.
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 2, 20000);
    gaps.measuring = true;
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 8, 20000);
    gaps.measuring = false;
    QVERIFY2(status().contains("passes/s"), qPrintable(status()));
    // A structural edit while it runs: the threshold is deleted from the net at once; the run
    // takes that when its pass ends and goes on without it. Undo brings it back, the same way.
    clickBlock(thr);
    key(Qt::Key_Delete);
    QCOMPARE(w_->net()->blockCount(), std::size_t(3));
    QVERIFY(w_->runner()->isContinuous());
    const int passesBefore = w_->runner()->passes();
    QTRY_VERIFY_WITH_TIMEOUT(w_->runner()->passes() >= passesBefore + 3, 20000);  // without the threshold
    QVERIFY(w_->runner()->isContinuous());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    w_->undoStack()->undo();
    QCOMPARE(w_->net()->blockCount(), std::size_t(4));
    QCOMPARE(w_->net(), &n);  // the same net, restored in place
    const std::size_t recordedBefore = passes.size();
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= recordedBefore + 2, 20000);  // with it again
    // A parameter edit during a pass is the net's at once, the run's from the next pass on.
    QTRY_VERIFY_WITH_TIMEOUT(w_->runner()->isRunning(), 5000);
    const std::size_t editedDuring = passes.size();  // the index of this pass: it and those before use 97
    QCOMPARE(w_->setParam(thr, "value", "200"), QString());
    QCOMPARE(n.block(thr)->param<double>("value"), 200.0);
    // A value out of range is refused at once.
    QVERIFY(!w_->setParam(thr, "value", "300").isEmpty());
    // Another net is not opened while it runs.
    QVERIFY(!w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QCOMPARE(w_->net(), &n);
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= editedDuring + 1, 20000);
    gaps.measuring = true;
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= editedDuring + 8, 20000);
    gaps.measuring = false;
    QCOMPARE(n.block(thr)->param<double>("value"), 200.0);
    QCOMPARE(w_->undoStack()->text(w_->undoStack()->index() - 1), QString("Set threshold.value"));
    // Stop.
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ShiftModifier);
    QVERIFY(ended.wait(10000) || ended.size() == 1);
    gaps.stop();
    const std::size_t stoppedAt = passes.size();
    const int passesMade = w_->runner()->passes();  // with those not recorded (no threshold)
    settle(300);
    QCOMPARE(passes.size(), stoppedAt);
    QVERIFY(!w_->runner()->isRunning());
    QVERIFY(!w_->runner()->isContinuous());
    QVERIFY(!cont->isChecked());
    shot(w_.get(), "designer-continuous");
    QVERIFY2(status().contains(QString("stopped after %1 passes").arg(passesMade)), qPrintable(status()));
    QCOMPARE(w_->runner()->passes(), passesMade);  // the pass cancelled does not count
    QVERIFY(passesMade >= static_cast<int>(stoppedAt) + 3);
    qInfo("%s; %d ticks of 10 ms while it ran, largest gap of the event loop %.1f ms", qPrintable(status()), gaps.ticks,
          gaps.worstMs());
    disconnect(c1);
    disconnect(c2);

    // Every pass: the next frame, shown as OpenCV reads it; the mask of the level of its pass.
    cv::VideoCapture cap(kVideo.toStdString(), cv::CAP_FFMPEG);
    QVERIFY(cap.isOpened());
    int changed = 0, at200 = 0, skipped = 0;
    std::int64_t frameIndex = -1;
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const Pass& p = passes[k];
      // Passes without the threshold were not recorded: the video went on meanwhile.
      QVERIFY(p.index > frameIndex);
      cv::Mat frame, rgb, gray, ref;
      while (frameIndex < p.index) {
        QVERIFY(cap.read(frame));
        ++frameIndex;
      }
      skipped += static_cast<int>(k > 0 && p.index > passes[k - 1].index + 1);
      cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
      QCOMPARE(differingRows(p.shown, rgb), 0);
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
      cv::threshold(gray, ref, p.value, 255, cv::THRESH_BINARY);
      QCOMPARE(differing(p.mask, ref), 0);
      QCOMPARE(p.value, k <= editedDuring ? 97.0 : 200.0);
      at200 += p.value == 200.0;
      if (k > 0) changed += p.shown != passes[k - 1].shown;
    }
    qInfo("%zu passes, %d with the new level, the picture changed %d times", passes.size(), at200, changed);
    QVERIFY(at200 >= 3);
    QCOMPARE(skipped, 1);  // one run of passes without the threshold, and the video went on
    // The thumbnail of the video block is that of the frame it holds now (the pass cancelled by
    // Stop may have read one more).
    {
      cv::Mat lastFrame, small, rgb;
      cv::VideoCapture again(kVideo.toStdString(), cv::CAP_FFMPEG);
      const std::int64_t index = n.block(video)->output("index").get<std::int64_t>();
      QVERIFY(index + 1 >= static_cast<std::int64_t>(passes.size()));
      for (std::int64_t k = 0; k <= index; ++k) QVERIFY(again.read(lastFrame));
      cv::resize(lastFrame, small, cv::Size(96, 72), 0, 0, cv::INTER_AREA);  // 768 x 576 at 0.125
      cv::cvtColor(small, rgb, cv::COLOR_BGR2RGB);
      const QImage t = w_->scene()->blockItem(video)->thumbnail().convertToFormat(QImage::Format_RGB888);
      QCOMPARE(t.size(), QSize(96, 72));
      QCOMPARE(differingRows(t, rgb), 0);
    }
    QCOMPARE(changed, static_cast<int>(passes.size()) - 1);
    QVERIFY(gaps.ticks > 20);
    // Printed above, not asserted: while the net keeps both cores busy (decoding, thresholding)
    // the GUI thread competes with the executor's threads for them. guiStaysResponsiveDuringLongRun
    // and guiStaysResponsiveDuringHeavyRun assert the 50 ms.
    // Editing works again.
    QVERIFY(w_->undoStack()->canUndo());
    QVERIFY(w_->scene()->blockItem(thr));
  }

  // The end of the stream ends a continuous run by itself, and so does a failure (naming the block).
  void runContinuouslyEndsWithTheStream() {
    QTemporaryDir dir;
    const QByteArray frames = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Frames" name="frames" x="0" y="0">
    <param name="width">64</param>
    <param name="height">48</param>
    <param name="count">5</param>
  </block>
  <block id="2" type="Measure/CountNonZero" name="count" x="275" y="0"/>
  <link from="1" out="image" to="2" in="image"/>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "frames.inet", frames), true));
    QSignalSpy passes(w_.get(), &MainWindow::runFinished);
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    w_->runContinuouslyAction()->trigger();
    QVERIFY(ended.wait(20000));
    QCOMPARE(passes.size(), 5);
    QCOMPARE(w_->runner()->passes(), 5);
    QVERIFY(w_->runner()->lastResult().endOfStream);
    QVERIFY2(status().startsWith("Continuous run: end of stream after 5 passes"), qPrintable(status()));
    QVERIFY(!w_->runContinuouslyAction()->isChecked());
    settle(200);
    QCOMPARE(passes.size(), 5);

    // A failing block ends it after its first pass; the status bar and the event log name it.
    const QByteArray failing = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/no/such/folder/missing.png</param>
  </block>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "failing.inet", failing), true));
    passes.clear();
    ended.clear();
    const int logRows = w_->logTable()->rowCount();
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ControlModifier);
    QVERIFY(ended.wait(20000));
    QCOMPARE(passes.size(), 1);
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Failed);
    QVERIFY2(status().startsWith("Continuous run: failed in 'load' after 1 pass"), qPrintable(status()));
    bool logged = false;
    for (int r = logRows; r < w_->logTable()->rowCount(); ++r)
      logged = logged || (w_->logTable()->item(r, 3)->text().contains("missing.png") && w_->logTable()->item(r, 2)->data(Qt::UserRole).toInt() == 1);
    QVERIFY2(logged, "no error naming the block in the event log");
    QVERIFY(!w_->runContinuouslyAction()->isChecked());
  }

  // A net without a stream source runs continuously too, at most 50 passes a second; a
  // parameter change shows in a later pass; a block dragged meanwhile moves (an edit like any
  // other) and the run goes on; unchecking the action stops it.
  void runContinuouslyWithoutAStream() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id(), count = n.blockByName("count")->id();
    QSignalSpy passes(w_.get(), &MainWindow::runFinished);
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    QElapsedTimer clock;
    clock.start();
    w_->runContinuouslyAction()->setChecked(true);
    QVERIFY(w_->runner()->isContinuous());
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 5, 20000);
    settle(400);
    const qint64 ms = clock.elapsed();
    const int seen = static_cast<int>(passes.size());
    qInfo("%d passes in %lld ms", seen, static_cast<long long>(ms));
    QVERIFY2(seen <= ms / 20 + 1, "more than one pass in 20 ms");
    // The level: the masks of later passes follow it.
    QCOMPARE(w_->setParam(thr, "value", "150"), QString());
    const int at = static_cast<int>(passes.size());
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= at + 2, 20000);
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 150, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(imageAt(thr, "image"), ref), 0);
    QCOMPARE(n.block(count)->output("count").get<std::int64_t>(), static_cast<std::int64_t>(cv::countNonZero(ref)));
    // A block dragged while it runs moves, and the run goes on.
    const QPointF before = w_->scene()->blockItem(count)->pos();
    const int movedAt = static_cast<int>(passes.size());
    drag(headerAt(count), headerAt(count) + QPoint(0, 120));
    settle(100);
    const QPointF after = w_->scene()->blockItem(count)->pos();
    QVERIFY2(after.y() > before.y() + 60, qPrintable(QString("%1 -> %2").arg(before.y()).arg(after.y())));
    QCOMPARE(n.position(count), (std::pair<double, double>{after.x(), after.y()}));
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= movedAt + 2, 20000);
    QVERIFY(w_->runner()->isContinuous());
    // Unchecked: it stops.
    w_->runContinuouslyAction()->setChecked(false);
    QVERIFY(ended.wait(10000) || ended.size() == 1);
    QVERIFY(!w_->runner()->isContinuous());
    QVERIFY2(status().startsWith("Continuous run: stopped after"), qPrintable(status()));
    const int stopped = static_cast<int>(passes.size());
    settle(200);
    QCOMPARE(static_cast<int>(passes.size()), stopped);
    // Undo takes back the move, then the level (the net is restored in place: `n` stays).
    QVERIFY(w_->undoStack()->canUndo());
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(n.position(count), (std::pair<double, double>{before.x(), before.y()}));
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(n.block(thr)->param<double>("value"), 97.0);
  }
};

INET_GUI_TEST_CLASS(DesignerContinuousGui)
#include "TestDesignerContinuous.moc"
