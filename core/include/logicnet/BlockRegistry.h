#pragma once
// The set B* of all available block types.

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Block.h"

namespace inet {

/// Maps block type names to their static description and a factory. Plug-ins fill it.
/// Lookups and creation are thread-safe; the BlockInfo pointers stay valid for its lifetime.
///
///   registry.add<Threshold>();
///   std::unique_ptr<Block> b = registry.create("Segmentation/Threshold");
class BlockRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Block>()>;

  /// An empty registry with only the core's own blocks (Net/SubNet, Net/Input, Net/Output).
  BlockRegistry();
  ~BlockRegistry();
  BlockRegistry(const BlockRegistry&) = delete;
  BlockRegistry& operator=(const BlockRegistry&) = delete;

  /// The process-wide registry that PluginManager fills by default.
  static BlockRegistry& global();

  template <class T>
  void add() {
    addFactory(T::describe(), [] { return std::unique_ptr<Block>(new T()); });
  }
  /// Registers a type. Throws Error when the description is inconsistent (no category, a
  /// duplicate port or parameter, an unknown data type, an invalid default) or the type
  /// name is taken.
  void addFactory(BlockInfo info, Factory factory);

  /// The description of `type`, or null. In the global registry, a miss loads the deferred
  /// plug-in that provides the type (PluginManager::loadDefaultOnDemand), and all(), size() and
  /// fromPlugin() load what they list first.
  const BlockInfo* find(std::string_view type) const;
  /// A new instance with default parameters, or nullptr for an unknown type.
  std::unique_ptr<Block> create(std::string_view type) const;
  /// Every description, sorted by type name.
  std::vector<const BlockInfo*> all() const;
  std::size_t size() const;

  /// Everything registered by `plugin` (the name set while it registered).
  std::vector<const BlockInfo*> fromPlugin(std::string_view plugin) const;

  /// Tags what add() registers from now on with `plugin` (used by PluginManager).
  void setCurrentPlugin(std::string plugin);
  std::string currentPlugin() const;
  /// Removes every type registered under `plugin` (a plug-in that threw while registering).
  void removePlugin(std::string_view plugin);

 private:
  struct Entry;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::string currentPlugin_;
};

/// Initialises a freshly created block: used by BlockRegistry::create; exposed for tests
/// that build a block by hand.
void initBlock(Block& block, const BlockInfo& info, const BlockRegistry* registry);
/// The registry that created `block` (sub-net blocks create their inner nets from it).
const BlockRegistry* registryOf(const Block& block);

}  // namespace inet
