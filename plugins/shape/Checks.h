#pragma once
// Input checks of this plug-in, on top of logicnet/Checks.h.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Checks.h"

namespace inet::shape {

/// The binary image at input `i`: CV_8UC1 whose non-zero pixels all share one value.
inline const cv::Mat& requireBinary(const ProcessContext& ctx, int i) {
  requireType(ctx, i, CV_8UC1, "threshold the image first");
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  // One pass over the image, masked by itself: the smallest and largest non-zero value.
  double lo = 0, hi = 0;
  cv::minMaxLoc(m, &lo, &hi, nullptr, nullptr, m);
  if (lo != hi)
    throw Error("input '" + inputName(ctx, i) + "' must be a binary image (0 and one other value), but its " +
                "non-zero pixels range from " + std::to_string(static_cast<int>(lo)) + " to " +
                std::to_string(static_cast<int>(hi)) + " (threshold the image first)");
  return m;
}

}  // namespace inet::shape
