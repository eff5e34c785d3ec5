#pragma once
// Input checks shared by the evaluators; the messages name the port and what it expects.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"

namespace inet::measure {

inline std::string portName(const ProcessContext& ctx, int i) {
  return ctx.block().inputs()[static_cast<std::size_t>(i)].name;
}

/// The image at input `i`; throws an Error naming the port when it is empty.
inline const cv::Mat& inputImage(const ProcessContext& ctx, int i) {
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.empty()) throw Error("input '" + portName(ctx, i) + "' is empty");
  return m;
}

/// Throws unless the image at input `i` is single-channel.
inline void requireSingleChannel(const ProcessContext& ctx, int i, const cv::Mat& m) {
  if (m.channels() != 1)
    throw Error("input '" + portName(ctx, i) + "' must be single-channel, got " + cv::typeToString(m.type()) +
                " (convert to gray first)");
}

/// The optional mask at input `i` (empty when unlinked): 8-bit single-channel, the size of `image`.
inline cv::Mat optionalMask(const ProcessContext& ctx, int i, const cv::Mat& image) {
  if (!ctx.has(i)) return {};
  const cv::Mat& mask = inputImage(ctx, i);
  if (mask.type() != CV_8UC1)
    throw Error("input '" + portName(ctx, i) + "' must be an 8-bit single-channel mask, got " +
                cv::typeToString(mask.type()));
  if (mask.size() != image.size())
    throw Error("input '" + portName(ctx, i) + "' is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                " but the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows));
  if (cv::countNonZero(mask) == 0) throw Error("input '" + portName(ctx, i) + "' selects no pixels");
  return mask;
}

/// Throws unless the images at inputs `a` and `b` have the same size and type.
inline void requireSameSizeAndType(const ProcessContext& ctx, int a, const cv::Mat& ma, int b, const cv::Mat& mb) {
  if (ma.size() != mb.size() || ma.type() != mb.type())
    throw Error("inputs '" + portName(ctx, a) + "' and '" + portName(ctx, b) +
                "' must have the same size and type, got " + std::to_string(ma.cols) + "x" + std::to_string(ma.rows) +
                " " + cv::typeToString(ma.type()) + " and " + std::to_string(mb.cols) + "x" + std::to_string(mb.rows) +
                " " + cv::typeToString(mb.type()));
}

}  // namespace inet::measure
