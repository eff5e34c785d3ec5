#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Segmentation/Threshold: cv::threshold with a fixed level, Otsu's or the triangle method.
class Threshold : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"}, kThreshold{1, "threshold"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/AdaptiveThreshold: cv::adaptiveThreshold, a level per pixel from its neighbourhood.
class AdaptiveThreshold : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};


}  // namespace inet::segmentation
