// A value that came over from an engine, made into a value this program can show.
#include <cmath>
#include <mutex>
#include <set>

#include "logicnet/RemoteClient.h"
#include "logicnet/Types.h"

namespace inet::remote {

namespace {

// The payload of view `kind` as a value of type `typeId`, when that type shows its values as
// they are in that kind (no conversion): the value itself.
Value asItself(const TypeInfo& info, const std::string& kind, const Value& payload) {
  bool itself = false;
  for (const ValueView& v : info.views) itself = itself || (v.kind == kind && !v.convert);
  if (!itself) return {};
  const char* id = TypeRegistry::intern(info.id);
  if (kind == viewkind::Scalar) {  // numbers come as doubles: back to the type's own
    double d = 0;
    if (!payload.toDouble(d)) return {};
    if (info.id == type::Int) return Value::make<std::int64_t>(id, static_cast<std::int64_t>(std::llround(d)));
    if (info.id == type::Bool) return Value::make<bool>(id, d != 0);
    if (info.id == type::Double) return Value::make<double>(id, d);
    return {};
  }
  return payload.withType(id);
}

// The data type of RemoteViews values of `type` with these view kinds, registered once.
const char* remoteType(const std::string& type, const std::vector<std::string>& kinds) {
  std::string id = "remote:" + type + ":";
  for (std::size_t i = 0; i < kinds.size(); ++i) id += (i ? "," : "") + kinds[i];
  static std::mutex m;
  static std::set<std::string> made;
  std::lock_guard lock(m);
  if (made.insert(id).second) {
    const TypeInfo known = TypeRegistry::instance().info(type);
    TypeInfo t{id, known.name.empty() ? type : known.name, known.color.empty() ? "#9e9e9e" : known.color,
               "a " + type + " value computed by a remote engine, as the views it sent", {}};
    t.describe = [](const Value& v) { return v.get<RemoteViews>().description; };
    for (const std::string& kind : kinds)
      t.views.push_back({kind, [kind](const Value& v) {
                           for (const auto& [k, payload] : v.get<RemoteViews>().views)
                             if (k == kind) return payload;
                           return Value();
                         }});
    TypeRegistry::instance().add(std::move(t));
  }
  return TypeRegistry::intern(id);
}

}  // namespace

std::string engineType(const Value& v) {
  if (v.is<RemoteViews>()) return v.get<RemoteViews>().type;
  return v.empty() ? std::string() : std::string(v.type());
}

Value RemoteValue::toValue() const {
  if (empty) return {};
  if (auto info = TypeRegistry::instance().find(type))
    for (const auto& [kind, payload] : views) {
      Value v = asItself(*info, kind, payload);
      if (!v.empty()) {
        v.setStamp(stamp);
        return v;
      }
    }
  std::vector<std::string> kinds;
  for (const auto& [kind, payload] : views) kinds.push_back(kind);
  Value v = Value::make<RemoteViews>(remoteType(type, kinds), RemoteViews{type, description, views});
  v.setStamp(stamp);
  return v;
}

}  // namespace inet::remote
