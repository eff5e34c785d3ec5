#include "CloudText.h"

#include <cctype>
#include <charconv>

namespace inet::cloud {

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    i = line.find_first_not_of(" \t\r", i);
    if (i == std::string::npos) break;
    std::size_t end = line.find_first_of(" \t\r", i);
    if (end == std::string::npos) end = line.size();
    words.push_back(line.substr(i, end - i));
    i = end;
  }
  return words;
}

bool isNumber(std::string_view s) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (p == e && (ec == std::errc() || ec == std::errc::result_out_of_range)) return true;
  std::string l;
  for (const char* c = b; c != e; ++c) l += static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
  if (!l.empty() && l[0] == '-') l.erase(0, 1);
  return l == "nan" || l == "inf" || l == "infinity";
}

bool parseCount(const std::string& s, std::uint64_t max, std::uint64_t& v) {
  if (s.empty() || s.size() > 20) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && v <= max;
}

std::string lowerExtension(const std::string& path) {
  auto dot = path.find_last_of('.');
  auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot);
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace inet::cloud
