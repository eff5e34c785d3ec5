#pragma once
// How a feedback loop chooses the values it tries (docs/feedback.md, "Writing a strategy").

#include <cstddef>
#include <memory>
#include <string>

#include "logicnet/FeedbackSearch.h"
#include "logicnet/Net.h"

namespace inet {

/// A feedback strategy: what it can do (objectives, number of parameters), a check of a rule,
/// and a factory of per-run searches. It holds no state of a loop, so one instance serves every
/// loop of every net at once: its const members must be thread-safe. Registered by name in
/// FeedbackStrategyRegistry; FeedbackRule::strategy and the .inet attribute `strategy` name it.
///
///   class RandomGrid : public inet::FeedbackStrategy { ... };
///   inet::FeedbackStrategyRegistry::global().add(std::make_shared<RandomGrid>());
class FeedbackStrategy {
 public:
  virtual ~FeedbackStrategy() = default;

  /// The name rules and files use ("sweep"): letters, digits, '-' and '_'.
  virtual std::string name() const = 0;
  /// One short phrase for the Designer's tooltip ("every value of one parameter").
  virtual std::string description() const = 0;
  /// Whether it can run a loop with this objective.
  virtual bool supports(Objective objective) const = 0;
  /// How many parameters one loop may drive (at least 1).
  virtual std::size_t maxParameters() const { return 1; }
  /// Why `rule` does not fit this strategy, "" when it does; Net::validate() shows it after
  /// "feedback rule on 'block': ". The default checks supports() and maxParameters().
  virtual std::string check(const FeedbackRule& rule) const;
  /// A new search for one run of a loop whose rule passed check(). `loop` outlives it.
  virtual std::unique_ptr<FeedbackSearch> start(FeedbackLoop& loop) const = 0;
};

}  // namespace inet
