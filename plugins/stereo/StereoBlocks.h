#pragma once
// Stereo depth blocks: disparity from a rectified pair, its filters, depth and point clouds.

#include <opencv2/calib3d.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "logicnet/Block.h"

namespace inet::stereo {

/// Stereo/BlockMatching: cv::StereoBM.
class BlockMatching : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::StereoBM> bm_;
};

/// Stereo/SemiGlobalMatching: cv::StereoSGBM.
class SemiGlobalMatching : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::StereoSGBM> sgbm_;
};

/// Stereo/WLSFilter: cv::ximgproc::DisparityWLSFilter (edge-aware smoothing guided by the left image).
class WlsFilter : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::Ptr<cv::ximgproc::DisparityWLSFilter> wls_;
  bool withConfidence_ = false;
};

/// Stereo/SpeckleFilter: cv::filterSpeckles.
class SpeckleFilter : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/DisparityToDepth: Z = f * B / (d + doffs), or from a Q matrix.
class DisparityToDepth : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/DepthColorMap: cv::applyColorMap over a normalised depth or disparity.
class DepthColorMap : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Stereo/ReprojectTo3D: cv::reprojectImageTo3D, coloured by the left image, as a point cloud.
class ReprojectTo3D : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::stereo
