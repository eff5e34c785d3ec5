#pragma once
// Evaluators that compare an image with a reference, and the Otsu criterion.

#include <opencv2/core.hpp>

#include "MeasureBlocks.h"

namespace inet::measure {

/// Measure/PSNR: cv::PSNR against a reference.
INET_MEASURE_BLOCK(Psnr);
/// Measure/SSIM: mean structural similarity with an 11x11 Gaussian window.
INET_MEASURE_BLOCK(Ssim);
/// Measure/BetweenClassVariance: Otsu's criterion for one threshold.
INET_MEASURE_BLOCK(BetweenClassVariance);

/// Per-channel mean SSIM of two images of the same size and type (Wang et al. 2004, with the
/// Gaussian window of the OpenCV tutorial): C1 = (0.01 L)^2, C2 = (0.03 L)^2.
cv::Scalar meanSsim(const cv::Mat& a, const cv::Mat& b, double range);

/// Otsu's between-class variance sigma_b^2(t) of an 8-bit gray image, classes <= t and > t,
/// computed with the recurrence cv::threshold(THRESH_OTSU) maximises; 0 when a class is empty.
double betweenClassVariance(const cv::Mat& gray, int t);

}  // namespace inet::measure
