#include "AnalysisCommon.h"

#include <opencv2/core.hpp>

namespace inet::analysis {

void AnalysisBlock::process(ProcessContext& ctx) {
  try {
    run(ctx);
  } catch (const cv::Exception& e) {
    throw Error("OpenCV refused the input in " + e.func + ": " + e.err);
  }
}

const cv::Mat& require8Bit(const ProcessContext& ctx, int i, std::initializer_list<int> channels,
                           const std::string& expected) {
  const cv::Mat& m = requireImage(ctx, i);
  requireDepth(ctx, i, {CV_8U}, expected);
  requireChannels(ctx, i, channels, expected);
  return m;
}

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void requireMinSize(const ProcessContext& ctx, int i, int minSide, const std::string& why) {
  const cv::Mat& m = requireImage(ctx, i);
  if (m.rows < minSide || m.cols < minSide)
    throw Error("input '" + inputName(ctx, i) + "' is " + sizeText(m.size()) + ": " + why + " needs at least " +
                std::to_string(minSide) + "x" + std::to_string(minSide) + " pixels");
}

void requireNotConstant(const ProcessContext& ctx, int i, const std::string& why) {
  const cv::Mat& m = requireImage(ctx, i);
  double lo = 0, hi = 0;
  cv::minMaxLoc(m.reshape(1), &lo, &hi);
  if (lo == hi)
    throw Error("input '" + inputName(ctx, i) + "' is constant (every value " + std::to_string(lo) + "): " + why);
}

}  // namespace inet::analysis
