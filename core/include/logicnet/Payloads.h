#pragma once
// Payload types of the light built-in data types. Pose and CameraModel (Eigen) and
// PointCloud (PCL) have headers of their own so that only the blocks using them pay for them.

#include <vector>

namespace inet {

/// A 1-D histogram over [low, high) with bins.size() equal bins.
struct Histogram {
  std::vector<double> bins;
  double low = 0.0;
  double high = 256.0;
};

}  // namespace inet
