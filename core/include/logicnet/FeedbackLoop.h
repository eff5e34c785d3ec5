#pragma once
// What a feedback strategy's search sees of the loop it steers (FeedbackStrategy.h).

#include <optional>
#include <string>
#include <vector>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

/// The common part of one feedback loop as a strategy's search sees it: the rule, the grid its
/// steps define, and every point evaluated so far with its score. The engine implements it and
/// keeps the bounds (iterations, time), the goal test and the outcome; a search reads it to
/// decide where to look next. Used from the thread that runs the loop only.
///
///   std::optional<double> s = loop.score({loop.snap(0, 3.2)});  // nullopt: not tried yet
class FeedbackLoop {
 public:
  /// One value per driven parameter, in the order of FeedbackRule::params.
  using Point = std::vector<double>;

  virtual ~FeedbackLoop() = default;

  /// The rule being run: the parameters with their ranges and steps, objective, goal, bounds.
  virtual const FeedbackRule& rule() const = 0;
  /// The values the first pass ran with (the rule's initial values or the parameters' own).
  virtual const Point& first() const = 0;
  /// `x` moved to the nearest grid value of parameter `k`: from + n * step, inside [from, to].
  virtual double snap(std::size_t k, double x) const = 0;
  /// Every coordinate of `x` snapped to its grid.
  Point snap(const Point& x) const {
    Point s(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) s[k] = snap(k, x[k]);
    return s;
  }
  /// The score of a point evaluated before, lower is better: the criterion for minimize, its
  /// negation for maximize, the distance to the goal range for goal, 0 for none; +inf when the
  /// evaluator gave no number or the rule ignores the value. nullopt: not evaluated yet.
  virtual std::optional<double> score(const Point& x) const = 0;
  /// The criterion a point evaluated before produced; nullopt when it was not evaluated or
  /// the evaluator gave no number.
  virtual std::optional<double> criterion(const Point& x) const = 0;
  /// The point with the best score so far (the first values when none counts).
  virtual Point best() const = 0;
  /// Every evaluation so far, the first pass first.
  virtual const std::vector<FeedbackStep>& history() const = 0;
  /// Parameter `k` as messages name it: "x", or "blur.sigma" for another block's parameter.
  virtual std::string paramName(std::size_t k) const = 0;
  /// The feedback block's name in quotes, for messages: "'threshold'".
  virtual std::string who() const = 0;
  /// Reports an observation that breaks the strategy's assumption (a criterion that is not
  /// monotonic, not unimodal); the engine logs it as a warning naming the block.
  virtual void warn(std::string text) = 0;
};

}  // namespace inet
