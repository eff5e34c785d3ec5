#pragma once
// Internal: the decision part of Algorithm 2 for one feedback rule. It proposes parameter
// values, is told the criterion each produced, and decides when the loop ends.

#include <chrono>
#include <map>
#include <optional>
#include <string>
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
  /// Observations that break the strategy's assumption (a criterion that is not monotonic for
  /// bisection, not unimodal for golden-section search), each once, in words; then cleared.
  std::vector<std::string> takeWarnings() { return std::move(warnings_); }

 private:
  using Point = std::vector<double>;
  double snap(std::size_t k, double x) const;
  Point snap(const Point& x) const;
  bool inGoal(double c) const;
  bool isIgnored(double c) const;
  /// Lower is better; +inf for ignored or missing values.
  double score(const FeedbackStep& s) const;
  /// The score at a grid point evaluated before, or nullopt.
  std::optional<double> cached(const Point& x) const;
  std::optional<double> cached(double x) const { return cached(Point{x}); }
  std::optional<double> criterionAt(double x) const;
  std::optional<Point> propose();
  std::optional<Point> proposeNelderMead();
  void finish(FeedbackOutcome outcome, Point chosen, std::string message);
  Point best() const;
  void warn(std::string text);
  void checkUnimodal();
  std::string who() const;        // "'threshold'"
  std::string paramName(std::size_t k) const;

  FeedbackRule rule_;
  std::vector<const ParamSpec*> specs_;
  Point first_, last_, chosen_;
  Clock::time_point start_;
  FeedbackResult result_;
  std::map<Point, std::size_t> seen_;  // grid point -> history index
  int iterations_ = 0;
  bool finished_ = false;
  std::vector<std::string> warnings_;
  bool warnedShape_ = false;

  // sweep, bisection, golden section (one parameter)
  long sweepIndex_ = 0, sweepCount_ = 0;
  int phase_ = 0;
  double lo_ = 0, hi_ = 0, mid_ = 0, c_ = 0, d_ = 0;
  bool haveMid_ = false, haveC_ = false, haveD_ = false;
  std::vector<double> grid_;
  std::size_t gridIndex_ = 0;
  bool gridPhase_ = false;

  // Nelder-Mead over the continuous simplex; points are evaluated where they snap to the grid
  enum class Nm { Start, Fill, Order, Reflect, Expand, Contract, Polish, Done };
  Nm nm_ = Nm::Start;
  std::vector<Point> simplex_;
  std::vector<std::optional<double>> fs_;
  Point centroid_, xr_, xe_, xc_, polish_;
  double fr_ = 0;
  bool inside_ = false;
  std::size_t polishDim_ = 0;
  int polishSign_ = 0;
};

}  // namespace inet
