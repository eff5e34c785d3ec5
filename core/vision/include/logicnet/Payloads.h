#pragma once
// Payload types of the light built-in data types. Pose and CameraModel (Eigen) and
// PointCloud (PCL) have headers of their own so that only the blocks using them pay for them.

#include <opencv2/core/types.hpp>
#include <vector>

#include "logicnet/VisionTypes.h"

namespace inet {

using Points2D = std::vector<cv::Point2f>;          ///< type::Points2D
using KeyPoints = std::vector<cv::KeyPoint>;        ///< type::KeyPoints
using Matches = std::vector<cv::DMatch>;            ///< type::Matches
using Contours = std::vector<std::vector<cv::Point>>;  ///< type::Contours
using Rects = std::vector<cv::Rect>;                ///< type::Rects
using RotatedRects = std::vector<cv::RotatedRect>;  ///< type::RotatedRects
using Segments = std::vector<cv::Vec4f>;            ///< type::Segments
using Circles = std::vector<cv::Vec3f>;             ///< type::Circles
using Numbers = std::vector<double>;                ///< type::Numbers

/// Shapes drawn over an image: the payload of viewkind::Shapes, which points, keypoints, contours,
/// rectangles, circles and segments convert to (a type of a plug-in can too).
struct Overlay {
  std::vector<cv::Point2f> markers;  ///< crosses
  std::vector<cv::Vec3f> circles;    ///< x y radius
  std::vector<cv::Vec4f> lines;      ///< x1 y1 x2 y2
  std::vector<cv::Rect> rects;
  Contours polygons;                 ///< closed outlines
  std::size_t count = 0;             ///< how many shapes of the source value these are
};

/// A 1-D histogram over [low, high) with bins.size() equal bins.
struct Histogram {
  std::vector<double> bins;
  double low = 0.0;
  double high = 256.0;
};

}  // namespace inet
