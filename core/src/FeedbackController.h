#pragma once
// Internal: the decision part of Algorithm 2 for one feedback rule. It proposes parameter
// values, is told the criterion each produced, and decides when the loop ends. What it keeps
// is common to every strategy (grid, values tried, bounds, history, outcome); where to look
// next is the named strategy's search (FeedbackStrategyRegistry).

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "logicnet/Executor.h"
#include "logicnet/FeedbackLoop.h"
#include "logicnet/FeedbackSearch.h"
#include "logicnet/FeedbackStrategy.h"
#include "logicnet/Net.h"

namespace inet {

class FeedbackController : private FeedbackLoop {
 public:
  using Clock = std::chrono::steady_clock;

  /// `current` holds the values the first pass ran with. A rule whose strategy is not
  /// registered leaves the loop finished with outcome Failed.
  FeedbackController(const FeedbackRule& rule, std::vector<const ParamSpec*> specs, std::vector<double> current,
                     Clock::time_point start);
  ~FeedbackController() override;

  /// The criterion produced by the values last proposed (the first pass's on the first call);
  /// nullopt when the evaluator produced no number.
  void observe(std::optional<double> criterion);

  struct Step {
    bool evaluate = false;       ///< true: run the loop with `values`; false: finished
    std::vector<double> values;  ///< to evaluate, or the chosen ones
  };
  Step next();
  /// Ends the loop now (cancellation, a failed block).
  void abort(FeedbackOutcome outcome, std::string message);

  bool finished() const { return finished_; }
  /// True when the chosen values were not the last ones evaluated, so the loop's blocks must
  /// run once more to leave the outputs of the chosen values.
  bool needsCommit() const { return finished_ && chosen_ != last_; }
  const FeedbackResult& result() const { return result_; }
  FeedbackResult& result() { return result_; }
  int iterations() const { return iterations_; }
  /// Observations that break the strategy's assumption (a criterion that is not monotonic for
  /// bisection, not unimodal for golden-section search), each once, in words; then cleared.
  std::vector<std::string> takeWarnings() { return std::move(warnings_); }

 private:
  // FeedbackLoop: what the strategy's search reads.
  const FeedbackRule& rule() const override { return rule_; }
  const Point& first() const override { return first_; }
  double snap(std::size_t k, double x) const override;
  std::optional<double> score(const Point& x) const override;
  std::optional<double> criterion(const Point& x) const override;
  Point best() const override;
  const std::vector<FeedbackStep>& history() const override { return result_.history; }
  std::string paramName(std::size_t k) const override;
  std::string who() const override;  // "'threshold'"
  void warn(std::string text) override;

  bool inGoal(double c) const;
  bool isIgnored(double c) const;
  /// Lower is better; +inf for ignored or missing values.
  double stepScore(const FeedbackStep& s) const;
  void finish(FeedbackOutcome outcome, Point chosen, std::string message);

  FeedbackRule rule_;
  std::vector<const ParamSpec*> specs_;
  Point first_, last_, chosen_;
  Clock::time_point start_;
  FeedbackResult result_;
  std::map<Point, std::size_t> seen_;  // grid point -> history index
  int iterations_ = 0;
  bool finished_ = false;
  std::vector<std::string> warnings_;
  std::shared_ptr<const FeedbackStrategy> strategy_;  // alive while the loop runs
  std::unique_ptr<FeedbackSearch> search_;
};

}  // namespace inet
