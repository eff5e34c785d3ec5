#pragma once
// Small text helpers shared by the PCD and PLY file checks.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace inet::cloud {

/// The words of a line, split at spaces, tabs and carriage returns.
std::vector<std::string> splitWords(const std::string& line);
/// True when `s` is a number as the cloud readers take it: decimal or scientific notation,
/// "nan", "inf" in any case and sign.
bool isNumber(std::string_view s);
/// True when `s` is a non-negative decimal integer that fits `max`; the value goes to `v`.
bool parseCount(const std::string& s, std::uint64_t max, std::uint64_t& v);
/// The file's extension in lower case, with its dot (".pcd"), or "" when there is none.
std::string lowerExtension(const std::string& path);

}  // namespace inet::cloud
