#pragma once
// Finding and loading plug-ins.

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "logicnet/BlockRegistry.h"

namespace inet {

/// The interface id every plug-in declares; the number is the interface version.
#define INET_PLUGIN_IID "org.imagenets.LogicNet.Plugin/1"

/// What a plug-in implements (besides QObject, for Qt's plug-in machinery):
///
///   class MyPlugin : public QObject, public inet::Plugin {
///     Q_OBJECT
///     Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "myplugin.json")
///     Q_INTERFACES(inet::Plugin)
///    public:
///     void registerBlocks(inet::BlockRegistry& r) override { r.add<MyBlock>(); }
///   };
class Plugin {
 public:
  virtual ~Plugin() = default;
  /// Registers the plug-in's blocks (and data types, via TypeRegistry::instance()).
  virtual void registerBlocks(BlockRegistry& registry) = 0;
};

/// A plug-in file found on disk and what became of it.
struct PluginRecord {
  std::string path;
  std::string name;         ///< from the JSON metadata ("name"), else the file name
  std::string version;
  std::string description;
  bool loaded = false;
  /// Known from the description cache and not loaded yet (PluginManager::loadDefaultOnDemand):
  /// it loads when one of its blocks, data types or strategies is first asked for.
  bool deferred = false;
  std::string error;        ///< why it did not load, "" when loaded or deferred
  std::vector<std::string> blocks;      ///< block types it registers
  std::vector<std::string> types;       ///< data types that became known when it loaded
  std::vector<std::string> strategies;  ///< feedback strategies it registers
};

/// Loads plug-ins into a registry. Every failure is recorded with the file and its reason;
/// a broken plug-in never keeps the others from loading.
///
///   PluginManager pm(BlockRegistry::global());
///   pm.loadDefault();
///   for (auto& r : pm.failures()) std::cerr << r.path << ": " << r.error;
class PluginManager {
 public:
  explicit PluginManager(BlockRegistry& registry = BlockRegistry::global());
  ~PluginManager();

  /// The folders searched by loadDefault(): lib/imagenets/plugins beside the core library,
  /// the same beside the executable, then every folder of INET_PLUGIN_PATH (':'-separated).
  static std::vector<std::string> defaultDirectories();
  /// Loads every plug-in in defaultDirectories() (each file once).
  void loadDefault();
  /// Finds the plug-ins of defaultDirectories() as loadDefault() does, but loads a plug-in that
  /// the description cache knows (the same file, size and modification time) only when the
  /// global registries are first asked for one of its blocks, data types or feedback strategies,
  /// or for a list of everything (BlockRegistry::all(), TypeRegistry::all(), file formats). A
  /// program that runs a net so loads the plug-ins the net uses and no other. Plug-ins the cache
  /// does not know are loaded at once, and the cache is written again. For the global registry.
  void loadDefaultOnDemand();
  /// Loads every deferred plug-in now, one at a time (another thread's demand for one plug-in
  /// waits for one load at most). Safe to call on a thread of its own.
  void loadDeferred();
  /// Whether some plug-ins are still deferred.
  bool hasDeferred() const;
  /// While one lives on a thread, lists of everything (BlockRegistry::all(), TypeRegistry::all(),
  /// file formats) made on that thread list what is loaded and load nothing more; lookups of
  /// one name still load its plug-in. A window can then come up at once and list the rest once
  /// loadDeferred(), on another thread, has loaded it.
  class ListLoadedOnly {
   public:
    ListLoadedOnly();
    ~ListLoadedOnly();
    ListLoadedOnly(const ListLoadedOnly&) = delete;
    ListLoadedOnly& operator=(const ListLoadedOnly&) = delete;

   private:
    bool was_;
  };
  /// The description cache: $INET_PLUGIN_CACHE when set (empty or "off": none), else
  /// $XDG_CACHE_HOME/imagenets/plugins.json, else ~/.cache/imagenets/plugins.json.
  static std::string cachePath();
  /// Loads every shared library in `dir`.
  void loadDirectory(const std::string& dir);
  /// Loads one file; returns its record.
  const PluginRecord& load(const std::string& path);

  std::vector<PluginRecord> records() const;
  /// Records of plug-ins that failed.
  std::vector<PluginRecord> failures() const;

  /// Finds the default plug-ins for the global registry once per process
  /// (loadDefaultOnDemand()); later calls return the same manager. Used by tools and the
  /// Session API.
  static PluginManager& loadGlobalOnce();

 private:
  friend struct PluginDemand;
  const PluginRecord& loadInto(PluginRecord& rec);
  bool provide(int what, std::string_view name);

  BlockRegistry& registry_;
  std::deque<PluginRecord> records_;  // (references stay valid as records are added)
  struct Loaded;
  std::vector<std::unique_ptr<Loaded>> loaded_;
  mutable std::recursive_mutex mutex_;
};

}  // namespace inet

#include <QtPlugin>
Q_DECLARE_INTERFACE(inet::Plugin, INET_PLUGIN_IID)
