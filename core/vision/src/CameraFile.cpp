#include "logicnet/CameraFile.h"

#include <filesystem>

#include "logicnet/Error.h"
#include "logicnet/ReadFile.h"

namespace inet {

namespace {
constexpr std::uint64_t kMaxCameraFileBytes = 16ull << 20;
std::string sizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }
}  // namespace

CameraModel readCameraModel(const std::string& file) {
  // At most 16 MiB, whatever the path is (a camera model is a few hundred bytes).
  const std::string text = readFileLimited(file, kMaxCameraFileBytes, "camera file");
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    throw Error("camera file '" + file + "' is malformed: " + e.err);
  }
  if (!fs.isOpened()) throw Error("camera file '" + file + "' is malformed or unreadable");
  CameraModel cam;
  try {
    cv::Mat K, D, pose;
    fs["camera_matrix"] >> K;
    if (K.rows != 3 || K.cols != 3) throw Error("camera file '" + file + "': 'camera_matrix' is missing or not 3x3");
    K.convertTo(K, CV_64F);
    cam.K = cv::Matx33d(K);
    if (fs["distortion_coefficients"].empty())
      throw Error("camera file '" + file + "': 'distortion_coefficients' is missing");
    fs["distortion_coefficients"] >> D;
    const auto nd = D.total();
    if (nd != 4 && nd != 5 && nd != 8 && nd != 12 && nd != 14)
      throw Error("camera file '" + file + "': 'distortion_coefficients' has " + std::to_string(nd) +
                  " values; OpenCV uses 4, 5, 8, 12 or 14");
    D.reshape(1, 1).convertTo(cam.distortion, CV_64F);
    if (!fs["image_width"].isInt() || !fs["image_height"].isInt())
      throw Error("camera file '" + file + "': 'image_width' and 'image_height' must be integers");
    cam.imageSize = cv::Size(static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"]));
    if (cam.imageSize.width <= 0 || cam.imageSize.height <= 0)
      throw Error("camera file '" + file + "': the image size " + sizeText(cam.imageSize) + " is not positive");
    if (!fs["camera_pose"].empty()) {
      fs["camera_pose"] >> pose;
      if (pose.rows != 4 || pose.cols != 4) throw Error("camera file '" + file + "': 'camera_pose' is not 4x4");
      pose.convertTo(pose, CV_64F);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) cam.pose.matrix()(r, c) = pose.at<double>(r, c);
    }
  } catch (const cv::Exception& e) {
    throw Error("camera file '" + file + "' is malformed: " + e.err);
  }
  if (cam.K(0, 0) <= 0 || cam.K(1, 1) <= 0)
    throw Error("camera file '" + file + "': camera_matrix is not a calibrated camera: its focal lengths must be positive");
  return cam;
}

}  // namespace inet
