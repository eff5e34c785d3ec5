#pragma once
#include "FeaturesCommon.h"

namespace inet::features {

/// Features/HarrisCorners: cv::cornerHarris and the pixels whose response passes a relative level.
class HarrisCorners : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kPoints{0, "points"}, kResponse{1, "response"}, kCount{2, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Features/ShiTomasiCorners: cv::goodFeaturesToTrack.
class ShiTomasiCorners : public Block {
  static constexpr In kImage{0, "image"}, kMask{1, "mask"};
  static constexpr Out kPoints{0, "points"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Features/FAST: FAST corner keypoints (cv::FastFeatureDetector).
class Fast : public Block {
  static constexpr In kImage{0, "image"}, kMask{1, "mask"};
  static constexpr Out kKeypoints{0, "keypoints"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::features
