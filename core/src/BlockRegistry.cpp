#include "logicnet/BlockRegistry.h"

#include <algorithm>
#include <set>

#include "CoreBlocks.h"
#include "Demand.h"
#include "logicnet/Net.h"

namespace inet {

struct BlockRegistry::Entry {
  BlockInfo info;
  Factory factory;
};

BlockRegistry::BlockRegistry() {
  setCurrentPlugin("core");
  registerCoreBlocks(*this);
  setCurrentPlugin({});
}

BlockRegistry::~BlockRegistry() = default;

BlockRegistry& BlockRegistry::global() {
  static BlockRegistry r;
  return r;
}

namespace {
std::string checkInfo(const BlockInfo& info) {
  const auto& types = TypeRegistry::instance();
  if (info.type.empty() || info.category().empty() || info.name().empty())
    return "type name '" + info.type + "' must be 'Category/Name'";
  if (info.description.empty()) return info.type + ": has no description";
  if (!info.handleProblem.empty()) return info.type + ": " + info.handleProblem;
  std::set<std::string> seen;
  for (const auto& p : info.inputs)
    if (p.name == FeedbackInput)
      return info.type + ": input name '" + p.name + "' is reserved for feedback loops";
  for (const auto& p : info.outputs)
    if (p.name == HistoryOutput)
      return info.type + ": output name '" + p.name + "' is reserved for the history of feedback loops";
  for (const auto& p : info.inputs) {
    if (!seen.insert("in:" + p.name).second) return info.type + ": duplicate input '" + p.name + "'";
    if (!types.contains(p.type)) return info.type + ": input '" + p.name + "' has unknown data type '" + p.type + "'";
  }
  for (const auto& p : info.outputs) {
    if (!seen.insert("out:" + p.name).second) return info.type + ": duplicate output '" + p.name + "'";
    if (!types.contains(p.type)) return info.type + ": output '" + p.name + "' has unknown data type '" + p.type + "'";
  }
  for (const PortGroup& g : info.inputGroups) {
    const ParamSpec* count = info.findParam(g.countParam);
    if (!count || (count->kind != ParamKind::Int && count->kind != ParamKind::String))
      return info.type + ": repeated inputs '" + g.name + "' need an integer or text parameter '" + g.countParam + "'";
    if (count->kind == ParamKind::Int && count->min < 0)
      return info.type + "." + g.countParam + ": a number of inputs cannot be negative";
    if (!types.contains(g.type)) return info.type + ": inputs '" + g.name + "' have unknown data type '" + g.type + "'";
    if (!seen.insert("group:" + g.name).second) return info.type + ": duplicate repeated inputs '" + g.name + "'";
    auto numbered = [&](const std::string& n) {  // n is g.name followed by digits
      return n.size() > g.name.size() && n.compare(0, g.name.size(), g.name) == 0 &&
             n.find_first_not_of("0123456789", g.name.size()) == std::string::npos;
    };
    for (const auto& p : info.inputs)
      if (numbered(p.name)) return info.type + ": input '" + p.name + "' clashes with the repeated inputs '" + g.name + "'";
    for (const PortGroup& h : info.inputGroups)
      if (&h != &g && numbered(h.name))
        return info.type + ": repeated inputs '" + h.name + "' clash with the repeated inputs '" + g.name + "'";
  }
  for (const auto& p : info.params) {
    if (p.name.empty() || !seen.insert("param:" + p.name).second)
      return info.type + ": duplicate or empty parameter name '" + p.name + "'";
    if (p.isNumeric() && !(p.min <= p.max)) return info.type + "." + p.name + ": min is above max";
    std::string why = p.check(p.defaultValue);
    if (!why.empty()) return info.type + "." + p.name + ": default " + why;
  }
  return {};
}
}  // namespace

void BlockRegistry::addFactory(BlockInfo info, Factory factory) {
  if (std::string why = checkInfo(info); !why.empty()) throw Error("cannot register block: " + why);
  std::lock_guard lock(mutex_);
  for (const auto& e : entries_)
    if (e->info.type == info.type)
      throw Error("cannot register block: " + info.type + " is already registered by " +
                  (e->info.plugin.empty() ? std::string("the application") : e->info.plugin));
  info.plugin = currentPlugin_;
  auto e = std::make_unique<Entry>();
  e->info = std::move(info);
  e->factory = std::move(factory);
  entries_.push_back(std::move(e));
}

const BlockInfo* BlockRegistry::find(std::string_view type) const {
  auto look = [&]() -> const BlockInfo* {
    std::lock_guard lock(mutex_);
    for (const auto& e : entries_)
      if (e->info.type == type) return &e->info;
    return nullptr;
  };
  if (const BlockInfo* i = look()) return i;
  // A plug-in not loaded yet may provide it (PluginManager::loadDefaultOnDemand).
  if (this == &global() && demand::provide(demand::What::Block, type)) return look();
  return nullptr;
}

std::unique_ptr<Block> BlockRegistry::create(std::string_view type) const {
  auto look = [&]() -> const Entry* {
    std::lock_guard lock(mutex_);
    for (const auto& e : entries_)
      if (e->info.type == type) return e.get();
    return nullptr;
  };
  const Entry* entry = look();
  if (!entry && this == &global() && demand::provide(demand::What::Block, type)) entry = look();
  if (!entry) return nullptr;
  std::unique_ptr<Block> b = entry->factory();
  initBlock(*b, entry->info, this);
  return b;
}

std::vector<const BlockInfo*> BlockRegistry::all() const {
  if (this == &global()) demand::provideAll();
  std::vector<const BlockInfo*> v;
  {
    std::lock_guard lock(mutex_);
    for (const auto& e : entries_) v.push_back(&e->info);
  }
  std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->type < b->type; });
  return v;
}

std::size_t BlockRegistry::size() const {
  if (this == &global()) demand::provideAll();
  std::lock_guard lock(mutex_);
  return entries_.size();
}

std::vector<const BlockInfo*> BlockRegistry::fromPlugin(std::string_view plugin) const {
  if (this == &global()) demand::provide(demand::What::Plugin, plugin);
  std::vector<const BlockInfo*> v;
  {
    std::lock_guard lock(mutex_);
    for (const auto& e : entries_)
      if (e->info.plugin == plugin) v.push_back(&e->info);
  }
  std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->type < b->type; });
  return v;
}

std::string BlockRegistry::currentPlugin() const {
  std::lock_guard lock(mutex_);
  return currentPlugin_;
}

void BlockRegistry::setCurrentPlugin(std::string plugin) {
  std::lock_guard lock(mutex_);
  currentPlugin_ = std::move(plugin);
}

void BlockRegistry::removePlugin(std::string_view plugin) {
  std::lock_guard lock(mutex_);
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](auto& e) { return e->info.plugin == plugin; }),
                 entries_.end());
}

void initBlock(Block& block, const BlockInfo& info, const BlockRegistry* registry) {
  block.info_ = &info;
  block.registry_ = registry;
  block.rebuildSlots();  // a new block is in no compiled plan: no need to bump the shape epoch
  if (!info.inputGroups.empty()) block.rebuildGroups();
}

const BlockRegistry* registryOf(const Block& block) { return block.registry_; }

}  // namespace inet
