#include "FilterBlocks.h"

#include <opencv2/imgproc.hpp>

namespace inet::imgproc {

BlockInfo GaussianBlur::describe() {
  return BlockInfo("Filter/GaussianBlur",
                   "Smooths an image with a Gaussian kernel (cv::GaussianBlur); a sigma of 0 derives it from "
                   "the kernel size.")
      .in("image", type::Image, "Input image, any depth and channel count")
      .out("image", type::Image, "Smoothed image, same size and type")
      .param(ParamSpec::integer("ksize", 5, 1, 255, 2).withDoc("Kernel width and height in pixels (odd)"))
      .param(ParamSpec::real("sigma", 0, 0, 100, 0.1).withDoc("Standard deviation in pixels; 0 = from ksize"))
      .param(ParamSpec::choice("border", {"reflect101", "replicate", "reflect", "constant"})
                 .withDoc("How pixels outside the image are extrapolated"));
}

void GaussianBlur::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(0);
  int k = param<int>("ksize");
  double sigma = param<double>("sigma");
  static const int borders[] = {cv::BORDER_REFLECT_101, cv::BORDER_REPLICATE, cv::BORDER_REFLECT, cv::BORDER_CONSTANT};
  cv::Mat out;
  cv::GaussianBlur(in, out, cv::Size(k, k), sigma, sigma, borders[param<int>("border")]);
  ctx.out(0, std::move(out));
}

}  // namespace inet::imgproc
