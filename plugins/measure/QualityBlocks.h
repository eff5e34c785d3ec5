#pragma once
// Evaluators that compare an image with a reference, and the Otsu criterion.

#include <opencv2/core.hpp>

#include "logicnet/Block.h"

namespace inet::measure {

/// Measure/PSNR: cv::PSNR against a reference.
class Psnr : public Block {
  static constexpr In kImage{0, "image"}, kReference{1, "reference"};
  static constexpr Out kPsnr{0, "psnr"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/SSIM: mean structural similarity with an 11x11 Gaussian window.
class Ssim : public Block {
  static constexpr In kImage{0, "image"}, kReference{1, "reference"};
  static constexpr Out kSsim{0, "ssim"}, kChannels{1, "channels"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/BetweenClassVariance: Otsu's criterion for one threshold.
class BetweenClassVariance : public Block {
  static constexpr In kImage{0, "image"}, kT{1, "t"};
  static constexpr Out kVariance{0, "variance"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/KapurEntropy: Kapur's maximum-entropy criterion for one threshold.
class KapurEntropy : public Block {
  static constexpr In kImage{0, "image"}, kT{1, "t"};
  static constexpr Out kEntropy{0, "entropy"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Per-channel mean SSIM of two images of the same size and type (Wang et al. 2004, with the
/// Gaussian window of the OpenCV tutorial): C1 = (0.01 L)^2, C2 = (0.03 L)^2.
cv::Scalar meanSsim(const cv::Mat& a, const cv::Mat& b, double range);

/// Otsu's between-class variance sigma_b^2(t) of an 8-bit gray image, classes <= t and > t,
/// computed with the recurrence cv::threshold(THRESH_OTSU) maximises; 0 when a class is empty.
double betweenClassVariance(const cv::Mat& gray, int t);

/// Kapur, Sahoo and Wong's criterion H0(t) + H1(t) of an 8-bit gray image, in bits: the
/// entropies of the gray-level distributions of the two classes <= t and > t, each normalised
/// by its class's share; 0 when a class is empty.
double kapurEntropy(const cv::Mat& gray, int t);

}  // namespace inet::measure
