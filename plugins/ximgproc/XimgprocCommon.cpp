#include "XimgprocCommon.h"

namespace inet::ximgproc {

void XimgprocBlock::process(ProcessContext& ctx) {
  try {
    run(ctx);
  } catch (const cv::Exception& e) {
    throw Error("OpenCV refused the input in " + e.func + ": " + e.err);
  }
}

const cv::Mat& require8uOr32f(const ProcessContext& ctx, int i, std::initializer_list<int> channels) {
  const cv::Mat& m = requireImage(ctx, i);
  requireDepth(ctx, i, {CV_8U, CV_32F}, "8-bit or 32-bit float; convert with Arithmetic/ConvertDepth");
  requireChannels(ctx, i, channels);
  return m;
}

bool hasImage(const ProcessContext& ctx, int i) { return ctx.has(i) && !ctx.in<cv::Mat>(i).empty(); }

int guidePort(const ProcessContext& ctx, int guide, int image) {
  if (!hasImage(ctx, guide)) return image;
  requireSameSize(ctx, guide, image);
  return guide;
}

}  // namespace inet::ximgproc
