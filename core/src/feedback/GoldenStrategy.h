#pragma once
// Internal: strategy "golden", golden-section search on one parameter.

#include "logicnet/FeedbackStrategy.h"

namespace inet {

/// Narrows a bracket of one parameter by the golden ratio toward the minimum (or maximum) of
/// the criterion, then tries the last few grid values: about 1.44 log2 of the grid size
/// passes. Assumes a single valley (or peak), and warns when the values tried show several.
class GoldenStrategy : public FeedbackStrategy {
 public:
  std::string name() const override { return Strategy::Golden; }
  std::string description() const override { return "the optimum of a single-peaked criterion"; }
  bool supports(Objective o) const override { return o == Objective::Minimize || o == Objective::Maximize; }
  std::string check(const FeedbackRule& rule) const override;
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override;
};

}  // namespace inet
