#pragma once
// Internal: plug-ins loaded on demand. PluginManager::loadDefaultOnDemand() may leave plug-ins
// whose description it knows from its cache unloaded; the global registries call these when a
// lookup misses (a block type, a data type, a strategy that no loaded plug-in has), and before
// they list everything. Without deferred plug-ins each call is one relaxed atomic load.

#include <string_view>

namespace inet::demand {

enum class What { Block, Type, Strategy, Plugin };

/// Loads the deferred plug-in that provides `name`; true when one was loaded.
bool provide(What what, std::string_view name);
/// Loads every deferred plug-in.
void provideAll();

}  // namespace inet::demand
