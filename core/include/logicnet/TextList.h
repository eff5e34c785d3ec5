#pragma once
// Lists written in a text parameter: "shoulder_pan, elbow; wrist_1", "/camera/image, /joints".

#include <string>
#include <string_view>
#include <vector>

namespace inet {

/// `s` without leading and trailing blanks (spaces, tabs, carriage returns, newlines).
inline std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1));
}

/// The items of `text` between any of the `separators`, trimmed; empty items are dropped.
inline std::vector<std::string> splitItems(std::string_view text, std::string_view separators = ",;\n") {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    std::size_t to = text.find_first_of(separators, from);
    if (to == std::string_view::npos) to = text.size();
    std::string item = trimmed(text.substr(from, to - from));
    if (!item.empty()) out.push_back(std::move(item));
    from = to + 1;
  }
  return out;
}

}  // namespace inet
