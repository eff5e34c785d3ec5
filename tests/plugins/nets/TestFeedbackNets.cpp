// The feedback demo nets: each result is checked against the same search written by hand with
// plain OpenCV calls (sweeps, bisection, nested loops, an exhaustive grid).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "KapurReference.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {
std::unique_ptr<Net> demo(const std::string& name) { return loadNet(sourceDir() + "/nets/" + name); }

RunResult runOnce(Net& net, RunOptions o = {}) {
  Executor ex(net, o);
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);
  return r;
}

cv::Mat gray(const std::string& file) {
  cv::Mat g;
  cv::cvtColor(cv::imread(kData + "/" + file), g, cv::COLOR_BGR2GRAY);
  return g;
}

const FeedbackResult& loopOn(const RunResult& r, const std::string& block) {
  for (const auto& f : r.feedback)
    if (f.blockName == block) return f;
  throw std::runtime_error("no feedback loop on " + block);
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}
}  // namespace

TEST(FeedbackNets, EntropyThresholdFindsKapursLevelAndSegmentsTheFruit) {
  auto net = demo("entropy-threshold.inet");
  RunResult r = runOnce(*net);
  const FeedbackResult& fb = loopOn(r, "threshold");

  cv::Mat g = gray("fruits.jpg"), bin;
  std::vector<double> curve(256);
  int best = 0;
  for (int t = 0; t < 256; ++t) {
    curve[static_cast<std::size_t>(t)] = kapurReference(g, t);
    if (curve[static_cast<std::size_t>(t)] > curve[static_cast<std::size_t>(best)]) best = t;
  }
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
  EXPECT_EQ(fb.iterations, 255) << "256 levels, the first pass at the initial value 0 included";
  EXPECT_DOUBLE_EQ(fb.chosen.at(0), best);
  EXPECT_NEAR(fb.criterion.value_or(-1), curve[static_cast<std::size_t>(best)], 1e-9);
  // The criterion's curve: one row per level, the level and its value.
  ASSERT_EQ(fb.history.size(), 256u);
  for (const auto& s : fb.history) {
    ASSERT_TRUE(s.valid);
    EXPECT_NEAR(s.criterion, curve[static_cast<std::size_t>(s.params[0])], 1e-9) << "level " << s.params[0];
  }
  cv::threshold(g, bin, best, 255, cv::THRESH_BINARY);
  const cv::Mat& result = net->blockByName("threshold")->output("image").get<cv::Mat>();
  EXPECT_TRUE(same(result, bin));
  // A segmentation worth keeping: the fruit (bright) apart from the dark background, neither
  // class a sliver; the level lies between the two peaks of the histogram, and Otsu's level
  // (the other classic criterion) is near.
  const double foreground = cv::countNonZero(result) / static_cast<double>(result.total());
  EXPECT_GT(foreground, 0.02);
  EXPECT_LT(foreground, 0.98);
  cv::Mat otsuBin;
  const double otsu = cv::threshold(g, otsuBin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  EXPECT_LT(std::abs(best - otsu), 40) << "Kapur " << best << ", Otsu " << otsu;
  std::cout << "Kapur's level on fruits.jpg: " << best << " (" << fb.criterion.value_or(0) << " bits), foreground "
            << 100 * foreground << " %, Otsu's level " << otsu << "\n";

  // In the Designer the curve is plotted, with the chosen level marked.
  auto again = demo("entropy-threshold.inet");
  RunOptions o;
  o.designer = true;
  runOnce(*again, o);
  const cv::Mat& plot = again->blockByName("curve")->output("image").get<cv::Mat>();
  EXPECT_EQ(plot.size(), cv::Size(640, 360));
  EXPECT_EQ(plot.type(), CV_8UC3);
}

TEST(FeedbackNets, OtsuByFeedbackEqualsOpenCvsOtsuOnSeveralImages) {
  for (const char* file : {"smarties.png", "fruits.jpg", "baboon.jpg", "building.jpg", "pic1.png"}) {
    auto net = demo("otsu-by-feedback.inet");
    net->setParamText("load.path", kData + "/" + file);
    RunResult r = runOnce(*net);
    const FeedbackResult& fb = loopOn(r, "threshold");
    cv::Mat g = gray(file), bin;
    double otsu = cv::threshold(g, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << file;
    EXPECT_DOUBLE_EQ(fb.chosen.at(0), otsu) << file;
    EXPECT_TRUE(same(net->blockByName("threshold")->output("image").get<cv::Mat>(), bin)) << file;
  }
}

TEST(FeedbackNets, GoalAreaBisectsInLogarithmicallyManySteps) {
  for (const char* file : {"fruits.jpg", "baboon.jpg", "home.jpg"}) {
    auto net = demo("goal-area.inet");
    net->setParamText("load.path", kData + "/" + file);
    RunResult r = runOnce(*net);
    const FeedbackResult& fb = loopOn(r, "threshold");
    EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << file << ": " << fb.message;
    // Both ends, then one halving per pass: at most 2 + ceil(log2(255)) = 10 passes.
    EXPECT_LE(fb.iterations, 10) << file;
    cv::Mat g = gray(file), bin;
    cv::threshold(g, bin, fb.chosen.at(0), 255, cv::THRESH_BINARY);
    double share = static_cast<double>(cv::countNonZero(bin)) / static_cast<double>(g.total());
    EXPECT_GE(share, 0.30) << file;
    EXPECT_LE(share, 0.32) << file;
    EXPECT_DOUBLE_EQ(fb.criterion.value_or(-1), share) << file;
  }
}

TEST(FeedbackNets, VideoAdaptiveTunesEveryFrameAndWritesVideoAndCsv) {
  TempDir t;
  const int frames = 6;
  {
    auto net = demo("video-adaptive.inet");
    net->setParamText("masks.path", t.file("masks.avi"));
    net->setParamText("levels.path", t.file("levels.csv"));
    Executor ex(*net, {});
    for (int i = 0; i < frames; ++i) {
      RunResult r = ex.run();
      ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
    }
  }  // the net closes its files
  // The CSV: a header, then per frame the pass, the level and the share it gave.
  std::ifstream csv(t.file("levels.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "pass,level,share");
  cv::VideoCapture in(kData + "/vtest.avi");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream s(line);
    std::string pass, level, share;
    std::getline(s, pass, ',');
    std::getline(s, level, ',');
    std::getline(s, share, ',');
    EXPECT_EQ(std::stoi(pass), rows);
    cv::Mat frame, g, bin;
    ASSERT_TRUE(in.read(frame));
    cv::cvtColor(frame, g, cv::COLOR_BGR2GRAY);
    cv::threshold(g, bin, std::stod(level), 255, cv::THRESH_BINARY);
    double got = static_cast<double>(cv::countNonZero(bin)) / static_cast<double>(g.total());
    EXPECT_NEAR(std::stod(share), got, 1e-9) << "frame " << rows;
    EXPECT_GE(got, 0.08) << "frame " << rows;
    EXPECT_LE(got, 0.10) << "frame " << rows;
    ++rows;
  }
  EXPECT_EQ(rows, frames);
  cv::VideoCapture masks(t.file("masks.avi"));
  ASSERT_TRUE(masks.isOpened());
  int n = 0;
  for (cv::Mat m; masks.read(m);) ++n;
  EXPECT_EQ(n, frames);
}

TEST(FeedbackNets, CascadedLoopsMatchNestedHandWrittenLoops) {
  auto net = demo("cascaded.inet");
  RunResult r = runOnce(*net);
  const FeedbackResult& outer = loopOn(r, "segment");

  cv::Mat g = gray("smarties.png"), chosenMask;
  int chosen = -1, evaluated = 0;
  double chosenLevel = -1;
  for (int k = 1; k <= 31 && chosen < 0; k += 2) {
    cv::Mat smooth, mask, labels;
    cv::GaussianBlur(g, smooth, {k, k}, 0);
    double level = cv::threshold(smooth, mask, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    int regions = cv::connectedComponents(mask, labels, 8) - 1;
    ++evaluated;
    if (regions >= 1 && regions <= 11) chosen = k, chosenMask = mask, chosenLevel = level;
  }
  ASSERT_GT(chosen, 0);
  EXPECT_EQ(outer.outcome, FeedbackOutcome::Converged) << outer.message;
  EXPECT_DOUBLE_EQ(outer.chosen.at(0), chosen);
  EXPECT_EQ(static_cast<int>(outer.history.size()), evaluated);
  // The sub-net returned the inner loop's final result: Otsu's level and mask for that smoothing.
  Block& segment = *net->blockByName("segment");
  EXPECT_DOUBLE_EQ(segment.output("level").get<double>(), chosenLevel);
  EXPECT_TRUE(same(segment.output("mask").get<cv::Mat>(), chosenMask));
}

TEST(FeedbackNets, NelderMeadOnCannyAgreesWithAnExhaustiveGridSearch) {
  auto net = demo("canny-nelder-mead.inet");
  RunResult r = runOnce(*net);
  const FeedbackResult& fb = loopOn(r, "canny");
  ASSERT_EQ(fb.chosen.size(), 2u);

  cv::Mat g = gray("fruits.jpg"), half, edges;
  cv::pyrDown(g, half);
  auto density = [&](double t1, double t2) {
    cv::Canny(half, edges, t1, t2, 3, false);
    return static_cast<double>(cv::countNonZero(edges)) / static_cast<double>(half.total());
  };
  // The grid the loop moves on: both thresholds 0..400 in steps of 5.
  int inGoal = 0;
  double bestDistance = 1e9;
  for (int t1 = 0; t1 <= 400; t1 += 5)
    for (int t2 = 0; t2 <= 400; t2 += 5) {
      double d = density(t1, t2);
      double dist = d < 0.04 ? 0.04 - d : (d > 0.042 ? d - 0.042 : 0.0);
      bestDistance = std::min(bestDistance, dist);
      inGoal += dist == 0;
    }
  ASSERT_GT(inGoal, 0) << "the grid reaches the goal";
  EXPECT_EQ(bestDistance, 0.0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
  double d = density(fb.chosen[0], fb.chosen[1]);
  EXPECT_DOUBLE_EQ(fb.criterion.value_or(-1), d);
  EXPECT_GE(d, 0.04);
  EXPECT_LE(d, 0.042);
  EXPECT_LT(fb.iterations, 6561 / 50) << "the simplex needs far fewer passes than the grid";
  std::cout << "Nelder-Mead: " << fb.iterations << " passes to (" << fb.chosen[0] << ", " << fb.chosen[1]
            << "), density " << d << "; the grid has " << inGoal << " of 6561 points in the goal\n";
  cv::Canny(half, edges, fb.chosen[0], fb.chosen[1], 3, false);
  EXPECT_TRUE(same(net->blockByName("canny")->output("edges").get<cv::Mat>(), edges));
}

TEST(FeedbackNets, InetRunSavesTheLoopsOutcomeChosenValuesAndHistory) {
  TempDir t;
  const std::string json = t.file("loop.json"), yml = t.file("loop.yml"), csv = t.file("history.csv");
  std::string cmd = std::string(INET_RUN) + " " + sourceDir() + "/nets/goal-area.inet --quiet --save threshold.loop=" +
                    json + " --save threshold.loop=" + yml + " --save threshold.history=" + csv;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto net = demo("goal-area.inet");
  const FeedbackResult fb = loopOn(runOnce(*net), "threshold");
  for (const std::string& file : {json, yml}) {
    cv::FileStorage fs(file, cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened()) << file;
    EXPECT_EQ(static_cast<std::string>(fs["outcome"]), "Converged") << file;
    EXPECT_EQ(static_cast<int>(fs["iterations"]), fb.iterations) << file;
    EXPECT_EQ(static_cast<std::string>(fs["parameters"][0]), "value") << file;
    EXPECT_DOUBLE_EQ(static_cast<double>(fs["chosen"][0]), fb.chosen.at(0)) << file;
    EXPECT_DOUBLE_EQ(static_cast<double>(fs["criterion"]), fb.criterion.value_or(-1)) << file;
    cv::FileNode h = fs["history"];
    ASSERT_EQ(h.size(), fb.history.size()) << file;
    for (std::size_t i = 0; i < fb.history.size(); ++i) {
      EXPECT_DOUBLE_EQ(static_cast<double>(h[static_cast<int>(i)][0]), fb.history[i].params[0]);
      EXPECT_DOUBLE_EQ(static_cast<double>(h[static_cast<int>(i)][1]), fb.history[i].criterion);
    }
  }
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "value,criterion") << "the history's columns: the parameter, then the criterion";
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, static_cast<int>(fb.history.size()));
}
