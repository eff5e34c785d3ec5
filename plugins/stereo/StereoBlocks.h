#pragma once
// Stereo depth blocks: disparity from a rectified pair, its filters, depth and point clouds.

#include <opencv2/calib3d.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "logicnet/Block.h"

namespace inet::stereo {

/// Stereo/BlockMatching: cv::StereoBM.
class BlockMatching : public Block {
  static constexpr In kLeft{0, "left"}, kRight{1, "right"};
  static constexpr Out kDisparity{0, "disparity"}, kRaw{1, "raw"}, kRightRaw{2, "rightRaw"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::StereoBM> bm_;
};

/// Stereo/SemiGlobalMatching: cv::StereoSGBM.
class SemiGlobalMatching : public Block {
  static constexpr In kLeft{0, "left"}, kRight{1, "right"};
  static constexpr Out kDisparity{0, "disparity"}, kRaw{1, "raw"}, kRightRaw{2, "rightRaw"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::StereoSGBM> sgbm_;
};

/// Stereo/WLSFilter: cv::ximgproc::DisparityWLSFilter (edge-aware smoothing guided by the left image).
class WlsFilter : public Block {
  static constexpr In kRawIn{0, "raw"}, kGuide{1, "guide"}, kRightRaw{2, "rightRaw"};
  static constexpr Out kDisparity{0, "disparity"}, kRawOut{1, "raw"}, kConfidence{2, "confidence"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::ximgproc::DisparityWLSFilter> wls_;
  bool withConfidence_ = false;
};

/// Stereo/SpeckleFilter: cv::filterSpeckles.
class SpeckleFilter : public Block {
  static constexpr In kRawIn{0, "raw"};
  static constexpr Out kDisparity{0, "disparity"}, kRawOut{1, "raw"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/DisparityToDepth: Z = f * B / (d + doffs), or from a Q matrix.
class DisparityToDepth : public Block {
  static constexpr In kDisparity{0, "disparity"}, kQ{1, "Q"};
  static constexpr Out kDepth{0, "depth"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/DepthColorMap: cv::applyColorMap over a normalised depth or disparity.
class DepthColorMap : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"}, kMin{1, "min"}, kMax{2, "max"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/ReprojectTo3D: cv::reprojectImageTo3D, coloured by the left image, as a point cloud.
class ReprojectTo3D : public Block {
  static constexpr In kDisparity{0, "disparity"}, kColor{1, "color"}, kQ{2, "Q"};
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::stereo
