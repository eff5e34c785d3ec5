#include "../Demand.h"
#include "logicnet/FeedbackStrategyRegistry.h"

#include <algorithm>
#include <cctype>

#include "BisectStrategy.h"
#include "GoldenStrategy.h"
#include "NelderMeadStrategy.h"
#include "SweepStrategy.h"
#include "logicnet/Error.h"

namespace inet {

namespace {
bool validName(std::string_view n) {
  return !n.empty() && n.size() <= 64 && std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}
}  // namespace

FeedbackStrategyRegistry::FeedbackStrategyRegistry() {
  add(std::make_shared<SweepStrategy>());
  add(std::make_shared<BisectStrategy>());
  add(std::make_shared<GoldenStrategy>());
  add(std::make_shared<NelderMeadStrategy>());
}

FeedbackStrategyRegistry::~FeedbackStrategyRegistry() = default;

FeedbackStrategyRegistry& FeedbackStrategyRegistry::global() {
  static FeedbackStrategyRegistry registry;
  return registry;
}

void FeedbackStrategyRegistry::add(std::shared_ptr<const FeedbackStrategy> strategy) {
  if (!strategy) throw Error("feedback strategy: cannot register a null strategy");
  std::string name = strategy->name();
  if (!validName(name)) throw Error("feedback strategy '" + name + "': a name is 1 to 64 letters, digits, '-' and '_'");
  if (strategy->maxParameters() < 1) throw Error("feedback strategy '" + name + "' drives no parameter");
  std::lock_guard lock(mutex_);
  for (const Entry& e : entries_)
    if (e.name == name) throw Error("feedback strategy '" + name + "' is already registered");
  entries_.push_back({std::move(name), std::move(strategy)});
}

bool FeedbackStrategyRegistry::remove(std::string_view name) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
  if (it == entries_.end()) return false;
  entries_.erase(it);
  return true;
}

std::shared_ptr<const FeedbackStrategy> FeedbackStrategyRegistry::find(std::string_view name) const {
  auto look = [&]() -> std::shared_ptr<const FeedbackStrategy> {
    std::lock_guard lock(mutex_);
    for (const Entry& e : entries_)
      if (e.name == name) return e.strategy;
    return nullptr;
  };
  if (auto s = look()) return s;
  // A plug-in not loaded yet may provide it (PluginManager::loadDefaultOnDemand).
  if (this == &global() && demand::provide(demand::What::Strategy, name)) return look();
  return nullptr;
}

std::vector<std::shared_ptr<const FeedbackStrategy>> FeedbackStrategyRegistry::all() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<const FeedbackStrategy>> out;
  for (const Entry& e : entries_) out.push_back(e.strategy);
  return out;
}

std::vector<std::string> FeedbackStrategyRegistry::names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

std::string FeedbackStrategyRegistry::namesText() const {
  if (this == &global()) demand::provideAll();  // (for messages: every strategy there is)
  std::string out;
  for (const std::string& n : names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string FeedbackStrategyRegistry::unknown(std::string_view name) const {
  return "unknown strategy '" + std::string(name) + "' (known: " + namesText() + ")";
}

}  // namespace inet
