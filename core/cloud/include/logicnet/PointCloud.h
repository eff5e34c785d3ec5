#pragma once
// The point cloud payload. Include only where clouds are used: PCL headers are heavy.
#include <cmath>
#include <cstdint>
#include <memory>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <vector>

#include "logicnet/CloudTypes.h"

namespace inet {
/// The payload of type::PointCloud: coloured 3-D points (the paper's 6-D vectors).
using PointCloud = pcl::PointCloud<pcl::PointXYZRGB>;

namespace type {
inline constexpr const char* Clouds = "clouds";  ///< inet::Clouds
}  // namespace type

/// The payload of type::Clouds: a list of point clouds (the clusters of a segmentation).
using Clouds = std::vector<PointCloud>;

/// True when every point of the cloud has finite coordinates.
inline bool allFinite(const PointCloud& in) {
  for (const auto& p : in.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

/// A copy of `in` without the points that have a NaN or infinite coordinate (unorganized, dense).
inline PointCloud::Ptr finiteCopy(const PointCloud& in) {
  auto out = std::make_shared<PointCloud>();
  out->reserve(in.size());
  for (const auto& p : in.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) out->push_back(p);
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}
}  // namespace inet
