#pragma once
// Shared by the calibration blocks: board geometry, parameter documentation, conversions
// between OpenCV's rvec/tvec and inet::Pose.

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Param.h"
#include "logicnet/Pose.h"

namespace inet::calib {

/// The calibration patterns, in the order of the 'pattern' parameter's choices.
enum class Pattern { Chessboard = 0, SymmetricCircles = 1, AsymmetricCircles = 2 };

inline ParamSpec patternParam() {
  return ParamSpec::choice("pattern", {"chessboard", "symmetric-circles", "asymmetric-circles"}, "chessboard")
      .withDoc("The board the points come from; it fixes where each point lies on the board")
      .withChoiceDocs({"Chessboard: the inner corners, 'square-size' apart",
                       "Symmetric circle grid: circle centres, 'square-size' apart in rows and columns",
                       "Asymmetric circle grid: every other row shifted by half a step; 'square-size' is "
                       "the distance between neighbouring centres of one row divided by two, as in OpenCV's sample"});
}
inline ParamSpec columnsParam(std::int64_t def = 9) {
  return ParamSpec::integer("columns", def, 2, 100)
      .withDoc("Points per board row: inner corners of a chessboard (squares - 1), or circles per row; 2 to 100");
}
inline ParamSpec rowsParam(std::int64_t def = 6) {
  return ParamSpec::integer("rows", def, 2, 100)
      .withDoc("Points per board column: inner corners of a chessboard (squares - 1), or circles per column; 2 to 100");
}
inline ParamSpec squareParam() {
  return ParamSpec::real("square-size", 25.0, 0.001, 10000.0, 1.0)
      .withDoc("Side of one chessboard square (or the circle spacing) in millimetres, 0.001 to 10000; "
               "translations come out in the same unit");
}

/// The board's points in its own frame (z = 0), in the order the detectors report them.
inline std::vector<cv::Point3f> boardPoints(Pattern p, int columns, int rows, double square) {
  std::vector<cv::Point3f> pts;
  pts.reserve(static_cast<std::size_t>(columns * rows));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      double x = p == Pattern::AsymmetricCircles ? (2 * j + i % 2) * square : j * square;
      pts.emplace_back(static_cast<float>(x), static_cast<float>(i * square), 0.f);
    }
  return pts;
}

inline Pattern patternOf(const Block& b) { return static_cast<Pattern>(b.param<int>("pattern")); }
inline std::vector<cv::Point3f> boardPointsOf(const Block& b) {
  return boardPoints(patternOf(b), b.param<int>("columns"), b.param<int>("rows"), b.param<double>("square-size"));
}

/// rvec/tvec (board-to-camera, as solvePnP and calibrateCamera give them) as a Pose.
inline Pose poseFrom(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  R.convertTo(R, CV_64F);
  cv::Mat t;
  tvec.convertTo(t, CV_64F);
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.matrix()(r, c) = R.at<double>(r, c);
    p.matrix()(r, 3) = t.at<double>(r);
  }
  return p;
}
/// A 3x3 rotation and a 3x1 translation (CV_64F) as a Pose.
inline Pose poseFromRt(const cv::Mat& R, const cv::Mat& t) {
  cv::Mat rvec;
  cv::Rodrigues(R, rvec);
  return poseFrom(rvec, t);
}
inline cv::Mat rotationOf(const Pose& p) {
  cv::Mat R(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = p.matrix()(r, c);
  return R;
}
inline cv::Mat translationOf(const Pose& p) {
  cv::Mat t(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) t.at<double>(r) = p.matrix()(r, 3);
  return t;
}

/// Throws unless the camera model can be used for projecting.
inline void requireCamera(const CameraModel& cam, const std::string& port) {
  if (cam.K(0, 0) <= 0 || cam.K(1, 1) <= 0)
    throw Error("input '" + port + "' is not a calibrated camera: its focal lengths must be positive");
  if (!cam.distortion.empty() && cam.distortion.total() != 4 && cam.distortion.total() != 5 &&
      cam.distortion.total() != 8 && cam.distortion.total() != 12 && cam.distortion.total() != 14)
    throw Error("input '" + port + "' has " + std::to_string(cam.distortion.total()) +
                " distortion coefficients; OpenCV takes 4, 5, 8, 12 or 14");
}
inline cv::Mat distortionOf(const CameraModel& cam) {
  if (cam.distortion.empty()) return cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat d;
  cam.distortion.reshape(1, 1).convertTo(d, CV_64F);
  return d;
}

}  // namespace inet::calib
