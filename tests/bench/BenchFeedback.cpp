// Feedback loops: the paper's Fig. 6 sweep against the same OpenCV calls in a hand-written loop,
// and the engine's cost per iteration with trivial blocks, for 0 to 1000 blocks upstream.

#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Compare.h"
#include "logicnet/Executor.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"

using namespace inet;

namespace {

// Kapur's criterion H0 + H1 for threshold t, as a hand-written program computes it: the gray
// histogram, then the entropies of the two classes.
double kapurBits(const cv::Mat& g, int t) {
  int channel = 0, bins = 256;
  float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&g, 1, &channel, cv::Mat(), hist, 1, &bins, ranges);
  const double n = static_cast<double>(g.total());
  double P[2] = {0, 0};
  for (int i = 0; i < 256; ++i) P[i > t] += hist.at<float>(i) / n;
  if (P[0] <= 0 || P[1] <= 1e-15) return 0;
  double H = 0;
  for (int i = 0; i < 256; ++i)
    if (const double p = hist.at<float>(i) / n; p > 0) H -= (p / P[i > t]) * std::log2(p / P[i > t]);
  return H;
}

// nets/entropy-threshold.inet: load, gray, then 256 passes of threshold and Kapur's criterion.
void BM_Fig6EntropySweep(benchmark::State& state) {
  auto net = loadNet(INET_SOURCE_DIR "/nets/entropy-threshold.inet");
  RunOptions o;
  o.threads = 1;
  Executor ex(*net, o);
  if (ex.run().status != RunStatus::Done) return state.SkipWithError("the net did not run");
  cv::Mat g;
  cv::cvtColor(cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg"), g, cv::COLOR_BGR2GRAY);
  Block* threshold = net->blockByName("threshold");
  volatile double sink = 0;
  bench::compare(
      state,
      [&] {  // the loaded image is reused: the loop re-runs threshold and entropy only
        threshold->markDirty();
        ex.run();
      },
      [&] {
        cv::Mat bin;
        double best = -INFINITY;
        int bestT = 0;
        for (int t = 0; t < 256; ++t) {
          cv::threshold(g, bin, t, 255, cv::THRESH_BINARY);
          double e = kapurBits(g, t);
          if (e > best) best = e, bestT = t;
        }
        cv::threshold(g, bin, bestT, 255, cv::THRESH_BINARY);  // the net leaves the chosen result too
        sink = best;
      },
      256);
  (void)sink;
}
BENCHMARK(BM_Fig6EntropySweep)->UseManualTime()->Unit(benchmark::kMillisecond);

// A loop of two trivial blocks (f -> eval -> f) below a chain of `upstream` blocks: the chain
// runs once per pass, so the cost of an iteration must not depend on its length.
void BM_FeedbackOverheadWithUpstream(benchmark::State& state) {
  const int upstream = static_cast<int>(state.range(0)), iters = static_cast<int>(state.range(1));
  Net net;
  int prev = net.addBlock("Test/Constant", "source");
  for (int i = 0; i < upstream; ++i) {
    int b = net.addBlock("Test/Add", "up" + std::to_string(i));
    net.connect({prev, i == 0 ? "value" : "sum", b, "a"});
    prev = b;
  }
  int f = net.addBlock("Test/Function", "f");
  net.connect({prev, upstream == 0 ? "value" : "sum", f, "offset"});
  int eval = net.addBlock("Test/Add", "eval");
  net.connect({f, "y", eval, "a"});
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Minimize;
  r.strategy = Strategy::Sweep;
  r.params = {{"k", -100000, 100000, 1, -100000.0, 0}};
  r.maxIterations = iters;
  net.setFeedback(r);
  net.connect({eval, "sum", f, FeedbackInput, true});
  RunOptions o;
  o.threads = 1;
  Executor ex(net, o);
  RunResult first = ex.run();
  if (first.feedback.size() != 1 || first.feedback[0].iterations != iters) return state.SkipWithError("the loop did not run");
  volatile double sink = 0;
  bench::compare(
      state,
      [&] {
        net.block(f)->markDirty();
        ex.run();
      },
      [&] {  // the same sweep of the same function by hand
        double best = 1e300;
        for (int k = -100000, i = 0; i <= iters; ++i, ++k) {
          double y = static_cast<double>(k) * k + 0.0;
          best = y < best ? y : best;
        }
        sink = best;
      },
      iters);
  state.counters["per_iteration_us"] = (state.counters["framework_us"] - state.counters["baseline_us"]) / iters;
  (void)sink;
}
BENCHMARK(BM_FeedbackOverheadWithUpstream)
    ->ArgsProduct({{0, 10, 1000}, {1000, 10000}})
    ->ArgNames({"upstream", "iterations"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
