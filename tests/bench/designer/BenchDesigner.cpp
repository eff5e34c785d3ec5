// The Designer at scale. A generated net of 500 blocks (25 chains of 20 Test/ blocks, each chain
// also feeding every fourth block of the next: 595 links) is opened in the canvas (loading the
// .inet text and NetScene::setNet), and one full redraw of the canvas is timed at several zoom
// levels, as is a pan step and a redraw of the minimap. Each redraw is compared, in the same
// run, with a hand-written QPainter drawing of the same boxes, titles and curves into an image of
// the viewport's size (ratio = canvas / hand-written). The budgets of the brief: opening under
// 2 s, a redraw under 16 ms (budget counters are measured / budget; below 1 is within budget).
// Run under Xvfb: tests/gui/xvfb-run.sh build/<preset>/bin/inet_bench_designer

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QGraphicsItem>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "MainWindow.h"
#include "Minimap.h"
#include "ViewerWidget.h"
#include "logicnet/DataPath.h"
#include "logicnet/RemoteServer.h"
#include "logicnet/Session.h"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "NetScene.h"
#include "NetView.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/NetFile.h"
#include "logicnet/Param.h"
#include "logicnet/PluginManager.h"

using namespace inet;
using namespace inet::designer;

namespace {
constexpr int kChains = 25, kLength = 20;
constexpr QSize kViewport(1400, 900);

/// The .inet text of the generated net.
const std::string& bigNetText() {
  static const std::string text = [] {
    Net net;
    std::vector<std::vector<int>> ids(kChains);
    for (int c = 0; c < kChains; ++c)
      for (int i = 0; i < kLength; ++i) {
        int id = net.addBlock(i == 0 ? "Test/Constant" : "Test/Add");
        net.setPosition(id, i * 240.0, c * 120.0);
        ids[static_cast<std::size_t>(c)].push_back(id);
        auto out = [](int ii) { return std::string(ii == 0 ? "value" : "sum"); };
        if (i > 0) {
          std::string e = net.connect({ids[static_cast<std::size_t>(c)][static_cast<std::size_t>(i - 1)], out(i - 1), id, "a"});
          if (!e.empty()) throw std::runtime_error(e);
        }
        if (c > 0 && i % 4 == 1) {  // fan-out from the chain above
          std::string e = net.connect({ids[static_cast<std::size_t>(c - 1)][static_cast<std::size_t>(i)], out(i), id, "b"});
          if (!e.empty()) throw std::runtime_error(e);
        }
      }
    return saveNetToString(net);
  }();
  return text;
}

/// A window with the canvas on the generated net.
struct Canvas {
  std::unique_ptr<Net> net = loadNetFromString(bigNetText(), "generated.inet", ".");
  NetScene scene;
  QWidget window;
  NetView* view = new NetView(&window);
  Canvas() {
    scene.setNet(net.get());
    window.resize(kViewport);
    view->setScene(&scene);
    view->setGeometry(QRect(QPoint(0, 0), kViewport));
    window.show();
    for (int i = 0; i < 20; ++i) QApplication::processEvents();
  }
  void zoom(double z) {
    view->setTransform(QTransform::fromScale(z, z));
    view->centerOn(scene.itemsBoundingRect().center());
    QApplication::processEvents();
  }
};

/// The hand-written drawing of what the view shows: each block on screen as a rounded box with
/// a header and its title, each link on screen as a cubic curve.
struct HandDrawn {
  struct Box {
    QRectF r;
    QString title;
  };
  std::vector<Box> boxes;
  std::vector<QPainterPath> links;
  QImage target{kViewport, QImage::Format_ARGB32_Premultiplied};
  explicit HandDrawn(const Canvas& c) {
    for (QGraphicsItem* it : c.scene.items()) {
      if (auto* b = dynamic_cast<BlockItem*>(it)) boxes.push_back({b->sceneBoundingRect(), QString::number(b->blockId())});
    }
    for (const Link& l : c.net->links()) {
      QPointF a = c.scene.blockItem(l.fromBlock)->sceneBoundingRect().center();
      QPointF b = c.scene.blockItem(l.toBlock)->sceneBoundingRect().center();
      QPainterPath p(a);
      p.cubicTo(a + QPointF(60, 0), b - QPointF(60, 0), b);
      links.push_back(p);
    }
  }
  /// Draws what is visible; without `text` the titles are left out (what a level-of-detail
  /// drawing of a far-out view would skip).
  void draw(const QTransform& t, const QRectF& visibleScene, bool text = true) {
    QPainter p(&target);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(target.rect(), QColor(40, 40, 44));
    p.setTransform(t);
    p.setPen(QPen(QColor(120, 200, 120), 2));
    p.setBrush(Qt::NoBrush);
    for (const auto& l : links)
      if (visibleScene.intersects(l.boundingRect())) p.drawPath(l);
    for (const auto& b : boxes) {
      if (!visibleScene.intersects(b.r)) continue;
      p.setPen(QPen(Qt::black, 1));
      p.setBrush(QColor(70, 70, 76));
      p.drawRoundedRect(b.r, 6, 6);
      p.setBrush(QColor(60, 110, 170));
      p.drawRect(QRectF(b.r.topLeft(), QSizeF(b.r.width(), 22)));
      if (!text) continue;
      p.setPen(Qt::white);
      p.drawText(b.r.adjusted(6, 2, -6, 0), Qt::AlignLeft | Qt::AlignTop, b.title);
    }
  }
};

/// One canvas for all the redraw benchmarks, made on first use and deleted before the
/// application object.
Canvas*& canvasSlot() {
  static Canvas* c = nullptr;
  return c;
}
Canvas& canvas() {
  if (!canvasSlot()) canvasSlot() = new Canvas;
  return *canvasSlot();
}
HandDrawn& handDrawn() {
  static HandDrawn h(canvas());
  return h;
}

/// Wall time and this thread's CPU time since construction, in ns (the machine may be shared:
/// the CPU time is what the drawing itself cost, the wall time what a user would wait).
struct Clock {
  QElapsedTimer wallTimer;
  qint64 cpu0 = cpuNow();
  Clock() { wallTimer.start(); }
  static qint64 cpuNow() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<qint64>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }
  qint64 wall() const { return wallTimer.nsecsElapsed(); }
  qint64 cpu() const { return cpuNow() - cpu0; }
};

double ms(qint64 ns) { return static_cast<double>(ns) / 1e6; }

void BM_OpenNet(benchmark::State& state) {
  const std::string& text = bigNetText();
  qint64 total = 0;
  std::size_t blocks = 0, links = 0;
  for (auto _ : state) {
    QElapsedTimer t;
    t.start();
    auto net = loadNetFromString(text, "generated.inet", ".");
    NetScene scene;
    scene.setNet(net.get());
    total += t.nsecsElapsed();
    blocks = net->blockCount();
    links = net->links().size();
    benchmark::DoNotOptimize(scene.items().size());
  }
  const double avg = ms(total) / static_cast<double>(state.iterations());
  state.counters["blocks"] = static_cast<double>(blocks);
  state.counters["links"] = static_cast<double>(links);
  state.counters["open_ms"] = avg;
  state.counters["of_2s_budget"] = avg / 2000.0;
}
BENCHMARK(BM_OpenNet)->Unit(benchmark::kMillisecond);

/// One full redraw of the canvas at zoom state.range(0) percent (0: the whole net framed).
void BM_Redraw(benchmark::State& state) {
  Canvas& c = canvas();
  if (state.range(0) == 0) {
    c.view->frameAll();
    QApplication::processEvents();
  } else {
    c.zoom(static_cast<double>(state.range(0)) / 100.0);
  }
  HandDrawn& hand = handDrawn();
  const QRectF visible = c.view->mapToScene(c.view->viewport()->rect()).boundingRect();
  const QTransform toView = c.view->viewportTransform();
  qint64 canvas = 0, baseline = 0, cpu = 0, noText = 0;
  for (auto _ : state) {
    Clock t;
    c.view->viewport()->repaint();
    canvas += t.wall();
    cpu += t.cpu();
    Clock b;
    hand.draw(toView, visible);
    baseline += b.wall();
    Clock nt;
    hand.draw(toView, visible, false);
    noText += nt.wall();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["handdrawn_notext_ms"] = ms(noText) / n;
  int onScreen = 0;
  for (QGraphicsItem* it : c.scene.items(visible))
    if (dynamic_cast<BlockItem*>(it)) ++onScreen;
  state.counters["blocks_visible"] = onScreen;
  state.counters["redraw_ms"] = ms(canvas) / n;
  state.counters["redraw_cpu_ms"] = ms(cpu) / n;
  state.counters["handdrawn_ms"] = ms(baseline) / n;
  state.counters["ratio"] = static_cast<double>(canvas) / static_cast<double>(std::max<qint64>(baseline, 1));
  state.counters["of_16ms_budget"] = ms(canvas) / n / 16.0;
}
BENCHMARK(BM_Redraw)->Arg(0)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

/// One parameter edit in the 500-block net, as the canvas follows it: the net reports the change
/// and NetScene::sync() touches that block's item only. Compared, in the same run, with drawing
/// the whole net again (NetScene::setNet), which is what every edit cost before.
void BM_EditOneParam(benchmark::State& state) {
  auto net = loadNetFromString(bigNetText(), "generated.inet", ".");
  NetScene scene;
  scene.setNet(net.get());
  Block* b = net->blockByName("add100");
  if (!b) b = net->block(net->blockIds()[net->blockCount() / 2]);
  qint64 edit = 0, whole = 0;
  std::size_t touched = 0, built = 0;
  double bias = 0;
  for (auto _ : state) {
    bias += 1;
    Clock t;
    b->setParam("bias", bias);
    scene.sync();
    edit += t.wall();
    touched = scene.touchedBySync().size();
    const std::size_t before = scene.itemsBuilt();
    Clock w;
    scene.setNet(net.get());
    whole += w.wall();
    built = scene.itemsBuilt() - before;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["edit_ms"] = ms(edit) / n;
  state.counters["redraw_all_ms"] = ms(whole) / n;
  state.counters["items_touched"] = static_cast<double>(touched);
  state.counters["items_redrawn_all"] = static_cast<double>(built);
  state.counters["ratio"] = static_cast<double>(edit) / static_cast<double>(std::max<qint64>(whole, 1));
}
BENCHMARK(BM_EditOneParam)->Unit(benchmark::kMillisecond);

Minimap& minimap();

/// One pan step of 40 pixels with its redraw, at 50 % zoom; with state.range(0) == 1 the minimap
/// is shown and redrawn (its rectangle moves) as well.
void BM_PanStep(benchmark::State& state) {
  Canvas& c = canvas();
  c.zoom(0.5);
  Minimap* map = state.range(0) == 1 ? &minimap() : nullptr;
  HandDrawn& hand = handDrawn();
  qint64 canvas = 0, baseline = 0, cpu = 0;
  int dir = 1, steps = 0;
  for (auto _ : state) {
    Clock t;
    QScrollBar* h = c.view->horizontalScrollBar();
    h->setValue(h->value() + 40 * dir);
    c.view->viewport()->repaint();
    if (map) map->viewport()->repaint();
    canvas += t.wall();
    cpu += t.cpu();
    if (++steps % 20 == 0) dir = -dir;
    const QRectF visible = c.view->mapToScene(c.view->viewport()->rect()).boundingRect();
    Clock b;
    hand.draw(c.view->viewportTransform(), visible);
    baseline += b.wall();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pan_ms"] = ms(canvas) / n;
  state.counters["pan_cpu_ms"] = ms(cpu) / n;
  state.counters["handdrawn_ms"] = ms(baseline) / n;
  state.counters["ratio"] = static_cast<double>(canvas) / static_cast<double>(std::max<qint64>(baseline, 1));
  state.counters["of_16ms_budget"] = ms(canvas) / n / 16.0;
}
BENCHMARK(BM_PanStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

Minimap& minimap() {
  static Minimap* map = [] {
    Canvas& c = canvas();
    auto* m = new Minimap(c.view, &c.window);
    m->setGeometry(kViewport.width() - 260, kViewport.height() - 180, 250, 170);
    m->show();
    QApplication::processEvents();
    return m;
  }();
  return *map;
}

/// A redraw of the minimap as on every pan and zoom of the main view (its picture of the net
/// is kept; the rectangle is drawn on it), or (state.range(0) == 1) after a change of the net
/// (the whole net drawn again at the minimap's scale). The hand-written drawing draws every
/// block and link at the minimap's scale.
void BM_MinimapRedraw(benchmark::State& state) {
  Canvas& c = canvas();
  Minimap& map = minimap();
  c.zoom(1.0);
  HandDrawn& hand = handDrawn();
  hand.target = QImage(map.viewport()->size(), QImage::Format_ARGB32_Premultiplied);
  const QRectF all = c.scene.itemsBoundingRect();
  const QTransform toMap = map.viewportTransform();
  const bool rebuild = state.range(0) == 1;
  const int rendersBefore = map.renders();
  qint64 canvasNs = 0, baseline = 0, cpu = 0;
  for (auto _ : state) {
    Clock t;
    if (rebuild) map.refit();
    map.viewport()->repaint();
    canvasNs += t.wall();
    cpu += t.cpu();
    Clock b;
    hand.draw(toMap, all);
    baseline += b.wall();
  }
  hand.target = QImage(kViewport, QImage::Format_ARGB32_Premultiplied);
  const double n = static_cast<double>(state.iterations());
  state.counters["scene_renders"] = map.renders() - rendersBefore;
  state.counters["minimap_ms"] = ms(canvasNs) / n;
  state.counters["minimap_cpu_ms"] = ms(cpu) / n;
  state.counters["handdrawn_ms"] = ms(baseline) / n;
  state.counters["ratio"] = static_cast<double>(canvasNs) / static_cast<double>(std::max<qint64>(baseline, 1));
  state.counters["of_16ms_budget"] = ms(canvasNs) / n / 16.0;
}
BENCHMARK(BM_MinimapRedraw)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}  // namespace

/// Whether the window's viewer shows exactly the 8-bit gray image `want`.
bool viewerShows(MainWindow& w, const cv::Mat& want) {
  const QImage shown = w.viewer()->image().convertToFormat(QImage::Format_Grayscale8);
  cv::Mat s(shown.height(), shown.width(), CV_8UC1, const_cast<uchar*>(shown.constBits()), static_cast<std::size_t>(shown.bytesPerLine()));
  return s.size() == want.size() && cv::norm(s, want, cv::NORM_INF) == 0;
}

/// The medians of the framework's and the baseline's times (ms) and their ratio, as counters.
void setMedianCounters(benchmark::State& state, std::vector<double> frameworkMs, std::vector<double> baselineMs) {
  if (frameworkMs.empty() || baselineMs.empty()) return;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double rm = median(frameworkMs), lm = median(baselineMs);
  state.counters["framework_median_us"] = rm * 1000;
  state.counters["baseline_median_us"] = lm * 1000;
  state.counters["ratio_median"] = lm > 0 ? rm / lm : 0;
}

/// A parameter edited in the Designer and the net run (F5), until the viewer shows the result of
/// the pass that used it: attached to an engine in this process over loopback TCP (the edit and
/// the run go to it, the value comes back as PNG and is decoded), against the same Designer
/// running the net itself, interleaved. The paper's Table 4 net; the threshold's level
/// alternates. The edits are 100 ms apart, as a person's are at the fastest (the engine sends a
/// watched port at most 25 times a second).
void BM_RemoteEditToViewer(benchmark::State& state) {
  Session session(INET_SOURCE_DIR "/nets/gray-threshold.inet");
  remote::Server server(session, {.address = "127.0.0.1:0"});
  MainWindow attached, local;
  if (!attached.attach(QString::fromStdString(server.address()), {}, true) ||
      !local.openFile(INET_SOURCE_DIR "/nets/gray-threshold.inet", true)) {
    state.SkipWithError("cannot attach or open");
    return;
  }
  attached.show();
  local.show();
  auto prepare = [](MainWindow& w) {
    const int thr = w.net()->blockByName("threshold")->id();
    w.showPort(thr, "image");
    return thr;
  };
  const int thrA = prepare(attached), thrL = prepare(local);
  int level = 100;
  bool ok = true;
  auto wait = [](int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  };
  auto editAndRun = [&](MainWindow& w, int thr) {
    int done = 0;
    auto c = QObject::connect(&w, &MainWindow::runFinished, [&] { ++done; });
    w.setParam(thr, "value", QString::number(level));
    w.runNet();
    QElapsedTimer limit;
    limit.start();
    while (done == 0 && limit.elapsed() < 10000) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    QObject::disconnect(c);
    ok = ok && done > 0;
  };
  editAndRun(attached, thrA);  // the first runs fill the caches of both
  editAndRun(local, thrL);
  std::vector<double> remoteMs, localMs;
  for (auto _ : state) {
    level = level == 100 ? 150 : 100;
    wait(100);
    QElapsedTimer t;
    t.start();
    editAndRun(attached, thrA);
    const double r = static_cast<double>(t.nsecsElapsed()) / 1e6;
    t.restart();
    editAndRun(local, thrL);
    const double l = static_cast<double>(t.nsecsElapsed()) / 1e6;
    remoteMs.push_back(r);
    localMs.push_back(l);
    state.SetIterationTime(r / 1000);
  }
  if (!ok) state.SkipWithError("a run did not end within 10 s");
  // What the attached viewer shows is the threshold at the last level, as OpenCV computes it.
  cv::Mat g, t;
  cv::cvtColor(cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg"), g, cv::COLOR_BGR2GRAY);
  cv::threshold(g, t, level, 255, cv::THRESH_BINARY);
  if (!viewerShows(attached, t)) state.SkipWithError("the attached viewer does not show the expected result");
  setMedianCounters(state, remoteMs, localMs);
}
BENCHMARK(BM_RemoteEditToViewer)->UseManualTime()->Iterations(40)->Unit(benchmark::kMillisecond);

/// The paper's Table 4 net computed whole and its result shown, in a Designer that runs its nets
/// in an engine process of its own (Run > Run in a separate process) against one that runs them
/// in this process, interleaved: the image's file name alternates between two names of the same
/// file (so every block runs again), the net is run (F5), until the run has ended and the viewer
/// shows the thresholded image. What isolation costs the person at the Designer.
void BM_IsolatedTable4ToViewer(benchmark::State& state) {
  MainWindow isolated, local;
  isolated.setIsolatedRuns(true);
  local.setIsolatedRuns(false);
  if (!isolated.openFile(INET_SOURCE_DIR "/nets/gray-threshold.inet", true) ||
      !local.openFile(INET_SOURCE_DIR "/nets/gray-threshold.inet", true)) {
    state.SkipWithError("cannot open the net");
    return;
  }
  isolated.show();
  local.show();
  // The net names its image on the data search path; the edits give whole paths.
  const std::string image =
      findDataFile(INET_SOURCE_DIR "/nets", formatParam(local.net()->blockByName("load")->paramValue("path")));
  const auto link = std::filesystem::temp_directory_path() / "imagenets-bench-viewer-fruits.jpg";
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink(image, link, ec);
  auto prepare = [](MainWindow& w) {
    const int thr = w.net()->blockByName("threshold")->id();
    w.showPort(thr, "image");
    return w.net()->blockByName("load")->id();
  };
  const int loadI = prepare(isolated), loadL = prepare(local);
  bool ok = true;
  long i = 0;
  auto loadAndRun = [&](MainWindow& w, int load) {
    // Waited for in an event loop that sleeps, as the Designer's does (a loop that polls would
    // take a core from the run).
    QEventLoop loop;
    bool done = false;
    auto c = QObject::connect(&w, &MainWindow::runFinished, &loop, [&] {
      done = true;
      loop.quit();
    });
    QTimer::singleShot(20000, &loop, &QEventLoop::quit);
    w.setParam(load, "path", QString::fromStdString(i % 2 ? link.string() : image));
    w.runNet();
    if (!done) loop.exec();
    QObject::disconnect(c);
    ok = ok && done;
  };
  for (int k = 0; k < 3; ++k) {  // the engine process started, the caches of both filled
    ++i;
    loadAndRun(isolated, loadI);
    loadAndRun(local, loadL);
  }
  std::vector<double> isolatedMs, localMs;
  for (auto _ : state) {
    ++i;
    QElapsedTimer t;
    t.start();
    loadAndRun(isolated, loadI);
    const double r = static_cast<double>(t.nsecsElapsed()) / 1e6;
    t.restart();
    loadAndRun(local, loadL);
    const double l = static_cast<double>(t.nsecsElapsed()) / 1e6;
    isolatedMs.push_back(r);
    localMs.push_back(l);
    state.SetIterationTime(r / 1000);
  }
  std::filesystem::remove(link, ec);
  if (!ok) state.SkipWithError("a run did not end within 20 s");
  // Both viewers show the threshold of the image, as OpenCV computes it.
  cv::Mat g, want;
  cv::cvtColor(cv::imread(image), g, cv::COLOR_BGR2GRAY);
  cv::threshold(g, want, local.net()->blockByName("threshold")->param<double>("value"), 255, cv::THRESH_BINARY);
  for (MainWindow* w : {&isolated, &local})
    if (!viewerShows(*w, want)) state.SkipWithError("a viewer does not show the expected result");
  setMedianCounters(state, isolatedMs, localMs);
}
BENCHMARK(BM_IsolatedTable4ToViewer)->UseManualTime()->Iterations(200)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  PluginManager::loadGlobalOnce();
  if (!BlockRegistry::global().find("Test/Add")) {
    std::fprintf(stderr, "the test plug-in is not loaded: set INET_PLUGIN_PATH to the folder of inet_testblocks\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  delete canvasSlot();
  return 0;
}
