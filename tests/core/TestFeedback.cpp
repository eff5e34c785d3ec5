#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <thread>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;

namespace {
// upstream constant -> f(x) = (x - a)^2 + b (+ the constant) -> evaluator (add) -> back to f
struct Loop {
  Net net;
  int up, f, eval, tail;
  Loop(double a, double b) {
    up = net.addBlock("Test/Constant", "up");
    f = net.addBlock("Test/Function", "f");
    eval = net.addBlock("Test/Add", "eval");
    tail = net.addBlock("Test/Pass", "tail");
    net.block(f)->setParam("a", a);
    net.block(f)->setParam("b", b);
    link(net, up, "value", f, "offset");
    link(net, f, "y", eval, "a");
    link(net, f, "y", tail, "in");
  }
  void rule(FeedbackRule r) {
    r.block = f;
    ASSERT_EQ(net.setFeedback(r), "");
    link(net, eval, "sum", f, FeedbackInput, true);
  }
};
}  // namespace

TEST(Feedback, SweepFindsTheKnownMinimumAndRerunsOnlyDownstream) {
  for (int threads : {1, 2, 8}) {
    Loop l(3.5, 2.0);
    FeedbackRule r;
    r.objective = Objective::Minimize;
    r.strategy = Strategy::Sweep;
    r.params = {{"x", -10, 10, 0.5, {}}};
    r.maxIterations = 1000;
    l.rule(r);
    RunOptions o;
    o.threads = threads;
    Executor ex(l.net, o);
    RunResult res = ex.run();
    ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.problems) << allProblems(res.failures);
    ASSERT_EQ(res.feedback.size(), 1u);
    const FeedbackResult& fb = res.feedback[0];
    EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
    ASSERT_EQ(fb.chosen.size(), 1u);
    EXPECT_DOUBLE_EQ(fb.chosen[0], 3.5);
    ASSERT_TRUE(fb.criterion);
    EXPECT_DOUBLE_EQ(*fb.criterion, 2.0);
    EXPECT_EQ(fb.history.size(), 41u) << "every grid point once (the first pass was x = 0, on the grid)";
    EXPECT_EQ(fb.iterations, 40);
    // The parameter holds the chosen value and the outputs are those of it.
    EXPECT_DOUBLE_EQ(l.net.block(l.f)->param<double>("x"), 3.5);
    EXPECT_DOUBLE_EQ(number(*l.net.block(l.tail), "out"), 2.0);
    // Upstream ran once; the loop's blocks ran for every iteration plus the final commit.
    EXPECT_EQ(ex.runCount(l.up), 1);
    EXPECT_EQ(ex.runCount(l.f), 1 + 40 + 1);
    EXPECT_EQ(ex.runCount(l.tail), ex.runCount(l.f));
    // History as a matrix output: x, criterion per row.
    const Value* h = ex.history(l.f);
    ASSERT_TRUE(h && !h->empty());
    const cv::Mat& m = h->get<cv::Mat>();
    EXPECT_EQ(m.rows, 41);
    EXPECT_EQ(m.cols, 2);
    EXPECT_DOUBLE_EQ(m.at<double>(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(m.at<double>(0, 1), 0.0 + (0 - 3.5) * (0 - 3.5) + 2.0);
  }
}

TEST(Feedback, ALoopWithNoStopCriterionEndsAtItsBound) {
  Loop l(0, 0);
  FeedbackRule r;
  r.objective = Objective::None;
  r.params = {{"x", -1000, 1000, 0.5, {}}};
  r.maxIterations = 7;
  l.rule(r);
  Executor ex(l.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.feedback.size(), 1u);
  EXPECT_EQ(res.feedback[0].outcome, FeedbackOutcome::LimitReached);
  EXPECT_EQ(res.feedback[0].iterations, 7);
  EXPECT_EQ(res.feedback[0].history.size(), 8u);
  EXPECT_TRUE(contains(res.feedback[0].message, "iteration bound"));
  EXPECT_EQ(res.status, RunStatus::Done);
}

TEST(Feedback, TimeLimitStopsTheLoop) {
  Net net;
  int f = net.addBlock("Test/Function", "f");
  int d = net.addBlock("Test/Delay", "slow");
  net.block(d)->setParam("ms", std::int64_t{20});
  int e = net.addBlock("Test/Add", "e");
  link(net, f, "y", d, "a");
  link(net, d, "out", e, "a");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Minimize;
  r.params = {{"x", -1000, 1000, 0.5, {}}};
  r.maxIterations = 100000;
  r.timeLimit = 0.2;
  ASSERT_EQ(net.setFeedback(r), "");
  link(net, e, "sum", f, FeedbackInput, true);
  Executor ex(net, {});
  auto t0 = std::chrono::steady_clock::now();
  RunResult res = ex.run();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));
  ASSERT_EQ(res.feedback.size(), 1u);
  EXPECT_EQ(res.feedback[0].outcome, FeedbackOutcome::LimitReached);
  EXPECT_TRUE(contains(res.feedback[0].message, "time limit"));
}

TEST(Feedback, IgnoredValuesNeverWin) {
  Loop l(3.0, 0.0);  // y = 0 at x = 3, which the rule ignores (the paper ignores entropy 0)
  FeedbackRule r;
  r.objective = Objective::Minimize;
  r.params = {{"x", 0, 6, 0.5, {}}};
  r.ignore = {0};
  r.maxIterations = 100;
  l.rule(r);
  Executor ex(l.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.feedback.size(), 1u);
  const auto& fb = res.feedback[0];
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
  EXPECT_TRUE(fb.chosen[0] == 2.5 || fb.chosen[0] == 3.5) << fb.chosen[0];
  EXPECT_DOUBLE_EQ(*fb.criterion, 0.25);
  bool sawIgnored = false;
  for (const auto& s : fb.history) sawIgnored = sawIgnored || s.ignored;
  EXPECT_TRUE(sawIgnored);
}

TEST(Feedback, MaximiseAndBumpFreeInitialValue) {
  Loop l(0, 0);
  FeedbackRule r;
  r.objective = Objective::Maximize;
  r.params = {{"x", -4, 2, 1, -1.0}};
  r.maxIterations = 100;
  l.rule(r);
  Executor ex(l.net, {});
  RunResult res = ex.run();
  const auto& fb = res.feedback.at(0);
  EXPECT_DOUBLE_EQ(fb.history.front().params[0], -1.0) << "the first pass runs with the declared initial value";
  EXPECT_DOUBLE_EQ(fb.chosen[0], -4);
  EXPECT_DOUBLE_EQ(*fb.criterion, 16);
}

TEST(Feedback, GoalRangeStopsAsSoonAsItIsReached) {
  Loop l(0, 0);
  l.net.block(l.f)->setParam("linear", true);  // y = x, monotonic
  FeedbackRule r;
  r.objective = Objective::Goal;
  r.strategy = Strategy::Sweep;
  r.goalMin = 4.2;
  r.goalMax = 4.8;
  r.params = {{"x", 0, 10, 0.5, 0.0}};
  r.maxIterations = 100;
  l.rule(r);
  Executor ex(l.net, {});
  const auto fb = ex.run().feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
  EXPECT_DOUBLE_EQ(fb.chosen[0], 4.5);
  EXPECT_EQ(fb.iterations, 9);  // 0.5, 1.0, ..., 4.5
}

TEST(Feedback, BisectionReachesTheGoalInLogarithmicSteps) {
  Loop l(0, 0);
  l.net.block(l.f)->setParam("linear", true);
  FeedbackRule r;
  r.objective = Objective::Goal;
  r.strategy = Strategy::Bisect;
  r.goalMin = 613.2;
  r.goalMax = 613.8;
  r.params = {{"x", -1000, 1000, 0.5, {}}};
  r.maxIterations = 100;
  l.rule(r);
  Executor ex(l.net, {});
  const auto fb = ex.run().feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
  EXPECT_DOUBLE_EQ(fb.chosen[0], 613.5);
  // 4000 grid points: at most log2(4000) + 2 end points + 1
  EXPECT_LE(fb.iterations, 15);
}

TEST(Feedback, GoldenSectionFindsTheMinimumOfAUnimodalCriterion) {
  Loop l(-123.5, 1.0);
  FeedbackRule r;
  r.objective = Objective::Minimize;
  r.strategy = Strategy::Golden;
  r.params = {{"x", -1000, 1000, 0.5, {}}};
  r.maxIterations = 100;
  l.rule(r);
  Executor ex(l.net, {});
  const auto fb = ex.run().feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged);
  EXPECT_DOUBLE_EQ(fb.chosen[0], -123.5);
  EXPECT_LE(fb.iterations, 30) << "far fewer than the 4001 points of a sweep";
}

TEST(Feedback, AFailingEvaluatorFailsTheLoop) {
  Net net;
  int f = net.addBlock("Test/Function", "f");
  int bad = net.addBlock("Test/Throw", "bad");
  link(net, f, "y", bad, "in");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Minimize;
  r.params = {{"x", 0, 10, 1, {}}};
  r.maxIterations = 50;
  ASSERT_EQ(net.setFeedback(r), "");
  link(net, bad, "out", f, FeedbackInput, true);
  Executor ex(net, {});
  RunResult res = ex.run();
  EXPECT_EQ(res.status, RunStatus::Failed);
  ASSERT_EQ(res.feedback.size(), 1u);
  EXPECT_EQ(res.feedback[0].outcome, FeedbackOutcome::Failed);
}

TEST(Feedback, CancelStopsALoop) {
  Net net;
  int f = net.addBlock("Test/Function", "f");
  int d = net.addBlock("Test/Delay", "slow");
  net.block(d)->setParam("ms", std::int64_t{5});
  int e = net.addBlock("Test/Add", "e");
  link(net, f, "y", d, "a");
  link(net, d, "out", e, "a");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Minimize;
  r.params = {{"x", -1000, 1000, 0.5, {}}};
  r.maxIterations = 100000;
  ASSERT_EQ(net.setFeedback(r), "");
  link(net, e, "sum", f, FeedbackInput, true);
  Executor ex(net, {});
  auto fut = ex.runAsync();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  ex.cancel();
  auto t0 = std::chrono::steady_clock::now();
  RunResult res = fut.get();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  EXPECT_EQ(res.status, RunStatus::Cancelled);
  ASSERT_EQ(res.feedback.size(), 1u);
  EXPECT_EQ(res.feedback[0].outcome, FeedbackOutcome::Cancelled);
}

TEST(Feedback, HistoryOutputCanBeLinkedLikeAnyPort) {
  Loop l(1, 0);
  FeedbackRule r;
  r.objective = Objective::Minimize;
  r.params = {{"x", 0, 3, 1, {}}};
  r.maxIterations = 10;
  l.rule(r);
  int plot = l.net.addBlock("Test/Pass", "plot");
  link(l.net, l.f, HistoryOutput, plot, "in");
  Executor ex(l.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done);
  const cv::Mat& m = l.net.block(plot)->output("out").get<cv::Mat>();
  EXPECT_EQ(m.rows, 4);
  EXPECT_DOUBLE_EQ(res.feedback[0].chosen[0], 1);
}
