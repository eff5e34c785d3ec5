#pragma once
#include <Eigen/Geometry>

#include "logicnet/VisionTypes.h"

namespace inet {
/// A rigid transform, the payload of type::Pose.
using Pose = Eigen::Isometry3d;
}  // namespace inet
