#pragma once
// Internal: strategy "sweep", every grid value of one parameter in turn.

#include "logicnet/FeedbackStrategy.h"

namespace inet {

/// Visits from, from + step, ... up to `to`: any objective, one parameter. The exhaustive
/// search that assumes nothing of the criterion (the paper's Fig. 6).
class SweepStrategy : public FeedbackStrategy {
 public:
  std::string name() const override { return Strategy::Sweep; }
  std::string description() const override { return "every value of one parameter"; }
  bool supports(Objective) const override { return true; }
  std::string check(const FeedbackRule& rule) const override;
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override;
};

}  // namespace inet
