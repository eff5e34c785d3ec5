#pragma once
#include "logicnet/Block.h"

namespace inet::shape {

/// Contours/FindContours: cv::findContours.
class FindContours : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/FilterContours: keeps the contours whose area, perimeter and box aspect lie in ranges.
class FilterContours : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/CountContours: the number of contours.
class CountContours : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/ConvexHull: cv::convexHull of each contour.
class ConvexHull : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/ApproxPoly: cv::approxPolyDP of each contour.
class ApproxPoly : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Contours/LargestContours: the k contours of largest area, largest first.
class LargestContours : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::shape
