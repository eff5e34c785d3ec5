#pragma once
// Internal: strategy "bisect", halving the range toward a goal.

#include "logicnet/FeedbackStrategy.h"

namespace inet {

/// Evaluates both ends of one parameter's range, then halves the bracket toward the goal
/// range: about log2 of the grid size passes. Assumes the criterion rises or falls steadily
/// with the parameter, and warns when it sees otherwise.
class BisectStrategy : public FeedbackStrategy {
 public:
  std::string name() const override { return Strategy::Bisect; }
  std::string description() const override { return "toward a goal, for a monotonic criterion"; }
  bool supports(Objective o) const override { return o == Objective::Goal; }
  std::string check(const FeedbackRule& rule) const override;
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override;
};

}  // namespace inet
