#pragma once
// Input checks shared by the blocks of the features plug-in; the messages name the port.

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"

namespace inet::features {

/// Declares a block class with the usual static describe() and process().
#define INET_FEATURES_BLOCK(Name)               \
  class Name : public Block {                   \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

inline std::string portName(const ProcessContext& ctx, int i) {
  return ctx.block().inputs()[static_cast<std::size_t>(i)].name;
}

/// "640x480 CV_8UC3".
inline std::string describeMat(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows) + " " + cv::typeToString(m.type());
}

/// The image at input `i`; throws an Error naming the port when it is empty.
inline const cv::Mat& inputImage(const ProcessContext& ctx, int i) {
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.empty()) throw Error("input '" + portName(ctx, i) + "' is empty");
  return m;
}

/// Throws unless the depth of `m` (input `i`) is one of `depths`; `what` says what is expected.
inline void requireDepth(const ProcessContext& ctx, int i, const cv::Mat& m, std::initializer_list<int> depths,
                         const std::string& what) {
  for (int d : depths)
    if (m.depth() == d) return;
  throw Error("input '" + portName(ctx, i) + "' must be " + what + ", got " + cv::typeToString(m.type()));
}

/// Throws unless `m` (input `i`) has one of `channels` channels.
inline void requireChannels(const ProcessContext& ctx, int i, const cv::Mat& m, std::initializer_list<int> channels,
                            const std::string& what) {
  for (int c : channels)
    if (m.channels() == c) return;
  throw Error("input '" + portName(ctx, i) + "' must be " + what + ", got " + cv::typeToString(m.type()));
}

/// An optional 8-bit single-channel mask at input `i` of the size of `image`; empty when unlinked.
inline cv::Mat optionalMask(const ProcessContext& ctx, int i, const cv::Mat& image) {
  if (!ctx.has(i)) return {};
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.empty()) return {};
  if (m.type() != CV_8UC1)
    throw Error("input '" + portName(ctx, i) + "' must be an 8-bit single-channel mask, got " +
                cv::typeToString(m.type()));
  if (m.size() != image.size())
    throw Error("input '" + portName(ctx, i) + "' must have the size of the image (" + describeMat(image) + "), got " +
                describeMat(m));
  return m;
}

}  // namespace inet::features
