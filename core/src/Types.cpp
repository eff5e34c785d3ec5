#include "Demand.h"
#include "logicnet/Types.h"

#include <algorithm>
#include <cstdio>
#include <cctype>
#include <deque>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "logicnet/Lists.h"
#include "logicnet/Param.h"

namespace inet {

namespace detail {
TypeInfo listTypeInfo(const TypeInfo& element);  // Lists.cpp
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Numbers, bools and strings go to any file as one line of text.
std::string writeText(const Value& v, const std::string& path, std::string&) {
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  o << (v.is<std::string>() ? v.get<std::string>() : v.describe()) << '\n';
  return o ? "" : "cannot write";
}

std::string writeNumbersCsv(const Value& v, const std::string& path, std::string&) {
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  o.precision(17);
  o << "index,value\n";
  const auto& n = v.get<std::vector<double>>();
  for (std::size_t i = 0; i < n.size(); ++i) o << i << ',' << n[i] << '\n';
  return o ? "" : "cannot write";
}

std::string writeTableCsv(const Value& v, const std::string& path, std::string&) {
  const Table& t = v.get<Table>();
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  o.precision(17);
  std::size_t cols = t.columns.size();
  for (const auto& r : t.rows) cols = std::max(cols, r.size());
  for (std::size_t c = 0; c < cols; ++c) o << (c ? "," : "") << (c < t.columns.size() ? t.columns[c] : std::to_string(c));
  o << '\n';
  for (const auto& r : t.rows) {
    for (std::size_t c = 0; c < cols; ++c) {
      if (c) o << ',';
      if (c < r.size()) o << r[c];
    }
    o << '\n';
  }
  return o ? "" : "cannot write";
}

Value numbersAsTable(const Value& v) {
  const auto& n = v.get<std::vector<double>>();
  Table t;
  t.columns = {"value"};
  for (double x : n) t.rows.push_back({x});
  return Value::make<Table>(type::Table, std::move(t));
}

const std::vector<ValueView>& viewsOf(const std::shared_ptr<const TypeInfo>& t) {
  static const std::vector<ValueView> none;
  return t ? t->views : none;
}

// The type's own info, or that of the type it is like when `has` says it brings none itself.
template <class Has>
std::shared_ptr<const TypeInfo> resolve(std::string_view id, Has has) {
  auto t = TypeRegistry::instance().find(id);
  for (int depth = 0; t && !has(*t) && !t->like.empty() && depth < 8; ++depth) t = TypeRegistry::instance().find(t->like);
  return t;
}

}  // namespace

TypeRegistry& TypeRegistry::instance() {
  static TypeRegistry r;
  return r;
}

TypeRegistry::TypeRegistry() {
  // The engine's own types. The image-processing vocabulary (images, matrices, points, shapes,
  // histograms, cameras, poses) registers itself from its own source files; point clouds and
  // robots come with the libraries and plug-ins that define them.
  auto text = [](const char* what) { return FileFormat{{"*"}, what, writeText}; };
  auto scalar = std::vector<ValueView>{{viewkind::Scalar, {}}};
  std::vector<TypeInfo> core = {
      {type::Any, "Any", "#9e9e9e", "any value; the block checks the type when it reads it", {}},
      {type::Int, "Integer", "#43a047", "64-bit integer", {type::Bool},
       [](const Value& v) { return std::to_string(v.get<std::int64_t>()); }, {text("the number as text")}, scalar},
      {type::Double, "Double", "#7cb342", "double-precision number", {type::Int, type::Bool},
       [](const Value& v) { return formatParam(ParamValue{v.get<double>()}); }, {text("the number as text")}, scalar},
      {type::Bool, "Boolean", "#c0ca33", "true or false", {},
       [](const Value& v) { return std::string(v.get<bool>() ? "true" : "false"); }, {text("true or false as text")}, scalar},
      {type::String, "String", "#8d6e63", "text", {}, [](const Value& v) { return v.get<std::string>(); },
       {text("the text")}, {{viewkind::Text, {}}}},
      {type::Numbers, "Numbers", "#9ccc65", "a list of numbers", {},
       [](const Value& v) {
         const auto& n = v.get<std::vector<double>>();
         std::string s = std::to_string(n.size()) + " numbers";
         if (n.size() > 8) return s + " (first " + formatParam(ParamValue{n.front()}) + ")";
         // A short list (a position, a pose's values, joint values) in full, 6 significant digits.
         for (std::size_t k = 0; k < n.size(); ++k) {
           char buf[32];
           std::snprintf(buf, sizeof buf, "%.6g", n[k] + 0.0);  // + 0.0: no "-0"
           s += (k ? " " : ": ") + std::string(buf);
         }
         return s;
       },
       {{{".csv"}, "CSV, one number per row", writeNumbersCsv}},
       {{viewkind::Plot, {}},
        {viewkind::Plane, [](const Value& v) { return v.get<std::vector<double>>().size() == 4 ? v : Value(); }},
        {viewkind::Table, numbersAsTable}}},
      {type::Table, "Table", "#6d4c41", "named columns of numbers (a feedback history, a list of measurements)", {},
       [](const Value& v) {
         const Table& t = v.get<Table>();
         const std::size_t rows = t.totalRows ? t.totalRows : t.rows.size();
         std::size_t cols = t.columns.size();
         for (const auto& r : t.rows) cols = std::max(cols, r.size());
         return "table of " + std::to_string(rows) + (rows == 1 ? " row" : " rows") + " x " + std::to_string(cols) +
                (cols == 1 ? " column" : " columns");
       },
       {{{".csv"}, "CSV with a header row", writeTableCsv}},
       {{viewkind::Table, {}}}},
  };
  for (auto& t : core) types_.push_back(std::make_shared<const TypeInfo>(std::move(t)));
  registerListType(type::Numbers, type::Double, [](const Value& v) {
    std::vector<Value> items;
    for (double x : v.get<std::vector<double>>()) items.push_back(Value::make<double>(type::Double, x));
    return items;
  });
}

bool TypeRegistry::add(TypeInfo info) {
  if (info.id.empty()) return false;
  std::lock_guard lock(mutex_);
  for (const auto& [id, more] : extensions_) {
    if (id != info.id) continue;
    info.formats.insert(info.formats.end(), more.first.begin(), more.first.end());
    info.views.insert(info.views.end(), more.second.begin(), more.second.end());
  }
  auto entry = std::make_shared<const TypeInfo>(std::move(info));
  auto it = std::find_if(types_.begin(), types_.end(), [&](const auto& t) { return t->id == entry->id; });
  if (it != types_.end())
    *it = std::move(entry);
  else
    types_.push_back(std::move(entry));
  return true;
}

bool TypeRegistry::extend(std::string_view id, std::vector<FileFormat> formats, std::vector<ValueView> views) {
  if (id.empty()) return false;
  std::lock_guard lock(mutex_);
  extensions_.push_back({std::string(id), {formats, views}});
  auto it = std::find_if(types_.begin(), types_.end(), [&](const auto& t) { return t->id == id; });
  TypeInfo info;
  if (it != types_.end()) {
    info = **it;
  } else {
    info.id = info.name = std::string(id);
    info.color = "#616161";
  }
  info.formats.insert(info.formats.end(), formats.begin(), formats.end());
  info.views.insert(info.views.end(), views.begin(), views.end());
  auto entry = std::make_shared<const TypeInfo>(std::move(info));
  if (it != types_.end())
    *it = std::move(entry);
  else
    types_.push_back(std::move(entry));
  return true;
}

bool TypeRegistry::contains(std::string_view id) const { return find(id) != nullptr; }

std::shared_ptr<const TypeInfo> TypeRegistry::find(std::string_view id) const {
  auto look = [&]() -> std::shared_ptr<const TypeInfo> {
    std::lock_guard lock(mutex_);
    for (const auto& t : types_)
      if (t->id == id) return t;
    return nullptr;
  };
  if (auto t = look()) return t;
  // "T[]": the list type of a known T, made on its first lookup (T itself may come on demand).
  if (id.size() > 2 && id.ends_with("[]")) {
    auto element = find(id.substr(0, id.size() - 2));
    if (!element) return nullptr;
    instance().add(detail::listTypeInfo(*element));  // (the one registry: find() is const to its callers only)
    return look();
  }
  if (demand::provide(demand::What::Type, id)) return look();  // a deferred plug-in's type
  return nullptr;
}

TypeInfo TypeRegistry::info(std::string_view id) const {
  if (auto t = find(id)) return *t;
  TypeInfo unknown;
  unknown.id = std::string(id);
  unknown.name = std::string(id);
  unknown.color = "#616161";
  return unknown;
}

std::vector<TypeInfo> TypeRegistry::all() const {
  demand::provideAll();
  std::lock_guard lock(mutex_);
  std::vector<TypeInfo> out;
  out.reserve(types_.size());
  for (const auto& t : types_) out.push_back(*t);
  return out;
}

bool TypeRegistry::accepts(std::string_view to, std::string_view from) const {
  if (to == from || to == type::Any || from == type::Any) return true;
  if (to.size() > 2 && to.ends_with("[]")) {
    // A list takes lists of what its element takes, and types that are lists of such elements
    // (numbers into double[]); elementsOf() reads both.
    const std::string element = elementTypeOf(from);
    return !element.empty() && accepts(to.substr(0, to.size() - 2), element);
  }
  auto t = find(to);
  return t && std::find(t->accepts.begin(), t->accepts.end(), from) != t->accepts.end();
}

const char* TypeRegistry::intern(std::string_view id) {
  static std::mutex m;
  static std::unordered_set<std::string> pool;
  std::lock_guard lock(m);
  return pool.emplace(id).first->c_str();  // node-based: c_str() stays valid
}

// ---- what a value can do, through its type ----

std::string Stamp::text() const {
  if (!valid()) return {};
  // Whole seconds and nanoseconds apart, so that epoch times keep every digit.
  const unsigned long long mag =
      ns < 0 ? static_cast<unsigned long long>(-(ns + 1)) + 1 : static_cast<unsigned long long>(ns);
  char buf[64];
  std::snprintf(buf, sizeof buf, "t=%s%llu.%09llu s #%llu", ns < 0 ? "-" : "", mag / 1000000000ULL,
                mag % 1000000000ULL, static_cast<unsigned long long>(seq));
  return buf;
}

std::string Value::describe() const {
  if (empty()) return "(empty)";
  auto t = resolve(type(), [](const TypeInfo& i) { return static_cast<bool>(i.describe); });
  if (t && t->describe) {
    try {
      return t->describe(*this);
    } catch (const std::exception&) {
      // A payload that is not what its type says (a plug-in's mistake): say what is known.
    }
  }
  return std::string(type()) + " value";
}

std::vector<std::string> viewKinds(const Value& v) {
  std::vector<std::string> kinds;
  if (v.empty()) return kinds;
  auto t = resolve(v.type(), [](const TypeInfo& i) { return !i.views.empty(); });
  for (const auto& view : viewsOf(t)) kinds.push_back(view.kind);
  return kinds;
}

Value viewAs(const Value& v, std::string_view kind) {
  if (v.empty()) return {};
  auto t = resolve(v.type(), [](const TypeInfo& i) { return !i.views.empty(); });
  for (const auto& view : viewsOf(t)) {
    if (view.kind != kind) continue;
    if (!view.convert) return v;
    try {
      return view.convert(v);
    } catch (const std::exception&) {
      return {};
    }
  }
  return {};
}

std::pair<std::string, Value> firstView(const Value& v, const std::vector<std::string_view>& kinds) {
  if (v.empty()) return {};
  auto t = resolve(v.type(), [](const TypeInfo& i) { return !i.views.empty(); });
  for (const auto& view : viewsOf(t)) {
    if (std::find(kinds.begin(), kinds.end(), view.kind) == kinds.end()) continue;
    Value shown = v;
    if (view.convert) {
      try {
        shown = view.convert(v);
      } catch (const std::exception&) {
        shown = Value();
      }
    }
    if (!shown.empty()) return {view.kind, std::move(shown)};
  }
  return {};
}

std::vector<FileFormat> fileFormats(std::string_view type) {
  demand::provideAll();  // a plug-in not loaded yet may add formats to the type
  auto t = resolve(type, [](const TypeInfo& i) { return !i.formats.empty(); });
  return t ? t->formats : std::vector<FileFormat>{};
}

std::string writeValue(const Value& v, const std::string& path, std::string& warning) {
  if (v.empty()) return "the port has no value (the block did not run or failed)";
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  auto withFormats = [&] { return resolve(v.type(), [](const TypeInfo& i) { return !i.formats.empty(); }); };
  // The first format of `t` that takes extension `x`.
  auto formatFor = [](const TypeInfo& t, const std::string& x) -> const FileFormat* {
    for (const FileFormat& f : t.formats)
      if (std::find(f.extensions.begin(), f.extensions.end(), x) != f.extensions.end()) return &f;
    return nullptr;
  };
  // The format that names the extension, else one that takes any. A plug-in not loaded yet may
  // add the format that names it: load them before settling for less.
  auto t = withFormats();
  if (!t || !formatFor(*t, ext)) {
    demand::provideAll();
    t = withFormats();
  }
  if (!t || t->formats.empty()) return std::string("values of type '") + v.type() + "' cannot be saved to a file";
  const FileFormat* chosen = formatFor(*t, ext);
  if (!chosen) chosen = formatFor(*t, "*");
  if (chosen) {
    // Written beside the file under another name (with its extension, which the format may go
    // by), then renamed over it: a full disk, a limit or a kill while writing leaves the file
    // as it was, never half-written.
    const std::filesystem::path target(path);
    std::filesystem::path tmp = target.parent_path() / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                                                        target.extension().string());
    std::string error;
    try {
      error = chosen->write(v, tmp.string(), warning);
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::error_code ec;
    if (error.empty() && !std::filesystem::exists(tmp, ec)) error = "nothing was written";
    if (error.empty()) {
      std::filesystem::rename(tmp, target, ec);
      if (ec) error = "cannot replace it: " + ec.message();
    }
    if (!error.empty()) std::filesystem::remove(tmp, ec);
    // (A format's message names the file it wrote: the one asked for, not the temporary one.)
    for (std::size_t at; (at = error.find(tmp.string())) != std::string::npos;) error.replace(at, tmp.string().size(), path);
    return error;
  }
  std::string name = lower(t->name), list;
  for (const FileFormat& f : t->formats) {
    std::string exts;
    for (const std::string& e : f.extensions) exts += (exts.empty() ? "" : " ") + e;
    list += (list.empty() ? "" : ", ") + exts + (f.name.empty() ? "" : " (" + f.name + ")");
  }
  const bool vowel = !name.empty() && std::string("aeiou").find(name[0]) != std::string::npos;
  return std::string("cannot tell ") + (vowel ? "an " : "a ") + name + " format from '" + ext + "': use " + list;
}

}  // namespace inet
