#pragma once
#include <opencv2/core/types.hpp>

#include "logicnet/Block.h"

namespace inet::segmentation {

/// Edges/HoughLines: cv::HoughLines (standard transform), lines also clipped to the image.
class HoughLines : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kSegments{0, "segments"}, kLines{1, "lines"}, kCount{2, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/HoughLinesP: cv::HoughLinesP (probabilistic transform).
class HoughLinesP : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kSegments{0, "segments"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/HoughCircles: cv::HoughCircles.
class HoughCircles : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kCircles{0, "circles"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// The part of the line x*cos(theta) + y*sin(theta) = rho inside [0, size.width-1] x [0, size.height-1]
/// as a segment x1 y1 x2 y2; false when the line misses that rectangle.
bool clipHoughLine(float rho, float theta, cv::Size size, cv::Vec4f& segment);

}  // namespace inet::segmentation
