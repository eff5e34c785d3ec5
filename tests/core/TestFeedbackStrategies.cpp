// Feedback strategies behind one interface, registered by name: a strategy written here, in
// the test, runs a net loaded from a file with no edit of the loader, the validation or the
// executor; unknown names are load errors that name the file, the line and the known names.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <thread>

#include "TestUtil.h"
#include "logicnet/Error.h"
#include "logicnet/FeedbackStrategyRegistry.h"

using namespace inet;
using namespace inet::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Compass search, one parameter at a time: from the best point, one stride down and up along
/// each parameter; a better point becomes the centre. After a round without a move every
/// stride halves, down to the grid step; a round without a move at the grid step ends it.
class CoordinateDescent : public FeedbackStrategy {
 public:
  /// `seen` receives every step the searches observe.
  explicit CoordinateDescent(std::shared_ptr<std::vector<FeedbackStep>> seen = {}) : seen_(std::move(seen)) {}
  std::string name() const override { return "coordinate-descent"; }
  std::string description() const override { return "one parameter at a time, in halving strides"; }
  bool supports(Objective o) const override { return o != Objective::None; }
  std::size_t maxParameters() const override { return 8; }
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override {
    return std::make_unique<Search>(loop, seen_);
  }

 private:
  std::shared_ptr<std::vector<FeedbackStep>> seen_;

  class Search : public FeedbackSearch {
   public:
    Search(FeedbackLoop& loop, std::shared_ptr<std::vector<FeedbackStep>> seen)
        : loop_(loop), seen_(std::move(seen)), centre_(loop.snap(loop.first())) {
      for (const FeedbackParam& p : loop.rule().params) stride_.push_back(std::max(p.step, (p.to - p.from) / 4));
    }
    std::optional<FeedbackLoop::Point> propose() override {
      const auto& params = loop_.rule().params;
      for (;;) {
        if (dim_ == params.size()) {  // a round is over
          bool atGrid = true;
          for (std::size_t k = 0; k < params.size(); ++k) atGrid = atGrid && stride_[k] <= params[k].step;
          if (!moved_ && atGrid) return std::nullopt;
          if (!moved_)
            for (std::size_t k = 0; k < params.size(); ++k) stride_[k] = std::max(params[k].step, stride_[k] / 2);
          dim_ = 0;
          sign_ = -1;
          moved_ = false;
        }
        FeedbackLoop::Point cand = centre_;
        cand[dim_] += sign_ * stride_[dim_];
        cand = loop_.snap(cand);
        std::optional<double> s = loop_.score(cand);
        if (!s) return cand;  // asked again once it is evaluated, with the same candidate
        if (*s < loop_.score(centre_).value_or(kInf)) centre_ = cand, moved_ = true;
        if (sign_ < 0)
          sign_ = 1;
        else
          sign_ = -1, ++dim_;
      }
    }
    void observe(const FeedbackStep& step) override {
      if (seen_) seen_->push_back(step);
    }
    std::string doneMessage() const override { return "no stride improves the criterion"; }

   private:
    FeedbackLoop& loop_;
    std::shared_ptr<std::vector<FeedbackStep>> seen_;
    FeedbackLoop::Point centre_;
    std::vector<double> stride_;
    std::size_t dim_ = 0;
    int sign_ = -1;
    bool moved_ = false;
  };
};

/// The example of docs/feedback.md ("Writing a strategy"), as printed there.
class Compass : public inet::FeedbackStrategy {
 public:
  std::string name() const override { return "compass"; }  // strategy="compass" in .inet files
  std::string description() const override { return "grid neighbours of the best point"; }
  bool supports(inet::Objective o) const override { return o != inet::Objective::None; }
  std::size_t maxParameters() const override { return 16; }
  std::unique_ptr<inet::FeedbackSearch> start(inet::FeedbackLoop& loop) const override {
    return std::make_unique<Search>(loop);
  }

 private:
  struct Search : inet::FeedbackSearch {
    inet::FeedbackLoop& loop;
    explicit Search(inet::FeedbackLoop& l) : loop(l) {}
    std::optional<inet::FeedbackLoop::Point> propose() override {
      const auto& params = loop.rule().params;
      for (std::size_t k = 0; k < 2 * params.size(); ++k) {
        inet::FeedbackLoop::Point x = loop.best();
        x[k / 2] += (k % 2 ? 1 : -1) * params[k / 2].step;
        x = loop.snap(x);              // on the grid, inside [from, to]
        if (!loop.score(x)) return x;  // not tried yet: evaluate it
      }
      return std::nullopt;  // every neighbour of the best point was tried: a grid optimum
    }
  };
};

/// Registers a strategy for the scope of a test.
struct Registered {
  std::string name;
  explicit Registered(std::shared_ptr<const FeedbackStrategy> s) : name(s->name()) {
    FeedbackStrategyRegistry::global().add(std::move(s));
  }
  ~Registered() { FeedbackStrategyRegistry::global().remove(name); }
};

// y = (x - 12.5)^2 + (k + 7)^2 + 1 (Test/Function) minimised over x in [-50, 50] step 0.5 and
// k in [-50, 50] step 1 by the strategy `strategy`; line 7 is the rule.
std::string twoParameterNet(const std::string& strategy, const std::string& objective = "minimize") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Function" name="f" x="0" y="0">
    <param name="a">12.5</param><param name="ka">-7</param><param name="b">1</param>
  </block>
  <block id="2" type="Test/Add" name="eval" x="0" y="0"/>
  <feedback block="1" objective=")" +
         objective + R"(" strategy=")" + strategy + R"(" max-iterations="500">
    <param name="x" from="-50" to="50" step="0.5"/>
    <param name="k" from="-50" to="50" step="1" initial="30"/>
  </feedback>
  <link from="1" out="y" to="2" in="a"/>
  <link from="2" out="sum" to="1" in="feedback" feedback="true"/>
</inet>
)";
}

// The reference: every point of the same grid, evaluated with the same formula.
struct GridMinimum {
  double x = 0, k = 0, y = kInf;
  GridMinimum() {
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 100; ++j) {
        double xi = -50 + 0.5 * i, kj = -50 + j, v = (xi - 12.5) * (xi - 12.5) + (kj + 7) * (kj + 7) + 1;
        if (v < y) x = xi, k = kj, y = v;
      }
  }
};

}  // namespace

TEST(FeedbackStrategies, TheBuiltInsAreRegisteredUnderTheirFileNames) {
  const auto& reg = FeedbackStrategyRegistry::global();
  std::vector<std::string> names = reg.names();
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"sweep", "bisect", "golden", "nelder-mead"}));
  for (const char* n : {Strategy::Sweep, Strategy::Bisect, Strategy::Golden, Strategy::NelderMead}) {
    auto s = reg.find(n);
    ASSERT_TRUE(s) << n;
    EXPECT_EQ(s->name(), n);
    EXPECT_FALSE(s->description().empty()) << n;
  }
  EXPECT_EQ(reg.find("nelder-mead")->maxParameters(), std::numeric_limits<std::size_t>::max());
  EXPECT_EQ(reg.find("golden")->maxParameters(), 1u);
  EXPECT_TRUE(reg.find("bisect")->supports(Objective::Goal));
  EXPECT_FALSE(reg.find("bisect")->supports(Objective::Minimize));
  EXPECT_FALSE(reg.find("nelder-mead")->supports(Objective::None));
  EXPECT_EQ(reg.find("random"), nullptr);
}

TEST(FeedbackStrategies, AStrategyRegisteredByATestRunsANetThatNamesIt) {
  auto observed = std::make_shared<std::vector<FeedbackStep>>();
  Registered cd(std::make_shared<CoordinateDescent>(observed));
  TempDir t;
  const std::string text = twoParameterNet("coordinate-descent");
  auto net = loadNet(t.write("cd.inet", text));
  ASSERT_EQ(allProblems(net->validate()), "");
  ASSERT_EQ(net->feedbackRules().size(), 1u);
  EXPECT_EQ(net->feedbackRules()[0].strategy, "coordinate-descent");

  for (int threads : {1, 2}) {
    Block* f = net->blockByName("f");
    f->setParam("x", 0.0);
    observed->clear();
    RunOptions o;
    o.threads = threads;
    Executor ex(*net, o);
    RunResult res = ex.run();
    ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.problems) << allProblems(res.failures);
    const FeedbackResult& fb = res.feedback.at(0);
    const GridMinimum ref;
    EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
    EXPECT_EQ(fb.message, "no stride improves the criterion");
    ASSERT_EQ(fb.chosen.size(), 2u);
    EXPECT_DOUBLE_EQ(fb.chosen[0], ref.x);
    EXPECT_DOUBLE_EQ(fb.chosen[1], ref.k);
    ASSERT_TRUE(fb.criterion);
    EXPECT_DOUBLE_EQ(*fb.criterion, ref.y);
    EXPECT_DOUBLE_EQ(f->param<double>("x"), ref.x) << "the parameter holds the chosen value";
    EXPECT_EQ(f->param<std::int64_t>("k"), static_cast<std::int64_t>(ref.k));
    EXPECT_DOUBLE_EQ(number(*net->blockByName("eval"), "sum"), ref.y) << "the outputs are those of the chosen values";
    // The first pass ran at (0, 30); every evaluation is on the grid, once, and its criterion
    // is the formula's.
    ASSERT_FALSE(fb.history.empty());
    EXPECT_EQ(fb.history[0].params, (std::vector<double>{0, 30}));
    EXPECT_EQ(fb.history.size(), static_cast<std::size_t>(fb.iterations) + 1);
    EXPECT_LT(fb.iterations, 150) << "against 20301 grid points";
    // The search observed every evaluation, the first pass's included, in order.
    ASSERT_EQ(observed->size(), fb.history.size());
    for (std::size_t i = 0; i < fb.history.size(); ++i) {
      EXPECT_EQ((*observed)[i].params, fb.history[i].params) << i;
      EXPECT_EQ((*observed)[i].criterion, fb.history[i].criterion) << i;
    }
    std::set<std::vector<double>> seen;
    for (const FeedbackStep& s : fb.history) {
      EXPECT_TRUE(seen.insert(s.params).second) << "evaluated twice";
      EXPECT_DOUBLE_EQ(std::round(s.params[0] * 2) / 2, s.params[0]);
      EXPECT_DOUBLE_EQ(std::round(s.params[1]), s.params[1]);
      ASSERT_TRUE(s.valid);
      EXPECT_DOUBLE_EQ(s.criterion,
                       (s.params[0] - 12.5) * (s.params[0] - 12.5) + (s.params[1] + 7) * (s.params[1] + 7) + 1);
    }
  }
  // The file keeps the strategy's name on the way back.
  std::string saved = saveNetToString(*net);
  EXPECT_TRUE(contains(saved, "strategy=\"coordinate-descent\"")) << saved;
  EXPECT_EQ(saveNetToString(*loadNetFromString(saved, "again.inet", "")), saved);
}

TEST(FeedbackStrategies, TheExampleOfTheDocsFindsTheGridMinimum) {
  Registered compass(std::make_shared<Compass>());
  auto net = loadNetFromString(twoParameterNet("compass"), "compass.inet", "");
  Executor ex(*net, {});
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.problems) << allProblems(res.failures);
  const FeedbackResult& fb = res.feedback.at(0);
  const GridMinimum ref;
  EXPECT_EQ(fb.outcome, FeedbackOutcome::Converged) << fb.message;
  EXPECT_EQ(fb.message, "the search is complete") << "FeedbackSearch's default";
  EXPECT_EQ(fb.chosen, (std::vector<double>{ref.x, ref.k}));
  ASSERT_TRUE(fb.criterion);
  EXPECT_DOUBLE_EQ(*fb.criterion, ref.y);
  // One grid step at a time from (0, 30) to (12.5, -7): 25 + 37 moves, at most four looks each.
  EXPECT_GE(fb.iterations, 62);
  EXPECT_LE(fb.iterations, 4 * 62 + 4);
}

TEST(FeedbackStrategies, ARegisteredStrategyChecksTheRulesThatNameIt) {
  Registered cd(std::make_shared<CoordinateDescent>());
  auto net = loadNetFromString(twoParameterNet("coordinate-descent", "none"), "none.inet", "");
  // The default check() of FeedbackStrategy, from supports() and maxParameters().
  EXPECT_TRUE(contains(allProblems(net->validate()),
                       "feedback rule on 'f': strategy coordinate-descent does not support objective none (it supports "
                       "goal, minimize, maximize)"))
      << allProblems(net->validate());
  FeedbackRule r = net->feedbackRules()[0];
  r.objective = Objective::Minimize;
  for (int i = 0; i < 7; ++i) r.params.push_back({"x", -1, 1, 1, {}, 0});
  ASSERT_EQ(net->setFeedback(r), "");
  EXPECT_TRUE(
      contains(allProblems(net->validate()), "strategy coordinate-descent drives at most 8 parameters, the rule has 9"))
      << allProblems(net->validate());
  Executor ex(*net, {});
  EXPECT_EQ(ex.run().status, RunStatus::Invalid);
}

TEST(FeedbackStrategies, AnUnknownStrategyInAFileIsALoadErrorNamingFileLineAndKnownNames) {
  TempDir t;
  const std::string path = t.write("annealing.inet", twoParameterNet("simulated-annealing"));
  try {
    loadNet(path);
    FAIL() << "loaded a rule with an unknown strategy";
  } catch (const LoadError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ":7: ", 0), 0u) << m;
    EXPECT_TRUE(contains(
        m, "feedback on 'f': unknown strategy 'simulated-annealing' (known: sweep, bisect, golden, nelder-mead)"))
        << m;
  }
  // Registered, the same name loads; the known names in the message come from the registry.
  {
    Registered cd(std::make_shared<CoordinateDescent>());
    try {
      loadNet(path);
      FAIL() << "loaded a rule with an unknown strategy";
    } catch (const LoadError& e) {
      EXPECT_TRUE(contains(e.what(), "(known: sweep, bisect, golden, nelder-mead, coordinate-descent)")) << e.what();
    }
    EXPECT_NO_THROW(loadNet(t.write("cd.inet", twoParameterNet("coordinate-descent"))));
  }
  // Removed again, a net that names it no longer loads.
  EXPECT_THROW(loadNet(t.file("cd.inet")), LoadError);
}

TEST(FeedbackStrategies, ARuleNamingNoRegisteredStrategyIsRefusedWithTheKnownNames) {
  auto net = loadNetFromString(twoParameterNet("sweep"), "s.inet", "");
  FeedbackRule r = net->feedbackRules()[0];
  r.strategy = "hill-climb";
  EXPECT_EQ(net->setFeedback(r),
            "feedback rule on 'f': unknown strategy 'hill-climb' (known: sweep, bisect, golden, nelder-mead)");
  // A strategy removed after the rule was set: validation says so, and nothing runs.
  std::optional<Registered> cd(std::in_place, std::make_shared<CoordinateDescent>());
  r.strategy = "coordinate-descent";
  ASSERT_EQ(net->setFeedback(r), "");
  cd.reset();
  EXPECT_TRUE(contains(allProblems(net->validate()), "feedback rule on 'f': unknown strategy 'coordinate-descent'"));
  Executor ex(*net, {});
  EXPECT_EQ(ex.run().status, RunStatus::Invalid);
}

TEST(FeedbackStrategies, TheRegistryRefusesBadNamesAndDuplicates) {
  auto& reg = FeedbackStrategyRegistry::global();
  auto message = [&](std::shared_ptr<const FeedbackStrategy> s) {
    try {
      reg.add(std::move(s));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  struct Named : CoordinateDescent {
    std::string n;
    std::size_t most;
    Named(std::string name, std::size_t m = 8) : n(std::move(name)), most(m) {}
    std::string name() const override { return n; }
    std::size_t maxParameters() const override { return most; }
  };
  EXPECT_TRUE(contains(message(std::make_shared<Named>("sweep")), "feedback strategy 'sweep' is already registered"));
  EXPECT_TRUE(
      contains(message(std::make_shared<Named>("two words")), "a name is 1 to 64 letters, digits, '-' and '_'"));
  EXPECT_TRUE(contains(message(std::make_shared<Named>("")), "a name is 1 to 64"));
  EXPECT_TRUE(contains(message(std::make_shared<Named>("none", 0)), "drives no parameter"));
  EXPECT_TRUE(contains(message(nullptr), "null strategy"));
  EXPECT_EQ(reg.names().size(), 4u) << "nothing refused was registered";
  EXPECT_FALSE(reg.remove("no-such"));
}

TEST(FeedbackStrategies, RegisteringWhileLoopsRunIsSafe) {
  // Loops look their strategy up when they start; strategies come and go meanwhile.
  auto net = loadNetFromString(twoParameterNet("nelder-mead"), "nm.inet", "");
  std::atomic<bool> stop{false};
  std::thread churn([&] {
    for (int i = 0; !stop.load(); ++i) {
      Registered r(std::make_shared<CoordinateDescent>());
      EXPECT_TRUE(FeedbackStrategyRegistry::global().find("coordinate-descent"));
    }
  });
  for (int i = 0; i < 20; ++i) {
    net->blockByName("f")->setParam("x", 0.0);
    Executor ex(*net, {});
    RunResult res = ex.run();
    ASSERT_EQ(res.status, RunStatus::Done) << allProblems(res.problems);
    EXPECT_DOUBLE_EQ(res.feedback.at(0).chosen.at(0), 12.5);
    EXPECT_DOUBLE_EQ(res.feedback.at(0).chosen.at(1), -7);
  }
  stop = true;
  churn.join();
}
