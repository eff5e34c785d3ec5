#include "logicnet/Lists.h"

#include <cstdio>
#include <mutex>

#include "logicnet/Error.h"
#include "logicnet/Types.h"

namespace inet {

namespace {

constexpr std::string_view kSuffix = "[]";

struct ListFacet {
  std::string type, element;
  std::function<std::vector<Value>(const Value&)> elements;
};

std::mutex& facetMutex() {
  static std::mutex m;
  return m;
}
std::vector<ListFacet>& facets() {
  static std::vector<ListFacet> f;
  return f;
}

bool isGenericList(std::string_view id) { return id.size() > kSuffix.size() && id.ends_with(kSuffix); }

std::string linesOf(const Value& v) {
  std::string text;
  const auto& items = v.get<ValueList>().items;
  constexpr std::size_t kMax = 1000;
  for (std::size_t i = 0; i < items.size() && i < kMax; ++i)
    text += std::to_string(i) + ": " + items[i].describe() + "\n";
  if (items.size() > kMax) text += "... " + std::to_string(items.size() - kMax) + " more\n";
  return text;
}

}  // namespace

std::string listTypeOf(std::string_view element) { return std::string(element) + std::string(kSuffix); }

std::string elementTypeOf(std::string_view type) {
  if (isGenericList(type)) return std::string(type.substr(0, type.size() - kSuffix.size()));
  std::lock_guard lock(facetMutex());
  for (const auto& f : facets())
    if (f.type == type) return f.element;
  return {};
}

void registerListType(std::string_view type, std::string_view element,
                      std::function<std::vector<Value>(const Value&)> elements) {
  std::lock_guard lock(facetMutex());
  for (auto& f : facets())
    if (f.type == type) {
      f.element = std::string(element);
      f.elements = std::move(elements);
      return;
    }
  facets().push_back({std::string(type), std::string(element), std::move(elements)});
}

std::vector<Value> elementsOf(const Value& v) {
  if (v.is<ValueList>()) return v.get<ValueList>().items;
  std::function<std::vector<Value>(const Value&)> split;
  {
    std::lock_guard lock(facetMutex());
    for (const auto& f : facets())
      if (f.type == v.type()) split = f.elements;
  }
  if (!split) throw Error(std::string("a value of type '") + v.type() + "' is not a list");
  return split(v);
}

Value makeList(std::string_view element, std::vector<Value> items) {
  return Value::make<ValueList>(TypeRegistry::intern(listTypeOf(element)), ValueList{std::move(items)});
}

namespace detail {

// The info of "T[]", made by TypeRegistry::find() on the first lookup of a list type.
TypeInfo listTypeInfo(const TypeInfo& element) {
  TypeInfo t;
  t.id = listTypeOf(element.id);
  t.name = "List of " + element.name;
  t.color = element.color;
  t.description = "a list of values of type " + element.id + " (" + element.description + ")";
  const std::string elementId = element.id;
  t.describe = [elementId](const Value& v) {
    const auto& items = v.get<ValueList>().items;
    if (items.empty()) return "empty list of " + elementId;
    return std::to_string(items.size()) + " x " + elementId + " (first: " + items.front().describe() + ")";
  };
  t.formats = {{{"*"},
                "text, one line per element",
                [](const Value& v, const std::string& path, std::string&) -> std::string {
                  std::FILE* f = std::fopen(path.c_str(), "w");
                  if (!f) return "cannot open for writing";
                  const std::string text = linesOf(v);
                  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
                  return std::fclose(f) == 0 && ok ? "" : "cannot write";
                }}};
  t.views = {{viewkind::Text, [](const Value& v) { return Value::make<std::string>(type::String, linesOf(v)); }}};
  return t;
}

}  // namespace detail

}  // namespace inet
