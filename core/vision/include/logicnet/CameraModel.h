#pragma once
#include <opencv2/core.hpp>

#include "logicnet/Pose.h"

#include "logicnet/VisionTypes.h"

namespace inet {
/// A pinhole camera: intrinsics, distortion (OpenCV order) and its pose in the world.
struct CameraModel {
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Mat distortion;          ///< 1xN double: k1 k2 p1 p2 [k3 ...], may be empty
  cv::Size imageSize;
  Pose pose = Pose::Identity();  ///< camera-to-world
};
}  // namespace inet
