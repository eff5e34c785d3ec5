#pragma once
// The checks a PLY file passes before PCL's reader sees it. PCL's parser takes a word that is
// no number as NaN or 0, sizes the cloud from counts in the header before it reads the data,
// and writes colours and vertex lists at offsets it learns from the first vertex. These checks
// refuse what it would misread, with the file name, the line and what is wrong.

#include <string>

namespace inet::cloud {

/// Checks the PLY file `path`: the header (format ascii, binary_little_endian or
/// binary_big_endian; known property types; a vertex element with x y z; uchar colours as
/// red green blue [alpha] in a row), and that the data holds every record the header announces
/// (ascii: one line of numbers per record; binary: enough bytes, list lengths included).
/// Throws Error naming the file and, for the header and ascii data, the line.
void checkPlyFile(const std::string& path);

}  // namespace inet::cloud
