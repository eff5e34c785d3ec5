#pragma once
#include <opencv2/video/background_segm.hpp>

#include "VideoCommon.h"

namespace inet::video {

/// Motion/FrameDifference: |frame - previous frame|, zeros on the first pass.
class FrameDifference : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kResult{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { previous_ = cv::Mat(); }

 private:
  cv::Mat previous_;  // shares the last input; inputs are never written, so no copy is needed
};

/// Motion/RunningAverage: exponential moving average of the frames (cv::accumulateWeighted).
class RunningAverage : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kAverage{0, "average"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { average_ = cv::Mat(); }

 private:
  cv::Mat average_;
};

/// The common part of the background subtractors: the model lives across passes.
class BackgroundBlock : public Block {
 public:
  void process(ProcessContext& ctx) override;
  void reset() override {
    model_.release();
    rngState_ = cv::RNG().state;
  }

 protected:
  void paramChanged(std::string_view name) override;
  virtual cv::Ptr<cv::BackgroundSubtractor> create() const = 0;
  virtual bool acceptsFloat() const = 0;

 private:
  cv::Ptr<cv::BackgroundSubtractor> model_;
  // KNN samples with cv::theRNG(), which belongs to whichever thread runs the block; the block keeps its own
  // generator state so that a run gives the same masks on any thread.
  std::uint64_t rngState_ = cv::RNG().state;
};

/// Motion/BackgroundMOG2: Gaussian-mixture background subtraction (cv::BackgroundSubtractorMOG2).
class BackgroundMog2 : public BackgroundBlock {
 public:
  static BlockInfo describe();

 protected:
  cv::Ptr<cv::BackgroundSubtractor> create() const override;
  bool acceptsFloat() const override { return true; }
};

/// Motion/BackgroundKNN: k-nearest-neighbour background subtraction (cv::BackgroundSubtractorKNN).
class BackgroundKnn : public BackgroundBlock {
 public:
  static BlockInfo describe();

 protected:
  cv::Ptr<cv::BackgroundSubtractor> create() const override;
  bool acceptsFloat() const override { return false; }
};

}  // namespace inet::video
