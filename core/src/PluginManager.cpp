#include "logicnet/PluginManager.h"

#include <dlfcn.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPluginLoader>
#include <QSaveFile>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <atomic>
#include <mutex>
#include <map>
#include <set>
#include <thread>

#include "Demand.h"
#include "PluginScan.h"
#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/Types.h"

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

namespace {
// The shared libraries in `dir`, sorted by name.
std::vector<fs::path> pluginFiles(const std::string& dir) {
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

void PluginManager::loadDirectory(const std::string& dir) {
  for (const auto& f : pluginFiles(dir)) load(f.string());
}

namespace {

// While set on a thread, the registries' lists do not load deferred plug-ins (the manager's own
// before-and-after lists of what a plug-in registered).
thread_local bool t_quiet = false;
// While set (PluginManager::ListLoadedOnly), lists of everything load nothing.
thread_local bool t_listLoadedOnly = false;
struct Quiet {
  bool was = t_quiet;
  Quiet() { t_quiet = true; }
  ~Quiet() { t_quiet = was; }
};

std::vector<std::string> typeIds() {
  Quiet q;
  std::vector<std::string> ids;
  for (const TypeInfo& t : TypeRegistry::instance().all()) ids.push_back(t.id);
  return ids;
}

std::vector<std::string> added(const std::vector<std::string>& before, const std::vector<std::string>& after) {
  std::vector<std::string> v;
  for (const std::string& n : after)
    if (std::find(before.begin(), before.end(), n) == before.end()) v.push_back(n);
  return v;
}

bool contains(const std::vector<std::string>& v, std::string_view s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string canonical(const std::string& path) {
  std::error_code ec;
  return fs::weakly_canonical(path, ec).string();
}

std::string stemName(const std::string& path) {
  std::string name = fs::path(path).stem().string();
  return name.rfind("lib", 0) == 0 ? name.substr(3) : name;
}

// The manager that has deferred plug-ins, if any (the global one).
std::atomic<PluginManager*> g_onDemand{nullptr};

}  // namespace

const PluginRecord& PluginManager::load(const std::string& path) {
  std::lock_guard lock(mutex_);
  const std::string canon = canonical(path);
  for (auto& r : records_)
    if (r.path == canon) return r.deferred ? loadInto(r) : r;
  PluginRecord& rec = records_.emplace_back();
  rec.path = canon;
  rec.name = stemName(path);
  return loadInto(rec);
}

const PluginRecord& PluginManager::loadInto(PluginRecord& rec) {
  rec.deferred = false;
  rec.loaded = false;
  rec.blocks.clear();
  rec.types.clear();
  rec.strategies.clear();
  auto fail = [&](std::string why) -> const PluginRecord& {
    rec.error = std::move(why);
    return rec;
  };
  std::error_code ec;
  if (!fs::exists(rec.path, ec)) return fail("no such file");

  auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(rec.path));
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
    if (&r != &rec && (r.loaded || r.deferred) && r.name == rec.name)
      return fail("a plug-in named '" + rec.name + "' is already loaded from " + r.path);

  FeedbackStrategyRegistry& strategies = FeedbackStrategyRegistry::global();
  const std::vector<std::string> typesBefore = typeIds();
  const std::vector<std::string> strategiesBefore = strategies.names();
  loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
  QObject* instance = loader->instance();
  if (!instance) return fail("cannot be loaded: " + loader->errorString().toStdString());
  auto* plugin = qobject_cast<Plugin*>(instance);
  if (!plugin) return fail("does not implement inet::Plugin");

  // A plug-in's registration may need another plug-in (a type it uses), which then loads
  // inside this one: keep the tag of whatever registers around this one.
  const std::string outer = registry_.currentPlugin();
  registry_.setCurrentPlugin(rec.name);
  // A plug-in may register feedback strategies too; one that throws leaves none of them.
  std::string error;
  try {
    plugin->registerBlocks(registry_);
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "an exception that is not a std::exception";
  }
  registry_.setCurrentPlugin(outer);
  if (!error.empty()) {
    registry_.removePlugin(rec.name);
    for (const std::string& n : added(strategiesBefore, strategies.names())) strategies.remove(n);
    return fail("threw while registering its blocks: " + error);
  }
  for (const BlockInfo* i : registry_.fromPlugin(rec.name)) rec.blocks.push_back(i->type);
  rec.types = added(typesBefore, typeIds());
  rec.strategies = added(strategiesBefore, strategies.names());
  rec.error.clear();
  rec.loaded = true;
  auto l = std::make_unique<Loaded>();
  l->loader = std::move(loader);
  loaded_.push_back(std::move(l));
  return rec;
}

std::vector<PluginRecord> PluginManager::records() const {
  std::lock_guard lock(mutex_);
  return {records_.begin(), records_.end()};
}

// ---- On demand --------------------------------------------------------------------------------

std::string PluginManager::cachePath() {
  if (const char* c = std::getenv("INET_PLUGIN_CACHE")) {
    std::string s(c);
    return s == "off" ? std::string() : s;
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "imagenets" / "plugins.json").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "imagenets" / "plugins.json").string();
  return {};
}

namespace {

// What identifies a plug-in file's version: its size and modification time.
bool fileStamp(const std::string& path, std::string& size, std::string& mtime) {
  std::error_code ec;
  auto sz = fs::file_size(path, ec);
  if (ec) return false;
  auto t = fs::last_write_time(path, ec);
  if (ec) return false;
  size = std::to_string(sz);
  mtime = std::to_string(static_cast<long long>(t.time_since_epoch().count()));
  return true;
}

QJsonArray toJson(const std::vector<std::string>& v) {
  QJsonArray a;
  for (const auto& s : v) a.append(QString::fromStdString(s));
  return a;
}

std::vector<std::string> fromJson(const QJsonValue& v) {
  std::vector<std::string> out;
  for (const QJsonValue& e : v.toArray()) out.push_back(e.toString().toStdString());
  return out;
}

/// The cache entry of a plug-in file: its stamp and what it registers.
QJsonObject cacheEntry(const std::string& size, const std::string& mtime, const PluginRecord& r) {
  QJsonObject e;
  e.insert("size", QString::fromStdString(size));
  e.insert("mtime", QString::fromStdString(mtime));
  e.insert("name", QString::fromStdString(r.name));
  e.insert("version", QString::fromStdString(r.version));
  e.insert("description", QString::fromStdString(r.description));
  e.insert("blocks", toJson(r.blocks));
  e.insert("types", toJson(r.types));
  e.insert("strategies", toJson(r.strategies));
  return e;
}

}  // namespace

void PluginManager::loadDefaultOnDemand() {
  std::lock_guard lock(mutex_);
  const std::string cacheFile = cachePath();
  // The cache: per plug-in path, its size and time and what it registered.
  QJsonObject cached;
  if (!cacheFile.empty()) {
    QFile f(QString::fromStdString(cacheFile));
    if (f.open(QIODevice::ReadOnly)) {
      QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
      if (root.value("iid").toString() == INET_PLUGIN_IID && root.value("format").toInt() == 1)
        cached = root.value("plugins").toObject();
    }
  }
  bool rewrite = false;
  std::vector<std::string> files;  // in the order loadDefault() loads them
  for (const auto& d : defaultDirectories())
    for (const auto& f : pluginFiles(d)) files.push_back(canonical(f.string()));
  const std::set<std::string> searched(files.begin(), files.end());
  auto hasRecord = [&](auto pred) { return std::any_of(records_.begin(), records_.end(), pred); };
  auto isFresh = [&](const std::string& path) {
    std::string size, mtime;
    const QJsonObject c = cached.value(QString::fromStdString(path)).toObject();
    return fileStamp(path, size, mtime) && !c.isEmpty() && c.value("size").toString().toStdString() == size &&
           c.value("mtime").toString().toStdString() == mtime;
  };
  // The plug-ins the cache does not know are described by a process of their own each, all
  // before any is taken: one that crashes, ends the process or hangs takes that process down.
  std::vector<std::string> unknown;
  std::set<std::string> fresh;  // (each file stamped once)
  for (const std::string& path : files) {
    if (hasRecord([&](const PluginRecord& r) { return r.path == path; })) continue;
    if (isFresh(path)) fresh.insert(path);
    else unknown.push_back(path);
  }
  std::map<std::string, scan::Outcome> scanned;
  if (!unknown.empty()) {
    const std::string scanner = scan::scannerPath();
    const int parallel = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
    std::vector<scan::Outcome> outcomes = scan::describe(unknown, scanner, scan::timeout(), parallel);
    for (std::size_t i = 0; i < unknown.size(); ++i) scanned.emplace(unknown[i], std::move(outcomes[i]));
  }
  QJsonObject now;
  for (const std::string& path : files) {
    if (hasRecord([&](const PluginRecord& r) { return r.path == path; })) continue;
    std::string size, mtime;
    const bool stamped = fileStamp(path, size, mtime);
    QJsonObject c = cached.value(QString::fromStdString(path)).toObject();
    auto it = scanned.find(path);
    const bool isFreshEntry = fresh.count(path) > 0;
    if (isFreshEntry && c.contains("error")) {
      // Known to take its process down while it loads: told again, never loaded.
      PluginRecord& rec = records_.emplace_back();
      rec.path = path;
      rec.name = stemName(path);
      rec.error = c.value("error").toString().toStdString();
      now.insert(QString::fromStdString(path), c);
      continue;
    }
    if (it != scanned.end()) {
      const scan::Outcome& o = it->second;
      using K = scan::Outcome::Kind;
      if (o.kind == K::Crashed || o.kind == K::Exited || o.kind == K::Hung) {
        PluginRecord& rec = records_.emplace_back();
        rec.path = path;
        rec.name = stemName(path);
        rec.error = o.why;
        if (stamped) {
          QJsonObject e;
          e.insert("size", QString::fromStdString(size));
          e.insert("mtime", QString::fromStdString(mtime));
          e.insert("error", QString::fromStdString(o.why));
          now.insert(QString::fromStdString(path), e);
          rewrite = true;
        }
        continue;
      }
      // Described: taken as the cache would give it, deferred, loaded here when asked for.
      if (o.kind == K::Described) c = cacheEntry(size, mtime, o.record);
      // (Refused, or no scanner: loaded here, which says why exactly as loadDefault() does.)
    }
    const bool described = isFreshEntry || (it != scanned.end() && it->second.kind == scan::Outcome::Kind::Described);
    const std::string name = c.value("name").toString().toStdString();
    // (A name taken already: load() says so, as loadDefault() would.)
    const bool clash = hasRecord([&](const PluginRecord& r) { return (r.loaded || r.deferred) && r.name == name; });
    if (described && stamped && !clash) {
      PluginRecord& rec = records_.emplace_back();
      rec.path = path;
      rec.name = name;
      rec.version = c.value("version").toString().toStdString();
      rec.description = c.value("description").toString().toStdString();
      rec.blocks = fromJson(c.value("blocks"));
      rec.types = fromJson(c.value("types"));
      rec.strategies = fromJson(c.value("strategies"));
      rec.deferred = true;
      now.insert(QString::fromStdString(path), c);
      if (!isFreshEntry) rewrite = true;
      continue;
    }
    const PluginRecord& rec = load(path);
    if (!rec.loaded || !stamped) continue;
    now.insert(QString::fromStdString(path), cacheEntry(size, mtime, rec));
    rewrite = true;
  }
  // Entries of searched files that are gone or changed are dropped (write again then); those of
  // other folders (another program's plug-in path) stay.
  for (auto it = cached.begin(); it != cached.end(); ++it) {
    if (now.contains(it.key())) continue;
    if (searched.count(it.key().toStdString()))
      rewrite = true;
    else
      now.insert(it.key(), it.value());
  }
  if (rewrite && !cacheFile.empty()) {
    QJsonObject root;
    root.insert("format", 1);
    root.insert("iid", INET_PLUGIN_IID);
    root.insert("plugins", now);
    std::error_code ec;
    fs::create_directories(fs::path(cacheFile).parent_path(), ec);
    QSaveFile out(QString::fromStdString(cacheFile));  // written whole or not at all
    if (out.open(QIODevice::WriteOnly)) {
      out.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
      out.commit();
    }
  }
  if (hasRecord([](const PluginRecord& r) { return r.deferred; }) && &registry_ == &BlockRegistry::global())
    g_onDemand.store(this, std::memory_order_release);
}

void PluginManager::loadDeferred() {
  while (true) {
    std::lock_guard lock(mutex_);  // (per plug-in: a demand from another thread gets its turn)
    auto it = std::find_if(records_.begin(), records_.end(), [](const PluginRecord& r) { return r.deferred; });
    if (it == records_.end()) break;
    loadInto(*it);
  }
  if (g_onDemand.load(std::memory_order_acquire) == this) g_onDemand.store(nullptr, std::memory_order_release);
}

bool PluginManager::hasDeferred() const {
  std::lock_guard lock(mutex_);
  return std::any_of(records_.begin(), records_.end(), [](const PluginRecord& r) { return r.deferred; });
}

PluginManager::ListLoadedOnly::ListLoadedOnly() : was_(t_listLoadedOnly) { t_listLoadedOnly = true; }
PluginManager::ListLoadedOnly::~ListLoadedOnly() { t_listLoadedOnly = was_; }

bool PluginManager::provide(int what, std::string_view name) {
  std::lock_guard lock(mutex_);
  for (auto& r : records_) {
    if (!r.deferred) continue;
    bool match = false;
    switch (static_cast<demand::What>(what)) {
      case demand::What::Block: match = contains(r.blocks, name); break;
      case demand::What::Type: match = contains(r.types, name); break;
      case demand::What::Strategy: match = contains(r.strategies, name); break;
      case demand::What::Plugin: match = r.name == name; break;
    }
    if (match) return loadInto(r).loaded;
  }
  // A data type no deferred plug-in is known to bring may still come with one: a library that
  // registers it may be linked by a plug-in loaded first in the process that wrote the cache
  // (its list names it) but not in this one. Load them all, as loadDefault() would have.
  if (static_cast<demand::What>(what) != demand::What::Type || !hasDeferred()) return false;
  loadDeferred();
  return true;
}

struct PluginDemand {
  static bool provide(PluginManager& pm, demand::What what, std::string_view name) {
    return pm.provide(static_cast<int>(what), name);
  }
};

namespace demand {

bool provide(What what, std::string_view name) {
  if (t_quiet) return false;
  PluginManager* pm = g_onDemand.load(std::memory_order_acquire);
  return pm && PluginDemand::provide(*pm, what, name);
}

void provideAll() {
  if (t_quiet || t_listLoadedOnly) return;
  if (PluginManager* pm = g_onDemand.load(std::memory_order_acquire)) pm->loadDeferred();
}

}  // namespace demand

std::vector<PluginRecord> PluginManager::failures() const {
  std::lock_guard lock(mutex_);
  std::vector<PluginRecord> v;
  for (const auto& r : records_)
    if (!r.loaded && !r.deferred) v.push_back(r);
  return v;
}

PluginManager& PluginManager::loadGlobalOnce() {
  static PluginManager pm(BlockRegistry::global());
  static std::once_flag once;
  std::call_once(once, [] { pm.loadDefaultOnDemand(); });
  return pm;
}

}  // namespace inet
