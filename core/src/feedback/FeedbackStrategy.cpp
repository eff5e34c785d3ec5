#include "logicnet/FeedbackStrategy.h"

namespace inet {

std::string FeedbackStrategy::check(const FeedbackRule& rule) const {
  if (!supports(rule.objective)) {
    std::string allowed;
    for (Objective o : {Objective::None, Objective::Goal, Objective::Minimize, Objective::Maximize})
      if (supports(o)) allowed += std::string(allowed.empty() ? "" : ", ") + toString(o);
    return "strategy " + name() + " does not support objective " + toString(rule.objective) + " (it supports " +
           (allowed.empty() ? std::string("none of them") : allowed) + ")";
  }
  if (rule.params.size() > maxParameters())
    return "strategy " + name() + " drives at most " + std::to_string(maxParameters()) + " parameter" +
           (maxParameters() == 1 ? "" : "s") + ", the rule has " + std::to_string(rule.params.size());
  return {};
}

}  // namespace inet
