#pragma once
// Finding and loading plug-ins.

#include <memory>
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
  std::string error;        ///< why it did not load, "" when loaded
  std::vector<std::string> blocks;  ///< types it registered
};

/// Loads plug-ins into a registry. Every failure is recorded with the file and its reason;
/// a broken plug-in never keeps the others from loading.
///
///   PluginManager pm(BlockRegistry::global());
///   pm.loadDefault();
///   for (auto& r : pm.records()) if (!r.loaded) std::cerr << r.path << ": " << r.error;
class PluginManager {
 public:
  explicit PluginManager(BlockRegistry& registry = BlockRegistry::global());
  ~PluginManager();

  /// The folders searched by loadDefault(): lib/imagenets/plugins beside the core library,
  /// the same beside the executable, then every folder of INET_PLUGIN_PATH (':'-separated).
  static std::vector<std::string> defaultDirectories();
  /// Loads every plug-in in defaultDirectories() (each file once).
  void loadDefault();
  /// Loads every shared library in `dir`.
  void loadDirectory(const std::string& dir);
  /// Loads one file; returns its record.
  const PluginRecord& load(const std::string& path);

  const std::vector<PluginRecord>& records() const { return records_; }
  /// Records of plug-ins that failed.
  std::vector<PluginRecord> failures() const;

  /// Loads the default plug-ins into the global registry once per process; later calls
  /// return the same manager. Used by tools and the Session API.
  static PluginManager& loadGlobalOnce();

 private:
  BlockRegistry& registry_;
  std::vector<PluginRecord> records_;
  struct Loaded;
  std::vector<std::unique_ptr<Loaded>> loaded_;
};

}  // namespace inet

#include <QtPlugin>
Q_DECLARE_INTERFACE(inet::Plugin, INET_PLUGIN_IID)
