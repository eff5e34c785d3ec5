#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Segmentation/Threshold: cv::threshold with a fixed level, Otsu's or the triangle method.
class Threshold : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/AdaptiveThreshold: cv::adaptiveThreshold, a level per pixel from its neighbourhood.
class AdaptiveThreshold : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};


}  // namespace inet::segmentation
