#pragma once
#include "logicnet/Block.h"

namespace inet::shape {

/// Shape/BoundingRects: cv::boundingRect of each contour.
class BoundingRects : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kRects{0, "rects"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MinAreaRects: cv::minAreaRect of each contour.
class MinAreaRects : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kRects{0, "rects"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/Moments: cv::moments of each contour: area, centroid, Hu invariants.
class Moments : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kM00{0, "m00"}, kCentroids{1, "centroids"}, kHu{2, "hu"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MinEnclosingCircle: cv::minEnclosingCircle of each contour.
class MinEnclosingCircle : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kCircles{0, "circles"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/FitEllipse: cv::fitEllipse (or its AMS and direct variants) of each contour of 5 points or more.
class FitEllipse : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kEllipses{0, "ellipses"}, kIndices{1, "indices"}, kSkipped{2, "skipped"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MatchShapes: cv::matchShapes between the largest contours of two lists.
class MatchShapes : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kDistance{0, "distance"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/ContourAreas: cv::contourArea of each contour.
class ContourAreas : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kAreas{0, "areas"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/Perimeters: cv::arcLength of each contour.
class Perimeters : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kLengths{0, "lengths"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::shape
