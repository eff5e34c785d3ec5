#pragma once
// Shared by the plug-in's .cpp files (and its tests): the payloads added by the plug-in and
// the input checks for clouds. Includes PCL: never include it from a widely used header.

#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/PointCloud.h"

namespace inet::pointcloud {

/// Type ids registered by the plug-in.
namespace type {
inline constexpr const char* Clouds = "clouds";  ///< inet::pointcloud::Clouds
}  // namespace type

/// The payload of type "clouds": a list of point clouds (the clusters of a segmentation).
using Clouds = std::vector<PointCloud>;

/// The cloud at input `i`; throws an Error naming the port when it is missing, empty, or
/// holds no point with finite coordinates.
const PointCloud& requireCloud(const ProcessContext& ctx, int i);
/// requireCloud(), then the cloud as PCL wants it (a shared pointer): the input itself, not
/// copied, when it is dense (PCL's flag for "no NaN point") or all its points are finite; otherwise a copy without the NaN points (PCL's
/// search structures need finite points).
PointCloud::ConstPtr finiteInput(const ProcessContext& ctx, int i);
/// A non-owning shared pointer to `c`, for PCL calls that take one; `c` must outlive it.
inline PointCloud::ConstPtr borrow(const PointCloud& c) { return PointCloud::ConstPtr(&c, [](const PointCloud*) {}); }
/// A copy of `in` without the points that have a NaN or infinite coordinate.
PointCloud::Ptr finiteCopy(const PointCloud& in);
/// True when every point of the cloud has finite coordinates.
bool allFinite(const PointCloud& in);

/// Reads a PCD (ascii or binary) or PLY (ascii or binary_little_endian) file, chosen by the
/// extension. Throws Error naming the file and the line or field that is wrong.
PointCloud readCloudFile(const std::string& path);
/// Writes a PCD or PLY file, chosen by the extension; `binary` selects binary data (PCD
/// "binary", PLY "binary_little_endian") over ascii. Throws Error naming the file.
void writeCloudFile(const PointCloud& cloud, const std::string& path, bool binary);

}  // namespace inet::pointcloud
