#include "DenoiseBlocks.h"

#include <opencv2/photo.hpp>

namespace inet::photo {

namespace {
ParamSpec templateParam() {
  return ParamSpec::integer("template-window", 7, 1, 35, 2)
      .withDoc("Side of the square patch that is compared, in pixels (odd; OpenCV recommends 7)");
}
ParamSpec searchParam() {
  return ParamSpec::integer("search-window", 21, 1, 65, 2)
      .withDoc("Side of the square searched for similar patches, in pixels (odd; OpenCV recommends 21). "
               "The time grows with its square");
}
}  // namespace

BlockInfo Denoise::describe() {
  return BlockInfo("Photo/Denoise",
                   "Removes Gaussian-like noise from a gray image by non-local means "
                   "(cv::fastNlMeansDenoising): each pixel becomes a weighted mean of the pixels whose "
                   "surrounding patch looks like its own, searched in a window around it, so edges and "
                   "texture that repeat survive while noise averages out. The larger 'h', the stronger the "
                   "smoothing (and the more detail is lost).")
      .in(kImage, type::Image, "Gray image, 8-bit with one channel (CV_8UC1)")
      .out(kResult, type::Image, "Denoised image, same size and type")
      .param(ParamSpec::real("h", 3, 0.1, 100, 0.5)
                 .withDoc("Filter strength in gray levels: about the noise's standard deviation; 3 keeps "
                          "detail, 10 removes strong noise"))
      .param(templateParam())
      .param(searchParam());
}

void Denoise::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireType(ctx, kImage, CV_8UC1, "an 8-bit gray image; for colour use Photo/DenoiseColor");
  cv::Mat out;
  cv::fastNlMeansDenoising(in, out, static_cast<float>(param<double>("h")), param<int>("template-window"),
                           param<int>("search-window"));
  ctx.out(kResult, std::move(out));
}

BlockInfo DenoiseColor::describe() {
  return BlockInfo("Photo/DenoiseColor",
                   "Removes noise from a colour image by non-local means (cv::fastNlMeansDenoisingColored): "
                   "the image is converted to CIE L*a*b*, the lightness is denoised with strength 'h' and "
                   "the two colour channels with 'h-color', then it is converted back to BGR. Each pixel "
                   "becomes a weighted mean of the pixels whose surrounding patch looks like its own, so "
                   "repeated edges and texture survive. Several times slower than Photo/Denoise.")
      .in(kImage, type::Image, "Colour image, 8-bit BGR (CV_8UC3)")
      .out(kResult, type::Image, "Denoised image, same size and type")
      .param(ParamSpec::real("h", 3, 0.1, 100, 0.5)
                 .withDoc("Strength on the lightness L*, in gray levels (about the noise's standard deviation); "
                          "3 keeps detail, 10 removes strong noise"))
      .param(ParamSpec::real("h-color", 3, 0.1, 100, 0.5)
                 .withDoc("Strength on the colour channels a* and b*, in the same units; 10 removes most colour "
                          "noise"))
      .param(templateParam())
      .param(searchParam());
}

void DenoiseColor::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  cv::Mat out;
  cv::fastNlMeansDenoisingColored(in, out, static_cast<float>(param<double>("h")),
                                  static_cast<float>(param<double>("h-color")), param<int>("template-window"),
                                  param<int>("search-window"));
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::photo
