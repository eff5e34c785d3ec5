#pragma once
#include "VideoCommon.h"

namespace inet::video {

/// Motion/OpticalFlowFarneback: dense optical flow (cv::calcOpticalFlowFarneback).
class OpticalFlowFarneback : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { previous_ = cv::Mat(); }

 private:
  cv::Mat previous_;  // the last frame of the single-input mode (shared, never written)
};

/// Motion/FlowToColor: shows a dense flow field as colours (direction = hue, speed = brightness).
INET_VIDEO_BLOCK(FlowToColor);

/// Motion/OpticalFlowLK: sparse pyramidal Lucas-Kanade tracking (cv::calcOpticalFlowPyrLK).
INET_VIDEO_BLOCK(OpticalFlowLK);

}  // namespace inet::video
