#pragma once
// Shared by the plug-in's .cpp files (and its tests): the payloads added by the plug-in and
// the input checks for clouds. Includes PCL: never include it from a widely used header.

#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/CloudFiles.h"
#include "logicnet/PointCloud.h"

namespace inet::pointcloud {

// type::Clouds and Clouds, the list of clouds of a segmentation, are in logicnet/PointCloud.h.

/// The cloud at input `i`; throws an Error naming the port when it is missing, empty, or
/// holds no point with finite coordinates.
const PointCloud& requireCloud(const ProcessContext& ctx, int i);
/// requireCloud(), then the cloud as PCL wants it (a shared pointer): the input itself, not
/// copied, when it is dense (PCL's flag for "no NaN point") or all its points are finite; otherwise a copy without the NaN points (PCL's
/// search structures need finite points).
PointCloud::ConstPtr finiteInput(const ProcessContext& ctx, int i);
/// A non-owning shared pointer to `c`, for PCL calls that take one; `c` must outlive it.
inline PointCloud::ConstPtr borrow(const PointCloud& c) { return PointCloud::ConstPtr(&c, [](const PointCloud*) {}); }

}  // namespace inet::pointcloud
