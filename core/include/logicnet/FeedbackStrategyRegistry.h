#pragma once
// The feedback strategies a rule can name.

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/FeedbackStrategy.h"

namespace inet {

/// Maps strategy names to strategies. The net file loader accepts any registered name,
/// Net::validate() asks the named strategy whether a rule fits, the executor starts its
/// searches and the Designer lists the names: a new strategy needs no edit of any of them.
/// Thread-safe; a strategy stays alive while a loop that started with it runs, even if it is
/// removed meanwhile.
///
///   FeedbackStrategyRegistry::global().add(std::make_shared<MyStrategy>());
///   auto s = FeedbackStrategyRegistry::global().find("sweep");
class FeedbackStrategyRegistry {
 public:
  /// A registry with the built-in strategies: sweep, bisect, golden, nelder-mead.
  FeedbackStrategyRegistry();
  ~FeedbackStrategyRegistry();
  FeedbackStrategyRegistry(const FeedbackStrategyRegistry&) = delete;
  FeedbackStrategyRegistry& operator=(const FeedbackStrategyRegistry&) = delete;

  /// The process-wide registry that rules, files and the Designer use.
  static FeedbackStrategyRegistry& global();

  /// Registers `strategy` under its name. Throws Error for a null strategy, a name that is
  /// empty or not made of letters, digits, '-' and '_', a name already taken, or a
  /// maxParameters() of 0.
  void add(std::shared_ptr<const FeedbackStrategy> strategy);
  /// Removes the strategy called `name`; false when there is none. Rules that name it no
  /// longer validate; loops already running with it finish.
  bool remove(std::string_view name);
  /// The strategy called `name`, or nullptr. In the global registry a miss loads the deferred
  /// plug-in that provides it (PluginManager::loadDefaultOnDemand).
  std::shared_ptr<const FeedbackStrategy> find(std::string_view name) const;
  /// Every strategy, in the order they were registered (the built-ins first).
  std::vector<std::shared_ptr<const FeedbackStrategy>> all() const;
  /// Every name, in the order they were registered (of the plug-ins loaded so far; namesText()
  /// loads the deferred ones first).
  std::vector<std::string> names() const;
  /// The names for messages: "sweep, bisect, golden, nelder-mead".
  std::string namesText() const;
  /// The refusal of a name that is not registered, in the words every refusal uses:
  /// "unknown strategy 'random' (known: sweep, bisect, golden, nelder-mead)".
  std::string unknown(std::string_view name) const;

 private:
  struct Entry {
    std::string name;  // name() once, not per lookup
    std::shared_ptr<const FeedbackStrategy> strategy;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace inet
