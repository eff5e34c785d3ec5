#include "PhotoCommon.h"

namespace inet::photo {

void PhotoBlock::process(ProcessContext& ctx) {
  try {
    run(ctx);
  } catch (const cv::Exception& e) {
    throw Error("OpenCV refused the input in " + e.func + ": " + e.err);
  }
}

const cv::Mat& requireBgr8(const ProcessContext& ctx, int i) {
  const cv::Mat& m = requireImage(ctx, i);
  requireType(ctx, i, CV_8UC3, "an 8-bit BGR image; convert with Color/ConvertColor or Arithmetic/ConvertDepth");
  return m;
}

const cv::Mat& requireMask(const ProcessContext& ctx, int mask, int image) {
  const cv::Mat& m = requireImage(ctx, mask);
  requireType(ctx, mask, CV_8UC1, "an 8-bit single-channel mask");
  requireSameSize(ctx, mask, image);
  return m;
}

void requireSomeToFill(const ProcessContext& ctx, int mask, const cv::Mat& m) {
  const int toFill = cv::countNonZero(m);
  if (toFill == 0)
    throw Error("input '" + inputName(ctx, mask) + "' has no non-zero pixel: there is nothing to fill");
  if (static_cast<std::size_t>(toFill) == m.total())
    throw Error("input '" + inputName(ctx, mask) +
                "' is non-zero everywhere: no pixel is known to fill the others from");
}

}  // namespace inet::photo
