#pragma once
// Input checks shared by the evaluators; the messages name the port and what it expects.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::measure {

/// Throws unless the image at input `i` is single-channel.
inline void requireSingleChannel(const ProcessContext& ctx, int i, const cv::Mat& m) {
  if (m.channels() != 1)
    throw Error("input '" + inputName(ctx, i) + "' must be single-channel, got " + cv::typeToString(m.type()) +
                " (convert to gray first)");
}

/// The optional mask of an evaluator at input `i` (empty when unlinked): 8-bit single-channel, the
/// size of `image`, and selecting at least one pixel (a criterion over no pixels means nothing).
inline cv::Mat evaluatedMask(const ProcessContext& ctx, int i, const cv::Mat& image) {
  if (!ctx.has(i)) return {};
  const cv::Mat& mask = requireImage(ctx, i);
  if (mask.type() != CV_8UC1)
    throw Error("input '" + inputName(ctx, i) + "' must be an 8-bit single-channel mask, got " +
                cv::typeToString(mask.type()));
  if (mask.size() != image.size())
    throw Error("input '" + inputName(ctx, i) + "' is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                " but the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows));
  if (cv::countNonZero(mask) == 0) throw Error("input '" + inputName(ctx, i) + "' selects no pixels");
  return mask;
}

/// Throws unless the images at inputs `a` and `b` have the same size and type.
inline void requireSameSizeAndType(const ProcessContext& ctx, int a, const cv::Mat& ma, int b, const cv::Mat& mb) {
  if (ma.size() != mb.size() || ma.type() != mb.type())
    throw Error("inputs '" + inputName(ctx, a) + "' and '" + inputName(ctx, b) +
                "' must have the same size and type, got " + std::to_string(ma.cols) + "x" + std::to_string(ma.rows) +
                " " + cv::typeToString(ma.type()) + " and " + std::to_string(mb.cols) + "x" + std::to_string(mb.rows) +
                " " + cv::typeToString(mb.type()));
}

}  // namespace inet::measure
