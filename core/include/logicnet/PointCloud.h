#pragma once
// The point cloud payload. Include only where clouds are used: PCL headers are heavy.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace inet {
/// The payload of type::PointCloud: coloured 3-D points (the paper's 6-D vectors).
using PointCloud = pcl::PointCloud<pcl::PointXYZRGB>;
}  // namespace inet
