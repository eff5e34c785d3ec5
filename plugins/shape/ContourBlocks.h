#pragma once
#include "logicnet/Block.h"

namespace inet::shape {

/// Contours/FindContours: cv::findContours.
class FindContours : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kContours{0, "contours"}, kHierarchy{1, "hierarchy"}, kCount{2, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/FilterContours: keeps the contours whose area, perimeter and box aspect lie in ranges.
class FilterContours : public Block {
  static constexpr In kContoursIn{0, "contours"};
  static constexpr Out kContoursOut{0, "contours"}, kCount{1, "count"}, kIndices{2, "indices"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/CountContours: the number of contours.
class CountContours : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/ConvexHull: cv::convexHull of each contour.
class ConvexHull : public Block {
  static constexpr In kContours{0, "contours"};
  static constexpr Out kHulls{0, "hulls"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/ApproxPoly: cv::approxPolyDP of each contour.
class ApproxPoly : public Block {
  static constexpr In kContoursIn{0, "contours"};
  static constexpr Out kContoursOut{0, "contours"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/LargestContours: the k contours of largest area, largest first.
class LargestContours : public Block {
  static constexpr In kContoursIn{0, "contours"};
  static constexpr Out kContoursOut{0, "contours"}, kIndices{1, "indices"}, kAreas{2, "areas"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::shape
