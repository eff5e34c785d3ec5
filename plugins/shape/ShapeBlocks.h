#pragma once
#include "logicnet/Block.h"

namespace inet::shape {

/// Shape/BoundingRects: cv::boundingRect of each contour.
class BoundingRects : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MinAreaRects: cv::minAreaRect of each contour.
class MinAreaRects : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/Moments: cv::moments of each contour: area, centroid, Hu invariants.
class Moments : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MinEnclosingCircle: cv::minEnclosingCircle of each contour.
class MinEnclosingCircle : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/FitEllipse: cv::fitEllipse (or its AMS and direct variants) of each contour of 5 points or more.
class FitEllipse : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/MatchShapes: cv::matchShapes between the largest contours of two lists.
class MatchShapes : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/ContourAreas: cv::contourArea of each contour.
class ContourAreas : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shape/Perimeters: cv::arcLength of each contour.
class Perimeters : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::shape
