#pragma once
// The per-run state of a feedback strategy (FeedbackStrategy.h).

#include <optional>
#include <string>

#include "logicnet/FeedbackLoop.h"

namespace inet {

/// One run of one feedback loop under one strategy, made by FeedbackStrategy::start() when the
/// loop begins and dropped when it ends. The engine asks it for points and tells it what each
/// produced; it ends the loop when propose() has nothing more. The goal range, the iteration
/// bound, the time limit and cancellation are the engine's: a search never checks them.
///
///   while (auto x = search->propose()) { evaluate *x; search->observe(loop.history().back()); }
class FeedbackSearch {
 public:
  virtual ~FeedbackSearch() = default;

  /// The next point to evaluate, on the grid (FeedbackLoop::snap), or nullopt when there is
  /// nothing more to try. A point evaluated before costs nothing: the engine skips it and asks
  /// again, so a search may propose it and read its score from the loop.
  virtual std::optional<FeedbackLoop::Point> propose() = 0;
  /// Told after every evaluation, the first pass's included; the loop's history already holds
  /// `step`. The default does nothing (most searches read FeedbackLoop::score() instead).
  virtual void observe(const FeedbackStep& step) { (void)step; }
  /// Called once when propose() has returned nothing, before the outcome is decided: a last
  /// look at the history, e.g. to warn that the criterion broke the strategy's assumption.
  virtual void exhausted() {}
  /// Why a minimize or maximize loop ended when propose() ran out ("the simplex converged").
  virtual std::string doneMessage() const { return "the search is complete"; }
};

}  // namespace inet
