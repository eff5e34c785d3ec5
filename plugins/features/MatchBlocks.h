#pragma once
#include "FeaturesCommon.h"

namespace inet::features {

/// Features/MatchDescriptors: brute-force descriptor matching with ratio test or cross check.
class MatchDescriptors : public Block {
  static constexpr In kQuery{0, "query"}, kTrain{1, "train"};
  static constexpr Out kMatches{0, "matches"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Features/FindHomography: cv::findHomography over matched keypoints.
class FindHomography : public Block {
  static constexpr In kKeypoints1{0, "keypoints1"}, kKeypoints2{1, "keypoints2"}, kMatches{2, "matches"};
  static constexpr Out kHomography{0, "homography"}, kInliers{1, "inliers"}, kInlierMatches{2, "inlierMatches"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Features/MatchTemplate: cv::matchTemplate and the best match.
class MatchTemplate : public Block {
  static constexpr In kImage{0, "image"}, kTemplate{1, "template"};
  static constexpr Out kResult{0, "result"}, kLocation{1, "location"}, kRect{2, "rect"}, kScore{3, "score"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Features/TransformPoints: cv::perspectiveTransform of 2-D points by a 3x3 matrix.
class TransformPoints : public Block {
  static constexpr In kPointsIn{0, "points"}, kImage{1, "image"}, kMatrix{2, "matrix"};
  static constexpr Out kPointsOut{0, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::features
