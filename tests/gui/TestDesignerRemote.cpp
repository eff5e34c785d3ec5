// The Designer attached to an engine in another process (inet-run --serve on loopback): the
// remote net shown as if opened, runs and parameter edits going to the engine, the viewer
// showing the engine's results pixel for pixel as OpenCV computes them, the log its events, the
// status bar where the net runs; a killed engine shown and retried with the net kept; detaching
// leaving the engine's run going; a wrong token refused.

#include <QAction>
#include <mutex>
#include <QDir>
#include <QDoubleSpinBox>
#include <QTableWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ChildProcess.h"
#include "ServedEngine.h"
#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "EngineProcess.h"
#include "NetScene.h"
#include "RemoteEngine.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "view3d/Scene3D.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"
#include "ResultViews.h"
#include "logicnet/NetFile.h"
#include "logicnet/RemoteClient.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

namespace {

cv::Mat thresholdRgb(double level) {
  cv::Mat g, t, rgb;
  cv::cvtColor(cv::imread(kFruits.toStdString()), g, cv::COLOR_BGR2GRAY);
  cv::threshold(g, t, level, 255, cv::THRESH_BINARY);
  cv::cvtColor(t, rgb, cv::COLOR_GRAY2RGB);
  return rgb;
}

bool logHas(MainWindow& w, const QString& part) {
  QTableWidget* log = w.logTable();
  for (int r = 0; r < log->rowCount(); ++r)
    for (int c = 0; c < log->columnCount(); ++c)
      if (log->item(r, c) && log->item(r, c)->text().contains(part)) return true;
  return false;
}

}  // namespace

class DesignerRemoteGui : public DesignerFixture {
  Q_OBJECT

 private slots:
  // Attach to inet-run --serve (the paper's Table 4 net): the net appears as if opened, the
  // status bar says where it runs; F5 runs it there and the viewer shows its result as OpenCV
  // computes it; a parameter typed into the property editor goes to the engine and the next
  // run's result follows it; the engine's events are in the log.
  void attachRunsAndTunesTheRemoteNet() {
    inet::test::ChildProcess engine(INET_RUN, {INET_SOURCE_DIR "/nets/gray-threshold.inet", "--serve", "127.0.0.1:0", "--idle", "--quiet"});
    const std::string address = inet::test::servedAddress(engine);
    QVERIFY(!address.empty());
    const QString addr = QString::fromStdString(address);
    QVERIFY(w_->attach(addr, {}, true));
    QVERIFY(w_->isAttached());
    const Net& n = *w_->net();
    QCOMPARE(static_cast<int>(n.blockCount()), 3);
    const int thr = n.blockByName("threshold")->id();
    QVERIFY2(w_->whereText().contains("Runs on") && w_->whereText().contains(addr), qPrintable(w_->whereText()));
    QVERIFY2(w_->whereText().contains(QString("pid %1").arg(engine.pid())), qPrintable(w_->whereText()));
    QVERIFY(w_->windowTitle().contains(addr));
    QVERIFY(logHas(*w_, "Attached to the engine at " + addr));

    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QTRY_COMPARE_WITH_TIMEOUT(differingRows(w_->viewer()->image(), thresholdRgb(128)), 0, 10000);
    QVERIFY2(w_->viewer()->what() == "threshold.image", qPrintable(w_->viewer()->what()));

    // The property editor: the value goes to the engine.
    clickBlock(thr);
    auto* value = editor<QDoubleSpinBox>("param-value");
    QVERIFY(value);
    typeInto(value, "200");
    QCOMPARE(n.block(thr)->param<double>("value"), 200.0);
    remote::Client probe(address);
    QTRY_VERIFY_WITH_TIMEOUT(QString::fromStdString(probe.net().text).contains("<param name=\"value\">200</param>"), 10000);
    QVERIFY(run());
    QTRY_COMPARE_WITH_TIMEOUT(differingRows(w_->viewer()->image(), thresholdRgb(200)), 0, 10000);
    QVERIFY2(!w_->viewer()->isOutOfDate(), "the engine's pass made the shown value current");
    QVERIFY(logHas(*w_, "set threshold.value = 200"));  // the engine's own event
    QDir().mkpath(INET_BINARY_DIR "/screenshots");
    w_->grab().save(INET_BINARY_DIR "/screenshots/designer-attached.png");
    // A structural edit goes over as the whole net.
    QCOMPARE(w_->setParam(thr, "type", "binary_inv"), QString());
    QTRY_VERIFY_WITH_TIMEOUT(QString::fromStdString(probe.net().text).contains("binary_inv"), 10000);
    engine.signal(SIGINT);
    QCOMPARE(engine.wait(), 0);
  }

  // The 3D view shows the engine's point clouds and clusters (nets/table-objects.inet): the
  // cloud a click on its port shows has the points the engine computed, as many as a local
  // run of the same net gives.
  void theThreeDViewShowsTheEnginesClouds() {
    inet::test::ChildProcess engine(INET_RUN, {INET_SOURCE_DIR "/nets/table-objects.inet", "--serve", "127.0.0.1:0", "--idle", "--quiet"});
    const std::string address = inet::test::servedAddress(engine);
    QVERIFY(!address.empty());
    QVERIFY(w_->attach(QString::fromStdString(address), {}, true));
    const int down = w_->net()->blockByName("downsample")->id(), objects = w_->net()->blockByName("objects")->id();
    QVERIFY(run());
    w_->showPort(down, "cloud", true);
    w_->showPort(objects, "clusters", true);
    View3DPanel* p3 = w_->results()->view3D();
    QTRY_VERIFY_WITH_TIMEOUT(p3->layerKeys().contains("downsample.cloud") && p3->layerKeys().contains("objects.clusters"), 10000);
    // The engine's own count of the points, asked for by a client of its own.
    remote::Client probe(address);
    std::mutex m;
    std::int64_t points = -1;
    remote::WatchHandler h;
    h.value = [&](const remote::RemoteValue& v) {
      if (v.empty) return;
      std::lock_guard l(m);
      points = v.toValue().get<std::int64_t>();
    };
    auto watch = probe.watch({.ports = {"downsample.points"}}, h);
    QTRY_VERIFY_WITH_TIMEOUT([&] { std::lock_guard l(m); return points > 0; }(), 10000);
    const Scene3D& scene = p3->view()->scene();
    QTRY_VERIFY_WITH_TIMEOUT(scene.layer("downsample.cloud") &&
                                 static_cast<std::int64_t>(scene.layer("downsample.cloud")->geometry.points.size()) == points, 10000);
    QCOMPARE(scene.layer("downsample.cloud")->kind, LayerKind::Cloud);
    QCOMPARE(scene.layer("objects.clusters")->kind, LayerKind::Clouds);
    QVERIFY(!scene.layer("objects.clusters")->geometry.points.empty());
    p3->view()->fitView();
    settle(300);
    View3DPanel::grabWithViews(w_.get()).save(INET_BINARY_DIR "/screenshots/designer-attached-3d.png");
  }

  // A continuous run on the engine, then the engine is killed: the Designer says so (status
  // bar, log), keeps the net with an edit made meanwhile, and once an engine answers at the
  // address again it reconnects and hands it the edited net.
  void aKilledEngineIsShownRetriedAndGetsTheNetKept() {
    QTemporaryDir dir;
    const QString file = writeFile(dir, "counter.inet", R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Counter" name="counter" x="0" y="0"/>
  <block id="2" type="Test/Pass" name="pass" x="275" y="0"/>
  <link from="1" out="count" to="2" in="in"/>
</inet>
)");
    auto engine = std::make_unique<inet::test::ChildProcess>(INET_RUN, std::vector<std::string>{file.toStdString(), "--serve", "127.0.0.1:0", "--idle", "--quiet"});
    const std::string address = inet::test::servedAddress(*engine);
    QVERIFY(!address.empty());
    QVERIFY(w_->attach(QString::fromStdString(address), {}, true));
    QSignalSpy passes(w_->runner(), &RunController::finished);
    w_->runContinuouslyAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 3, 20000);
    QVERIFY(w_->runner()->isContinuous());
    engine->signal(SIGKILL);
    QCOMPARE(engine->wait(), 128 + SIGKILL);
    QTRY_VERIFY_WITH_TIMEOUT(w_->whereText().contains("Lost"), 15000);
    QVERIFY(!w_->runner()->isRunning());
    QVERIFY(logHas(*w_, "Lost the engine"));
    QCOMPARE(static_cast<int>(w_->net()->blockCount()), 2);  // the net is kept
    const int counter = w_->net()->blockByName("counter")->id();
    QCOMPARE(w_->setParam(counter, "limit", "5"), QString());
    // An engine at the same address again (the robot restarted it).
    engine = std::make_unique<inet::test::ChildProcess>(INET_RUN, std::vector<std::string>{file.toStdString(), "--serve", address, "--idle", "--quiet"});
    QVERIFY(!inet::test::servedAddress(*engine).empty());
    QTRY_VERIFY_WITH_TIMEOUT(w_->whereText().contains("Runs on"), 20000);
    remote::Client probe(address);
    QTRY_VERIFY_WITH_TIMEOUT(QString::fromStdString(probe.net().text).contains("<param name=\"limit\">5</param>"), 10000);
    QVERIFY(logHas(*w_, "Connected again"));
  }

  // Detach while the engine runs continuously: its run goes on; the net stays shown as a net
  // of the Designer's own, which runs here again.
  // Runs in the engine process (the default): a block that segfaults, aborts, divides by zero,
  // hangs past the time limit or exhausts the memory limit takes that process down, never the
  // Designer: the block is marked with the signal or the limit, the log says so, every edit
  // stays, and the next run goes to a new engine at once.
  void anEngineProcessSurvivesEveryWayABlockCanCrash() {
    w_->setIsolatedRuns(true);
    QVERIFY(w_->engineProcess());
    w_->engineProcess()->setLimits({.memoryLimitMiB = 1024, .blockTimeLimitSeconds = 1});
    QTemporaryDir dir;
    const QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Constant" name="source" x="0" y="0"/>
  <block id="2" type="Test/Crash" name="boom" x="300" y="0">
    <param name="megabytes">8192</param>
  </block>
  <link from="1" out="value" to="2" in="in"/>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "crash.inet", net), true));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const int boom = w_->net()->blockByName("boom")->id();
    struct Way {
      const char* how;
      const char* note;  // on the block
      const char* log;   // in the event log
    };
    const Way ways[] = {
        {"segfault", "crashed: SIGSEGV", "block 'boom' (Test/Crash) crashed: SIGSEGV"},
        {"abort", "crashed: SIGABRT", "block 'boom' (Test/Crash) crashed: SIGABRT"},
        {"divide", "crashed: SIGFPE", "block 'boom' (Test/Crash) crashed: SIGFPE"},
        {"hang", "hung: past the time limit", "block 'boom' (Test/Crash) ran past the time limit"},
        {"allocate", "out of memory", "block 'boom' (Test/Crash) exhausted the memory limit of 1024 MiB"},
    };
    int pid = w_->engineProcess()->pid();
    for (const Way& way : ways) {
      QVERIFY(w_->setParam(boom, "how", way.how).isEmpty());
      QVERIFY2(run(), way.how);
      QCOMPARE(w_->runner()->lastResult().status, RunStatus::Failed);
      QVERIFY2(w_->scene()->blockItem(boom)->note().startsWith(way.note),
               qPrintable(QString("%1: %2").arg(way.how, w_->scene()->blockItem(boom)->note())));
      QVERIFY2(logHas(*w_, way.log), way.how);
      // Every edit is there; the engine is a new one, ready for the next run.
      QCOMPARE(w_->net()->block(boom)->param<std::string>("how"), std::string(way.how));
      QVERIFY(w_->isModified());
      QTRY_VERIFY_WITH_TIMEOUT(w_->engineProcess()->pid() != 0 && w_->engineProcess()->pid() != pid, 5000);
      pid = w_->engineProcess()->pid();
      qInfo("%s: engine started again in %lld ms", way.how, static_cast<long long>(w_->engineProcess()->lastStartMs()));
    }
    // The undo history is whole: one step back gives the net as it was before the edits.
    w_->undoStack()->undo();
    QCOMPARE(w_->net()->block(boom)->param<std::string>("how"), std::string("none"));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QVERIFY(w_->scene()->blockItem(boom)->note().isEmpty());  // (it ran again: the mark is gone)
    QCOMPARE(w_->net()->block(boom)->outputValues().at(0).get<std::int64_t>(), std::int64_t{1});
    w_->grab().save(QDir(INET_BINARY_DIR).filePath("tests/gui/designer-survived-crashes.png"));
  }

  void detachLeavesTheEngineRunning() {
    inet::test::ChildProcess engine(INET_RUN, {INET_SOURCE_DIR "/nets/gray-threshold.inet", "--serve", "127.0.0.1:0", "--idle", "--quiet"});
    const std::string address = inet::test::servedAddress(engine);
    QVERIFY(!address.empty());
    QVERIFY(w_->attach(QString::fromStdString(address), {}, true));
    QSignalSpy passes(w_->runner(), &RunController::finished);
    w_->runContinuouslyAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 2, 20000);
    w_->detach();
    QVERIFY(!w_->isAttached());
    QVERIFY(w_->whereText().isEmpty());
    remote::Client probe(address);
    const std::uint64_t before = probe.net().passes;
    QTRY_VERIFY_WITH_TIMEOUT(probe.net().passes > before + 2, 10000);
    QVERIFY(probe.net().running);
    probe.stop();
    QVERIFY(run());  // here, with the Designer's own engine (its process, or this one)
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QVERIFY(w_->runner()->executor() != nullptr ||
            (w_->engineProcess() && w_->runner()->remote() == w_->engineProcess()->current()));
  }

  // An engine that needs a token: attaching without the right one is refused with a message
  // that says so, and nothing is shown as attached.
  void aWrongTokenIsRefused() {
    qputenv("INET_ENGINE_TOKEN", "the-right-token");
    inet::test::ChildProcess engine(INET_RUN, {INET_SOURCE_DIR "/nets/gray-threshold.inet", "--serve", "127.0.0.1:0", "--idle", "--quiet"});
    qunsetenv("INET_ENGINE_TOKEN");
    const std::string address = inet::test::servedAddress(engine);
    QVERIFY(!address.empty());
    QVERIFY(!w_->attach(QString::fromStdString(address), "a-wrong-token", true));
    QVERIFY(!w_->isAttached());
    QVERIFY(logHas(*w_, "token"));
    QVERIFY(w_->attach(QString::fromStdString(address), "the-right-token", true));
  }
};

INET_GUI_TEST_CLASS(DesignerRemoteGui)
#include "TestDesignerRemote.moc"
