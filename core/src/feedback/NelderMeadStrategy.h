#pragma once
// Internal: strategy "nelder-mead", the downhill simplex over one or more parameters.

#include <limits>

#include "logicnet/FeedbackStrategy.h"

namespace inet {

/// The downhill simplex (Nelder and Mead, 1965) over any number of parameters, of one or
/// several blocks, on the grid their steps define: minimize, maximize or goal. Ends with a
/// pattern search over the grid neighbours of the best point.
class NelderMeadStrategy : public FeedbackStrategy {
 public:
  std::string name() const override { return Strategy::NelderMead; }
  std::string description() const override { return "several parameters at once"; }
  bool supports(Objective o) const override { return o != Objective::None; }
  std::size_t maxParameters() const override { return std::numeric_limits<std::size_t>::max(); }
  std::string check(const FeedbackRule& rule) const override;
  std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const override;
};

}  // namespace inet
