#pragma once
// Lists: a value that holds values of one element type, for blocks that map over lists
// (Net/ForEach), list files (IO/ListFiles), or take any number of views at once.
//
// Every registered type T has a list type "T[]" (TypeRegistry::find synthesises it on first
// use): "image[]", "string[]", "points2d[]", "image[][]". Its payload is a ValueList. A type of
// its own may also be a list of another type (numbers is a list of double, rects of rect,
// clouds of pointcloud): registerListType() says so, and a "T[]" input then accepts it too.
// Read list inputs with elementsOf(), which takes both.
//
//   ctx.setOutput(kFiles, makeList(type::String, std::move(values)));
//   for (const Value& v : elementsOf(ctx.value(kViews))) use(v.get<cv::Mat>());

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Value.h"

namespace inet {

/// The payload of a "T[]" value: its elements, each a value of type T (or one T accepts).
struct ValueList {
  std::vector<Value> items;
};

/// "T[]", the id of the list type of `element`.
std::string listTypeOf(std::string_view element);
/// The element type of a list type: T for "T[]", the registered element of a type that is a
/// list (registerListType), "" for a type that is not a list.
std::string elementTypeOf(std::string_view type);

/// Declares that values of type `type` are lists of `element`; `elements` splits a value of
/// `type` into its elements. Call it where the type is registered.
void registerListType(std::string_view type, std::string_view element,
                      std::function<std::vector<Value>(const Value&)> elements);

/// The elements of a list value: a ValueList's items, or what the registered split gives for
/// a list type of its own. Throws inet::Error when `v` is not a list.
std::vector<Value> elementsOf(const Value& v);

/// A value of type "T[]" holding `items` (T = `element`).
Value makeList(std::string_view element, std::vector<Value> items);

}  // namespace inet
