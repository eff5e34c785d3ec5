#include "logicnet/PluginManager.h"

#include <dlfcn.h>

#include <QJsonObject>
#include <QPluginLoader>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

#include "logicnet/FeedbackStrategyRegistry.h"

#ifndef INET_LIBDIR
#define INET_LIBDIR "lib"
#endif

namespace fs = std::filesystem;

namespace inet {

struct PluginManager::Loaded {
  std::unique_ptr<QPluginLoader> loader;
};

PluginManager::PluginManager(BlockRegistry& registry) : registry_(registry) {}
// Plug-ins stay loaded for the life of the process: their blocks may still be alive.
PluginManager::~PluginManager() = default;

std::vector<std::string> PluginManager::defaultDirectories() {
  std::vector<std::string> dirs;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) return;
    std::string c = fs::weakly_canonical(p, ec).string();
    if (std::find(dirs.begin(), dirs.end(), c) == dirs.end()) dirs.push_back(c);
  };
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&PluginManager::defaultDirectories), &info) && info.dli_fname)
    add(fs::path(info.dli_fname).parent_path() / "imagenets" / "plugins");
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    add(exe.parent_path() / ".." / INET_LIBDIR / "imagenets" / "plugins");
    add(exe.parent_path() / ".." / "lib" / "imagenets" / "plugins");
  }
  if (const char* env = std::getenv("INET_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      auto end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) add(s.substr(start, end - start));
      start = end + 1;
    }
  }
  return dirs;
}

void PluginManager::loadDefault() {
  for (const auto& d : defaultDirectories()) loadDirectory(d);
}

void PluginManager::loadDirectory(const std::string& dir) {
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load(f.string());
}

const PluginRecord& PluginManager::load(const std::string& path) {
  std::error_code ec;
  std::string canon = fs::weakly_canonical(path, ec).string();
  for (const auto& r : records_)
    if (r.path == canon) return r;
  PluginRecord rec;
  rec.path = canon;
  rec.name = fs::path(path).stem().string();
  if (rec.name.rfind("lib", 0) == 0) rec.name = rec.name.substr(3);
  auto fail = [&](std::string why) -> const PluginRecord& {
    rec.error = std::move(why);
    records_.push_back(std::move(rec));
    return records_.back();
  };
  if (!fs::exists(path, ec)) return fail("no such file");

  auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(canon));
  QJsonObject meta = loader->metaData();
  if (meta.isEmpty()) return fail("not an ImageNets plug-in: the file has no Qt plug-in metadata");
  std::string iid = meta.value("IID").toString().toStdString();
  if (iid != INET_PLUGIN_IID) {
    std::string base = INET_PLUGIN_IID;
    base = base.substr(0, base.rfind('/') + 1);
    if (iid.rfind(base, 0) == 0)
      return fail("built for plug-in interface version " + iid.substr(base.size()) + ", this ImageNets loads version " +
                  std::string(INET_PLUGIN_IID).substr(base.size()) + ": rebuild the plug-in");
    return fail("not an ImageNets plug-in: its interface is '" + iid + "', expected '" INET_PLUGIN_IID "'");
  }
  QJsonObject md = meta.value("MetaData").toObject();
  if (md.contains("name")) rec.name = md.value("name").toString().toStdString();
  rec.version = md.value("version").toString().toStdString();
  rec.description = md.value("description").toString().toStdString();
  for (const auto& r : records_)
    if (r.loaded && r.name == rec.name) return fail("a plug-in named '" + rec.name + "' is already loaded from " + r.path);

  loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
  QObject* instance = loader->instance();
  if (!instance) return fail("cannot be loaded: " + loader->errorString().toStdString());
  auto* plugin = qobject_cast<Plugin*>(instance);
  if (!plugin) return fail("does not implement inet::Plugin");

  registry_.setCurrentPlugin(rec.name);
  // A plug-in may register feedback strategies too; one that throws leaves none of them.
  FeedbackStrategyRegistry& strategies = FeedbackStrategyRegistry::global();
  const std::vector<std::string> strategiesBefore = strategies.names();
  std::string error;
  try {
    plugin->registerBlocks(registry_);
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "an exception that is not a std::exception";
  }
  registry_.setCurrentPlugin({});
  if (!error.empty()) {
    registry_.removePlugin(rec.name);
    for (const std::string& n : strategies.names())
      if (std::find(strategiesBefore.begin(), strategiesBefore.end(), n) == strategiesBefore.end()) strategies.remove(n);
    return fail("threw while registering its blocks: " + error);
  }
  for (const BlockInfo* i : registry_.fromPlugin(rec.name)) rec.blocks.push_back(i->type);
  rec.loaded = true;
  auto l = std::make_unique<Loaded>();
  l->loader = std::move(loader);
  loaded_.push_back(std::move(l));
  records_.push_back(std::move(rec));
  return records_.back();
}

std::vector<PluginRecord> PluginManager::failures() const {
  std::vector<PluginRecord> v;
  for (const auto& r : records_)
    if (!r.loaded) v.push_back(r);
  return v;
}

PluginManager& PluginManager::loadGlobalOnce() {
  static PluginManager pm(BlockRegistry::global());
  static std::once_flag once;
  std::call_once(once, [] { pm.loadDefault(); });
  return pm;
}

}  // namespace inet
