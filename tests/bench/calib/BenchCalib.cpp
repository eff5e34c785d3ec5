// The camera-calibration net of the paper's Fig. 7 (13 views -> 13 chessboard detections ->
// one calibration), and the same from a folder with a Net/ForEach, against hand-written
// baselines doing the same work in the same process:
//  - the same OpenCV calls in a serial loop (the detection speed-up of the parallel net), and
//  - a oneTBB flow graph of the same shape (the engine's end-to-end overhead).
// Each benchmark prints framework_us, baseline_us and ratio = framework / baseline.

#include <tbb/blocked_range.h>
#include <tbb/flow_graph.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "Compare.h"
#include "Scaling.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"

using namespace inet;

namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data";
constexpr int kThreads = 2;

std::vector<std::string> files() {
  std::vector<std::string> f;
  for (int i = 1; i <= 14; ++i)
    if (i != 10) f.push_back(kData + "/left" + (i < 10 ? "0" : "") + std::to_string(i) + ".jpg");
  return f;
}

// One view, exactly as IO/LoadImage (gray) + Calibration/FindChessboard with their defaults.
std::vector<cv::Point2f> detect(const std::string& file) {
  cv::Mat gray = cv::imread(file, cv::IMREAD_GRAYSCALE);
  std::vector<cv::Point2f> c;
  if (cv::findChessboardCorners(gray, cv::Size(9, 6), c, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    cv::cornerSubPix(gray, c, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
  else
    c.clear();
  return c;
}

double calibrate(const std::vector<std::vector<cv::Point2f>>& views) {
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  std::vector<cv::Point3f> board;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 9; ++j) board.emplace_back(float(j * 25.0), float(i * 25.0), 0.f);
  for (const auto& v : views)
    if (!v.empty()) {
      obj.push_back(board);
      img.push_back(v);
    }
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
  std::vector<cv::Mat> rv, tv;
  return cv::calibrateCamera(obj, img, cv::Size(640, 480), K, D, rv, tv);
}

/// A demo net without its SaveCamera block (the baselines write no file).
std::unique_ptr<Net> withoutSave(const std::string& name) {
  auto net = loadNet(std::string(INET_SOURCE_DIR) + "/nets/" + name);
  if (Block* save = net->blockByName("save")) net->removeBlock(save->id());
  return net;
}

/// The Fig. 7 layout: 13 LoadImage -> FindChessboard chains into one calibration.
std::unique_ptr<Net> calibrationNet() { return withoutSave("calibrate-camera-fig7.inet"); }
/// The same from a folder: IO/ListFiles -> Net/ForEach(find-board.inet) -> the calibration.
std::unique_ptr<Net> forEachNet() { return withoutSave("calibrate-camera.inet"); }

/// The 13 LoadImage -> FindChessboard chains of the calibration net, without the calibration.
std::unique_ptr<Net> detectionNet() {
  auto net = calibrationNet();
  net->removeBlock(net->blockByName("calibrate")->id());
  return net;
}

RunOptions options() {
  RunOptions o;
  o.threads = kThreads;
  o.incremental = false;  // every pass recomputes every block, as the baselines do
  return o;
}

void check(const RunResult& r) {
  if (r.status != RunStatus::Done) {
    std::cerr << "the net failed: " << (r.failures.empty() ? std::string("invalid") : r.failures.front().text) << "\n";
    std::exit(1);
  }
}

void BM_DetectNetVsSerialLoop(benchmark::State& state) {
  auto net = detectionNet();
  Executor ex(*net, options());
  check(ex.run());
  const auto f = files();
  bench::compare(
      state, [&] { check(ex.run()); },
      [&] {
        for (const auto& file : f) benchmark::DoNotOptimize(detect(file));
      },
      static_cast<double>(f.size()));
  state.counters["speedup"] = state.counters["ratio"] > 0 ? 1.0 / state.counters["ratio"] : 0;
}
BENCHMARK(BM_DetectNetVsSerialLoop)->UseManualTime()->Unit(benchmark::kMillisecond);

/// The 13 detections as a hand-written oneTBB flow graph on `threads` threads. The graph is made
/// inside its arena: a graph runs its tasks in the arena it was made in.
struct TbbDetect {
  using Node = tbb::flow::continue_node<tbb::flow::continue_msg>;
  tbb::task_arena arena{kThreads};
  std::unique_ptr<tbb::flow::graph> g;
  std::unique_ptr<tbb::flow::broadcast_node<tbb::flow::continue_msg>> start;
  std::vector<std::unique_ptr<Node>> nodes;
  std::vector<std::vector<cv::Point2f>> views;
  explicit TbbDetect(const std::vector<std::string>& f) : views(f.size()) {
    arena.execute([&] {
      g = std::make_unique<tbb::flow::graph>();
      start = std::make_unique<tbb::flow::broadcast_node<tbb::flow::continue_msg>>(*g);
      for (std::size_t i = 0; i < f.size(); ++i) {
        nodes.push_back(std::make_unique<Node>(*g, [this, &f, i](const tbb::flow::continue_msg&) { views[i] = detect(f[i]); }));
        tbb::flow::make_edge(*start, *nodes.back());
      }
    });
  }
  void run() {
    arena.execute([&] {
      start->try_put(tbb::flow::continue_msg());
      g->wait_for_all();
    });
  }
};

// The net's own speed-up: the same detection net on 2 threads against 1 thread.
void BM_DetectNetTwoThreadsVsOne(benchmark::State& state) {
  auto two = detectionNet(), one = detectionNet();
  RunOptions o1 = options();
  o1.threads = 1;
  Executor ex2(*two, options()), ex1(*one, o1);
  check(ex2.run());
  check(ex1.run());
  bench::compare(
      state, [&] { check(ex2.run()); }, [&] { check(ex1.run()); }, 13.0);
  state.counters["speedup"] = state.counters["ratio"] > 0 ? 1.0 / state.counters["ratio"] : 0;
}
BENCHMARK(BM_DetectNetTwoThreadsVsOne)->UseManualTime()->Unit(benchmark::kMillisecond);

// What a hand-written parallel version gains over the serial loop on this machine, right now:
// the ceiling for the net's detection speed-up (here "framework" is the oneTBB graph).
void BM_DetectTbbFlowGraphVsSerialLoop(benchmark::State& state) {
  const auto f = files();
  TbbDetect tbbDetect(f);
  tbbDetect.run();
  bench::compare(
      state, [&] { tbbDetect.run(); },
      [&] {
        for (const auto& file : f) benchmark::DoNotOptimize(detect(file));
      },
      static_cast<double>(f.size()));
  state.counters["speedup"] = state.counters["ratio"] > 0 ? 1.0 / state.counters["ratio"] : 0;
}
BENCHMARK(BM_DetectTbbFlowGraphVsSerialLoop)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_DetectNetVsTbbFlowGraph(benchmark::State& state) {
  auto net = detectionNet();
  Executor ex(*net, options());
  check(ex.run());
  const auto f = files();
  TbbDetect tbbDetect(f);
  tbbDetect.run();
  bench::compare(state, [&] { check(ex.run()); }, [&] { tbbDetect.run(); }, static_cast<double>(f.size()));
}
BENCHMARK(BM_DetectNetVsTbbFlowGraph)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_CalibrateNetVsSerialLoop(benchmark::State& state) {
  auto net = calibrationNet();
  Executor ex(*net, options());
  check(ex.run());
  const auto f = files();
  bench::compare(
      state, [&] { check(ex.run()); },
      [&] {
        std::vector<std::vector<cv::Point2f>> views;
        for (const auto& file : f) views.push_back(detect(file));
        benchmark::DoNotOptimize(calibrate(views));
      });
  state.counters["speedup"] = state.counters["ratio"] > 0 ? 1.0 / state.counters["ratio"] : 0;
}
BENCHMARK(BM_CalibrateNetVsSerialLoop)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_CalibrateNetVsTbbFlowGraph(benchmark::State& state) {
  auto net = calibrationNet();
  Executor ex(*net, options());
  check(ex.run());
  const auto f = files();
  // The hand-written version: 13 detection nodes, joined by a node that waits for all of them,
  // made inside the arena they run in.
  tbb::task_arena arena(kThreads);
  std::vector<std::vector<cv::Point2f>> views(f.size());
  double rms = 0;
  using Node = tbb::flow::continue_node<tbb::flow::continue_msg>;
  std::unique_ptr<tbb::flow::graph> g;
  std::unique_ptr<tbb::flow::broadcast_node<tbb::flow::continue_msg>> start;
  std::unique_ptr<Node> calib;
  std::vector<std::unique_ptr<Node>> detectNodes;
  arena.execute([&] {
    g = std::make_unique<tbb::flow::graph>();
    start = std::make_unique<tbb::flow::broadcast_node<tbb::flow::continue_msg>>(*g);
    calib = std::make_unique<Node>(*g, [&](const tbb::flow::continue_msg&) { rms = calibrate(views); });
    for (std::size_t i = 0; i < f.size(); ++i) {
      detectNodes.push_back(std::make_unique<Node>(*g, [&, i](const tbb::flow::continue_msg&) { views[i] = detect(f[i]); }));
      tbb::flow::make_edge(*start, *detectNodes.back());
      tbb::flow::make_edge(*detectNodes.back(), *calib);
    }
  });
  bench::compare(
      state, [&] { check(ex.run()); },
      [&] {
        arena.execute([&] {
          start->try_put(tbb::flow::continue_msg());
          g->wait_for_all();
        });
        benchmark::DoNotOptimize(rms);
      });
}
BENCHMARK(BM_CalibrateNetVsTbbFlowGraph)->UseManualTime()->Unit(benchmark::kMillisecond);

// The folder net (one Net/ForEach mapping the detection sub-net over the listed files) against
// the Fig. 7 net of 13 block pairs: what the mapping costs.
void BM_CalibrateForEachVsThirteenBlocks(benchmark::State& state) {
  auto forEach = forEachNet(), blocks = calibrationNet();
  Executor a(*forEach, options()), b(*blocks, options());
  check(a.run());
  check(b.run());
  bench::compare(state, [&] { check(a.run()); }, [&] { check(b.run()); });
}
BENCHMARK(BM_CalibrateForEachVsThirteenBlocks)->UseManualTime()->Unit(benchmark::kMillisecond);

// The folder net against the same work by hand: the files listed, a oneTBB parallel_for over
// them (read, detect) in an arena of the same threads, then the calibration.
void BM_CalibrateForEachVsTbbParallelFor(benchmark::State& state) {
  auto net = forEachNet();
  Executor ex(*net, options());
  check(ex.run());
  tbb::task_arena arena(kThreads);
  double rms = 0;
  bench::compare(
      state, [&] { check(ex.run()); },
      [&] {
        const auto f = files();
        std::vector<std::vector<cv::Point2f>> views(f.size());
        arena.execute([&] {
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) views[i] = detect(f[i]);
          });
        });
        rms = calibrate(views);
        benchmark::DoNotOptimize(rms);
      });
}
BENCHMARK(BM_CalibrateForEachVsTbbParallelFor)->UseManualTime()->Unit(benchmark::kMillisecond);

// Scaling: the detections and the whole calibration on 1..N threads against one, with the
// bound the nets' work and span allow on larger machines (Scaling.h).
void BM_DetectScaling(benchmark::State& state) { bench::scaling(state, detectionNet); }
BENCHMARK(BM_DetectScaling)->Apply(bench::threadCounts)->UseManualTime()->Unit(benchmark::kMillisecond);
void BM_CalibrateScaling(benchmark::State& state) { bench::scaling(state, calibrationNet); }
BENCHMARK(BM_CalibrateScaling)->Apply(bench::threadCounts)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  inet::PluginManager::loadGlobalOnce();
  if (!inet::BlockRegistry::global().find("Calibration/CalibrateCamera") || !inet::BlockRegistry::global().find("IO/LoadImage")) {
    std::cerr << "the calib and io plug-ins did not load\n";
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
