#pragma once
// The checks a PCD file passes before PCL's reader sees it. PCL trusts the header: it allocates
// POINTS x point size before it looks at the data, reads a field of an unknown type as garbage,
// skips an ascii line with too few values and takes a word that is no number as 0. These
// checks refuse such files with the file name, the line and what is wrong.

#include <cstddef>
#include <string>

namespace inet::cloud {

/// What a checked PCD header announces.
struct PcdHeader {
  std::size_t points = 0;  ///< POINTS (= WIDTH x HEIGHT)
  std::string data;        ///< "ascii", "binary" or "binary_compressed"
};

/// Checks the header of the PCD file `path` (keys, field sizes and types, x y z present,
/// WIDTH x HEIGHT = POINTS), that the data holds the points the header announces (binary:
/// enough bytes; binary_compressed: sizes that agree with the header and with the file;
/// ascii: one line of numbers per point, as many as the fields have). Throws Error naming the
/// file and, for the header and ascii data, the line.
PcdHeader checkPcdFile(const std::string& path);

}  // namespace inet::cloud
