#pragma once
// Internal: the decision part of Algorithm 2 for one feedback rule. It proposes parameter
// values, is told the criterion each produced, and decides when the loop ends.

#include <chrono>
#include <map>
#include <optional>
#include <vector>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

class FeedbackController {
 public:
  using Clock = std::chrono::steady_clock;

  /// `current` holds the values the first pass ran with.
  FeedbackController(const FeedbackRule& rule, std::vector<const ParamSpec*> specs, std::vector<double> current,
                     Clock::time_point start);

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

 private:
  double snap(double x) const;
  bool inGoal(double c) const;
  bool isIgnored(double c) const;
  /// Lower is better; +inf for ignored or missing values.
  double score(const FeedbackStep& s) const;
  std::optional<double> cached(double x) const;
  std::optional<double> propose();
  void finish(FeedbackOutcome outcome, std::vector<double> chosen, std::string message);
  std::vector<double> best() const;

  FeedbackRule rule_;
  std::vector<const ParamSpec*> specs_;
  std::vector<double> first_, last_, chosen_;
  Clock::time_point start_;
  FeedbackResult result_;
  std::map<double, std::size_t> seen_;  // single-parameter cache: value -> history index
  int iterations_ = 0;
  bool finished_ = false;

  // strategy state
  long sweepIndex_ = 0, sweepCount_ = 0;
  int phase_ = 0;
  double lo_ = 0, hi_ = 0, mid_ = 0, c_ = 0, d_ = 0;
  bool haveMid_ = false, haveC_ = false, haveD_ = false;
  std::vector<double> grid_;
  std::size_t gridIndex_ = 0;
  bool gridPhase_ = false;
};

}  // namespace inet
