#pragma once
#include "VideoCommon.h"

namespace inet::video {

/// Motion/OpticalFlowFarneback: dense optical flow (cv::calcOpticalFlowFarneback).
class OpticalFlowFarneback : public Block {
  static constexpr In kPrevious{0, "previous"}, kImage{1, "image"};
  static constexpr Out kFlow{0, "flow"}, kMagnitude{1, "magnitude"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { previous_ = cv::Mat(); }

 private:
  cv::Mat previous_;  // the last frame of the single-input mode (shared, never written)
};

/// Motion/FlowToColor: shows a dense flow field as colours (direction = hue, speed = brightness).
INET_VIDEO_BLOCK(FlowToColor, static constexpr In kFlow{0, "flow"}; static constexpr Out kImage{0, "image"};);

/// Motion/OpticalFlowLK: sparse pyramidal Lucas-Kanade tracking (cv::calcOpticalFlowPyrLK).
class OpticalFlowLK : public Block {
  static constexpr In kPrevious{0, "previous"}, kImage{1, "image"}, kPointsIn{2, "points"};
  static constexpr Out kPointsOut{0, "points"}, kFrom{1, "from"}, kStatus{2, "status"}, kCount{3, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::video
