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
    r.params = {{"x", -10, 10, 0.5, {}, 0}};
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
    // History as a table output: x, criterion per row.
    const Value* h = ex.history(l.f);
    ASSERT_TRUE(h && !h->empty());
    const Table& t = h->get<Table>();
    EXPECT_EQ(t.rows.size(), 41u);
    EXPECT_EQ(t.columns, (std::vector<std::string>{"x", "criterion"}));
    EXPECT_DOUBLE_EQ(t.rows[0][0], 0.0);
    EXPECT_DOUBLE_EQ(t.rows[0][1], 0.0 + (0 - 3.5) * (0 - 3.5) + 2.0);
  }
}

TEST(Feedback, ALoopWithNoStopCriterionEndsAtItsBound) {
  Loop l(0, 0);
  FeedbackRule r;
  r.objective = Objective::None;
  r.params = {{"x", -1000, 1000, 0.5, {}, 0}};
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
  r.params = {{"x", -1000, 1000, 0.5, {}, 0}};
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
  r.params = {{"x", 0, 6, 0.5, {}, 0}};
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
  r.params = {{"x", -4, 2, 1, -1.0, 0}};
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
  r.params = {{"x", 0, 10, 0.5, 0.0, 0}};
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
  r.params = {{"x", -1000, 1000, 0.5, {}, 0}};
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
  r.params = {{"x", -1000, 1000, 0.5, {}, 0}};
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
  r.params = {{"x", 0, 10, 1, {}, 0}};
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
  r.params = {{"x", -1000, 1000, 0.5, {}, 0}};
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
  r.params = {{"x", 0, 3, 1, {}, 0}};
  r.maxIterations = 10;
  l.rule(r);
  int plot = l.net.addBlock("Test/Pass", "plot");
  link(l.net, l.f, HistoryOutput, plot, "in");
  Executor ex(l.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done);
  EXPECT_EQ(l.net.block(plot)->output("out").get<Table>().rows.size(), 4u);
  EXPECT_DOUBLE_EQ(res.feedback[0].chosen[0], 1);
}

namespace {
std::string warnings(const EventLog& log) {
  std::string all;
  for (const Event& e : log.events())
    if (e.level == LogLevel::Warning) all += "[" + e.blockName + "] " + e.text + "\n";
  return all;
}
}  // namespace

TEST(Feedback, NelderMeadTunesTwoParametersOfOneBlock) {
  // y = (x - 12.5)^2 + (k + 7)^2 + 1 over a grid of 201 x 101 points.
  Loop l(12.5, 1.0);
  l.net.block(l.f)->setParam("ka", -7.0);
  FeedbackRule r;
  r.objective = Objective::Minimize;
  r.strategy = Strategy::NelderMead;
  r.params = {{"x", -50, 50, 0.5, {}, 0}, {"k", -50, 50, 1, 30.0, 0}};
  r.maxIterations = 500;
  l.rule(r);
  Executor ex(l.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.failures);
  const FeedbackResult& fb = res.feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
  ASSERT_EQ(fb.chosen.size(), 2u);
  EXPECT_DOUBLE_EQ(fb.chosen[0], 12.5);
  EXPECT_DOUBLE_EQ(fb.chosen[1], -7);
  ASSERT_TRUE(fb.criterion);
  EXPECT_DOUBLE_EQ(*fb.criterion, 1.0);
  EXPECT_LT(fb.iterations, 200) << "against 20301 grid points";
  EXPECT_DOUBLE_EQ(number(*l.net.block(l.tail), "out"), 1.0) << "the outputs are those of the chosen values";
  for (const auto& s : fb.history) {  // every evaluated point lies on the grid, inside the ranges
    EXPECT_GE(s.params[0], -50);
    EXPECT_LE(s.params[0], 50);
    EXPECT_DOUBLE_EQ(std::round(s.params[0] * 2) / 2, s.params[0]);
    EXPECT_DOUBLE_EQ(std::round(s.params[1]), s.params[1]);
  }
  const Table& h = ex.history(l.f)->get<Table>();
  ASSERT_EQ(h.columns.size(), 3u) << "x, k, criterion";
  EXPECT_EQ(h.columns[2], "criterion");
  EXPECT_EQ(h.plotColumn, 2);
  ASSERT_EQ(h.rows.size(), fb.history.size());
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    EXPECT_EQ(h.rows[i][0], fb.history[i].params[0]);
    EXPECT_EQ(h.rows[i][1], fb.history[i].params[1]);
  }
}

namespace {
/// Two blocks, one parameter each, one criterion: y1 + y2 = (x1 - 3)^2 + 2 + (x2 + 4)^2 + 5,
/// minimal (7) at x1 = 3, x2 = -4. The rule on f1 drives f1's x, and f2's x when `both`.
struct TwoFunctions {
  Net net;
  int f1 = 0, f2 = 0, sum = 0;
  FeedbackRule rule;
  explicit TwoFunctions(bool both) {
    f1 = net.addBlock("Test/Function", "f1");
    f2 = net.addBlock("Test/Function", "f2");
    sum = net.addBlock("Test/Add", "sum");
    net.block(f1)->setParam("a", 3.0);
    net.block(f1)->setParam("b", 2.0);
    net.block(f2)->setParam("a", -4.0);
    net.block(f2)->setParam("b", 5.0);
    link(net, f1, "y", sum, "a");
    link(net, f2, "y", sum, "b");
    rule.block = f1;
    rule.objective = Objective::Minimize;
    rule.strategy = Strategy::NelderMead;
    rule.params = {{"x", -20, 20, 0.5, {}, 0}};
    if (both) rule.params.push_back({"x", -20, 20, 0.5, {}, f2});
    rule.maxIterations = 300;
    EXPECT_EQ(net.setFeedback(rule), "");
    link(net, sum, "sum", f1, FeedbackInput, true);
  }
};
}  // namespace

TEST(Feedback, NelderMeadTunesParametersOfSeveralBlocks) {
  TwoFunctions t(true);
  Net& net = t.net;
  const int f1 = t.f1, f2 = t.f2;
  const FeedbackRule& r = t.rule;
  ASSERT_EQ(allProblems(net.validate()), "");

  // The rule survives a save and a load, with the other block's parameter named by its id.
  std::string xml = saveNetToString(net);
  EXPECT_TRUE(contains(xml, "<param block=\"" + std::to_string(f2) + "\" name=\"x\"")) << xml;
  auto again = loadNetFromString(xml, "two-blocks.inet", "");
  ASSERT_TRUE(again->feedback(f1));
  EXPECT_EQ(*again->feedback(f1), r);

  Executor ex(*again, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.failures);
  const FeedbackResult& fb = res.feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
  EXPECT_EQ(fb.paramNames, (std::vector<std::string>{"x", "f2.x"}));
  EXPECT_DOUBLE_EQ(fb.chosen.at(0), 3);
  EXPECT_DOUBLE_EQ(fb.chosen.at(1), -4);
  EXPECT_DOUBLE_EQ(fb.criterion.value_or(-1), 7);
  EXPECT_DOUBLE_EQ(again->block(f2)->param<double>("x"), -4);
  EXPECT_GT(ex.runCount(f2), 1) << "the second block is part of the loop";

  // Deleting the second block leaves the rule driving the first block's parameter only.
  again->removeBlock(f2);
  ASSERT_TRUE(again->feedback(f1));
  EXPECT_EQ(again->feedback(f1)->params.size(), 1u);
}

TEST(Feedback, ReplacingARuleKeepsTheFeedbackLink) {
  // Editing a rule (one more driven parameter) must not cut its loop; removing the rule removes
  // the link.
  TwoFunctions t(false);
  FeedbackRule r = t.rule;
  r.params.push_back({"x", -20, 20, 0.5, {}, t.f2});
  ASSERT_EQ(t.net.setFeedback(r), "");
  const Link* l = t.net.linkInto(t.f1, FeedbackInput);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->fromBlock, t.sum);
  ASSERT_EQ(allProblems(t.net.validate()), "");
  Executor ex(t.net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.failures);
  EXPECT_EQ(res.feedback.at(0).chosen, (std::vector<double>{3, -4}));
  t.net.removeFeedback(t.f1);
  EXPECT_FALSE(t.net.linkInto(t.f1, FeedbackInput));
}

TEST(Feedback, NelderMeadStopsInTheGoalRange) {
  Loop l(10, 0);
  FeedbackRule r;
  r.objective = Objective::Goal;
  r.strategy = Strategy::NelderMead;
  r.goalMin = 15.5;
  r.goalMax = 16.5;  // y = (x - 10)^2 = 16 at x = 6 or 14
  r.params = {{"x", -40, 40, 0.5, -40.0, 0}, {"k", 0, 0, 1, {}, 0}};
  r.maxIterations = 200;
  l.rule(r);
  Executor ex(l.net, {});
  const FeedbackResult fb = ex.run().feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
  ASSERT_TRUE(fb.criterion);
  EXPECT_GE(*fb.criterion, 15.5);
  EXPECT_LE(*fb.criterion, 16.5);
}

TEST(Feedback, GoldenSectionWarnsWhenTheCriterionIsNotUnimodal) {
  Loop l(0, 0);
  l.net.block(l.f)->setParam("ripple", 300.0);  // x^2 + 300 cos(x): many minima over [-40, 40]
  FeedbackRule r;
  r.objective = Objective::Minimize;
  r.strategy = Strategy::Golden;
  r.params = {{"x", -40, 40, 0.5, {}, 0}};
  r.maxIterations = 100;
  l.rule(r);
  EventLog log;
  RunOptions o;
  o.log = &log;
  Executor ex(l.net, o);
  ex.run();
  std::string w = warnings(log);
  EXPECT_TRUE(contains(w, "[f] feedback on 'f': the criterion is not unimodal over 'x'")) << w;
  EXPECT_TRUE(contains(w, "use strategy sweep")) << w;

  // The same search on a unimodal criterion stays quiet.
  l.net.block(l.f)->setParam("ripple", 0.0);
  log.clear();
  ex.run();
  EXPECT_EQ(warnings(log), "");
}

TEST(Feedback, BisectionWarnsWhenTheCriterionIsNotMonotonicOrCannotReachTheGoal) {
  // Bisection on x over [0, 10] toward [goalMin, goalMax]; the warnings and the outcome.
  auto bisect = [](bool linear, double a, double goalMin, double goalMax) {
    Loop l(a, 0);
    l.net.block(l.f)->setParam("linear", linear);
    FeedbackRule r;
    r.objective = Objective::Goal;
    r.strategy = Strategy::Bisect;
    r.goalMin = goalMin;
    r.goalMax = goalMax;
    r.params = {{"x", 0, 10, 0.5, {}, 0}};
    r.maxIterations = 50;
    l.rule(r);
    EventLog log;
    RunOptions o;
    o.log = &log;
    Executor ex(l.net, o);
    FeedbackOutcome outcome = ex.run().feedback.at(0).outcome;
    return std::pair{warnings(log), outcome};
  };
  // (x - 5)^2: 25 at both ends, 0 in the middle.
  auto [w1, o1] = bisect(false, 5, 9, 10);
  EXPECT_TRUE(contains(w1, "the criterion is not monotonic over 'x'")) << w1;
  // y = x never reaches [100, 200].
  auto [w2, o2] = bisect(true, 0, 100, 200);
  EXPECT_EQ(o2, FeedbackOutcome::LimitReached);
  EXPECT_TRUE(contains(w2, "the goal range [100, 200] lies outside the criterion's values at the ends of 'x'")) << w2;
  (void)o1;
}

TEST(Feedback, ABlockFailingInsideTheLoopEndsItWithTheIterationNumber) {
  Net net;
  int f = net.addBlock("Test/Function", "f");
  net.block(f)->setParam("linear", true);  // y = x
  int bad = net.addBlock("Test/Throw", "bad");
  net.block(bad)->setParam("above", 5.5);
  int e = net.addBlock("Test/Add", "e");
  link(net, f, "y", bad, "in");
  link(net, bad, "out", e, "a");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Maximize;
  r.params = {{"x", 0, 10, 1, 0.0, 0}};
  r.maxIterations = 50;
  ASSERT_EQ(net.setFeedback(r), "");
  link(net, e, "sum", f, FeedbackInput, true);
  Executor ex(net, {});
  RunResult res = ex.run();
  EXPECT_EQ(res.status, RunStatus::Failed);
  const FeedbackResult& fb = res.feedback.at(0);
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Failed);
  EXPECT_EQ(fb.message, "in iteration 6: block 'bad' (Test/Throw) failed: deliberate failure") << fb.message;
  EXPECT_EQ(fb.iterations, 6);
  EXPECT_TRUE(contains(allProblems(res.failures), "feedback loop on 'f' failed in iteration 6: block 'bad'")) << allProblems(res.failures);
}

TEST(Feedback, BadRulesAreReportedNamingBlockAndParameter) {
  auto problems = [](auto edit) {
    Loop l(0, 0);
    FeedbackRule r;
    r.objective = Objective::Minimize;
    r.params = {{"x", -10, 10, 0.5, {}, 0}};
    r.maxIterations = 10;
    edit(r, l);
    r.block = l.f;
    std::string why = l.net.setFeedback(r);
    if (!why.empty()) return why;
    link(l.net, l.eval, "sum", l.f, FeedbackInput, true);
    return allProblems(l.net.validate());
  };
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.maxIterations = 0; }), "has no iteration bound"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.params[0].name = "nope"; }),
                       "Test/Function 'f' has no parameter 'nope'"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.params[0].block = 99; }), "belongs to unknown block id 99"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.params[0].to = 5000; }),
                       "feedback rule on 'f', parameter 'x': range [-10, 5000] leaves the parameter's range"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.params[0].initial = 20; }),
                       "parameter 'x': initial value 20 is outside the rule's range [-10, 10]"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) {
                         r.objective = Objective::Goal;
                         r.goalMin = 5;
                         r.goalMax = 1;
                       }),
                       "goal minimum 5 is above goal maximum 1"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) { r.params.push_back({"k", 0, 3, 1, {}, 0}); }),
                       "a sweep drives exactly one parameter (use nelder-mead for several)"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) {
                         r.strategy = Strategy::NelderMead;
                         r.objective = Objective::None;
                       }),
                       "nelder-mead needs an objective"));
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop&) {
                         r.strategy = Strategy::NelderMead;
                         r.params.push_back({"x", -10, 10, 0.5, {}, 0});
                       }),
                       "parameter 'x' is driven twice"));
  // A parameter of a block the evaluator does not depend on cannot steer the criterion.
  EXPECT_TRUE(contains(problems([](FeedbackRule& r, Loop& l) {
                         r.strategy = Strategy::NelderMead;
                         int side = l.net.addBlock("Test/Constant", "side");
                         r.params.push_back({"value", -1, 1, 0.5, {}, side});
                       }),
                       "the feedback link comes from 'eval', which is not downstream of 'side', so the parameters of "
                       "'side' cannot change it"));
  // A well-formed two-parameter rule has no problems.
  EXPECT_EQ(problems([](FeedbackRule& r, Loop&) {
              r.strategy = Strategy::NelderMead;
              r.params.push_back({"k", -5, 5, 1, {}, 0});
            }),
            "");
}
