#pragma once
// Camera model files: the cv::FileStorage keys of OpenCV's calibration sample.

#include <string>

#include "logicnet/CameraModel.h"

namespace inet {

/// Reads a camera model from a YAML, XML or JSON file with the keys camera_matrix (3x3),
/// distortion_coefficients (4, 5, 8, 12 or 14 values), image_width, image_height and, when
/// present, camera_pose (4x4, camera-to-world). Throws an Error naming the file and what is wrong
/// with it (missing, malformed, a key missing or of the wrong shape, focal lengths not positive).
CameraModel readCameraModel(const std::string& file);

}  // namespace inet
