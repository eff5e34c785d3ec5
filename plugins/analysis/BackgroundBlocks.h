#pragma once
// The background models of OpenCV's bgsegm module as stream blocks: each keeps its model
// across passes (like Motion/BackgroundMOG2 of the video plug-in) until reset(), a change of a
// parameter that shapes the model, or a change of the frame's size or type.

#include <opencv2/video/background_segm.hpp>
#include <string>

#include "AnalysisCommon.h"

namespace inet::analysis {

/// The common part of the bgsegm subtractors: checks the frame, creates the model on the first
/// pass and feeds it every frame.
class BgsegmBlock : public AnalysisBlock {
 public:
  void reset() override { model_.release(); }

 protected:
  static constexpr In kImage{0, "image"};
  static constexpr Out kMask{0, "mask"};
  static constexpr Out kBackground{1, "background"};

  void paramChanged(std::string_view name) override;
  void run(ProcessContext& ctx) final;
  /// A new model with the block's parameters; throws Error naming a parameter that is out of
  /// bounds in combination with another.
  virtual cv::Ptr<cv::BackgroundSubtractor> create() const = 0;
  /// Checks the frame at kImage and returns what goes into the model (a gray version for CNT).
  virtual cv::Mat prepare(const ProcessContext& ctx) const = 0;
  /// The learning rate given to every apply().
  virtual double learningRate() const { return param<double>("learning-rate"); }
  /// Whether the algorithm gives a background image (output kBackground).
  virtual bool hasBackground() const { return true; }

 private:
  cv::Ptr<cv::BackgroundSubtractor> model_;
  cv::Size size_;
  int type_ = -1;
};

/// Declares a BgsegmBlock class with its describe(), create() and prepare().
#define INET_BGSEGM_BLOCK(Name, extra)                                   \
  class Name : public BgsegmBlock {                                      \
   public:                                                               \
    static BlockInfo describe();                                         \
                                                                         \
   protected:                                                            \
    cv::Ptr<cv::BackgroundSubtractor> create() const override;           \
    cv::Mat prepare(const ProcessContext& ctx) const override;           \
    extra                                                                \
  }

/// Motion/BackgroundMOG: cv::bgsegm::createBackgroundSubtractorMOG (KaewTraKulPong and Bowden).
INET_BGSEGM_BLOCK(BackgroundMog, bool hasBackground() const override { return false; });
/// Motion/BackgroundGMG: cv::bgsegm::createBackgroundSubtractorGMG (Godbehere, Matsukawa, Goldberg).
INET_BGSEGM_BLOCK(BackgroundGmg, bool hasBackground() const override { return false; });
/// Motion/BackgroundCNT: cv::bgsegm::createBackgroundSubtractorCNT (counting stable pixels).
INET_BGSEGM_BLOCK(BackgroundCnt, double learningRate() const override { return -1; });
/// Motion/BackgroundGSOC: cv::bgsegm::createBackgroundSubtractorGSOC.
INET_BGSEGM_BLOCK(BackgroundGsoc, );
/// Motion/BackgroundLSBP: cv::bgsegm::createBackgroundSubtractorLSBP (local SVD binary patterns).
INET_BGSEGM_BLOCK(BackgroundLsbp, );

}  // namespace inet::analysis
