#pragma once
// Point cloud files: PCD and PLY, read and written by the project's own code (PCL's io module
// would bring VTK into every process). Part of the LogicNetPointCloud library.

#include <string>

#include "logicnet/PointCloud.h"

namespace inet {

/// Reads a PCD (ascii or binary) or PLY (ascii or binary_little_endian) file, chosen by the
/// extension. Throws Error naming the file and the line or field that is wrong.
PointCloud readCloudFile(const std::string& path);
/// Writes a PCD or PLY file, chosen by the extension; `binary` selects binary data (PCD
/// "binary", PLY "binary_little_endian") over ascii. Throws Error naming the file.
void writeCloudFile(const PointCloud& cloud, const std::string& path, bool binary);

}  // namespace inet
