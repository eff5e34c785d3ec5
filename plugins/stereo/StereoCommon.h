#pragma once
// Helpers shared by the stereo blocks: disparity conventions, Q matrices, input checks.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::stereo {

/// OpenCV's matchers give disparities as 16-bit fixed point with 4 fractional bits.
inline constexpr double kDispScale = 16.0;

/// Raw CV_16S disparity (pixels x 16) to CV_32F pixels; values below 16 * minDisparity (the
/// matchers' "invalid" marker is 16 * (minDisparity - 1)) become NaN.
cv::Mat rawToPixels(const cv::Mat& raw, int minDisparity);

/// The two images of a rectified pair at inputs `l` and `r`: non-empty, 8-bit, of one of
/// `channels`, with the same size and type.
void requirePair(const ProcessContext& ctx, int l, int r, std::initializer_list<int> channels,
                 const std::string& expected);

/// The disparity at input `i`: non-empty CV_32FC1 in pixels (NaN = invalid).
const cv::Mat& requireDisparity(const ProcessContext& ctx, int i);

/// The raw disparity at input `i`: non-empty CV_16SC1 (pixels x 16).
const cv::Mat& requireRawDisparity(const ProcessContext& ctx, int i);

/// The 4x4 reprojection matrix of input `i` as CV_64F; throws naming the port unless it is a
/// non-empty 4x4 single-channel float or double matrix with finite entries.
cv::Matx44d requireQ(const ProcessContext& ctx, int i);

/// The reprojection matrix of a rectified pair with focal length f (pixels), baseline B, principal
/// point (cx, cy) in pixels and disparity offset doffs (pixels): W = (d + doffs) / B, Z = f * B / (d + doffs).
cv::Matx44d qFromParams(double f, double baseline, double cx, double cy, double doffs);

/// The Q matrix a block uses: input `qInput` when it is linked, else from the block's parameters
/// focalLength, baseline, cx, cy (-1 = image centre; 0 when the block has none) and doffs, for an image of `size`.
cv::Matx44d chooseQ(const ProcessContext& ctx, const Block& block, int qInput, cv::Size size);

/// Adds the parameters chooseQ() reads: focalLength, baseline, doffs and, with `principalPoint`, cx and cy.
BlockInfo&& withQParams(BlockInfo&& info, bool principalPoint);

/// "'numDisparities' 64 + 'minDisparity' 0 ..." style check that the pair is wide enough.
void requireWideEnough(cv::Size size, int minDisparity, int numDisparities, int blockSize);

}  // namespace inet::stereo
