#pragma once
// Small image functions the blocks are built on, kept free of the block API so that they can
// be tested on their own.

#include <atomic>
#include <opencv2/core.hpp>

namespace inet::imgproc {

/// The 256-entry table out = 255 * (in / 255)^gamma, rounded; gamma < 1 brightens.
cv::Mat gammaTable(double gamma);

/// Gray-world white balance of a 3- or 4-channel image (8U, 16U or 32F): each of the first
/// three channels is scaled so that its mean becomes the mean of the three channel means.
/// A channel whose mean is 0 is left as it is; a 4th (alpha) channel is copied unchanged.
/// Results saturate to the input depth.
cv::Mat grayWorld(const cv::Mat& image);

/// Lantuéjoul's morphological skeleton of a binary 8-bit single-channel image (nonzero pixels
/// are the foreground): the union over n of erode^n(X) - open(erode^n(X)), with `element`
/// as the structuring element. Pixels outside the image count as background. Returns a
/// 0/255 image. Stops early (returning the skeleton so far) when `cancel` becomes true.
cv::Mat morphologicalSkeleton(const cv::Mat& binary, const cv::Mat& element, const std::atomic<bool>* cancel = nullptr);

/// Unsharp masking: out = in * (1 + amount) - blur * amount, with blur the Gaussian blur of
/// `in` at `sigma`; where |in - blur| < threshold (per channel) the input is kept. The
/// result has the input's depth (saturating).
cv::Mat unsharpMask(const cv::Mat& in, double sigma, double amount, double threshold);

}  // namespace inet::imgproc
