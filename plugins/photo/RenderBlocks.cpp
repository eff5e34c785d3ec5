#include "RenderBlocks.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto.hpp>

namespace inet::photo {

namespace {
// OpenCV documents sigma_s in [0, 200] and sigma_r in [0, 1]; 0 divides by zero in the domain
// transform, so the ranges start just above it.
ParamSpec sigmaS(double def) {
  return ParamSpec::real("sigma-s", def, 1, 200, 1)
      .withDoc("Spatial extent of the smoothing, in pixels (sigma_s; OpenCV's range 0 to 200)");
}
ParamSpec sigmaR(double def) {
  return ParamSpec::real("sigma-r", def, 0.01, 1, 0.01)
      .withDoc("How different colours may be and still be averaged, as a fraction of the full range "
               "(sigma_r, 0 to 1): small values keep more edges");
}
const char* const kBgrInput = "Colour image, 8-bit BGR (CV_8UC3)";
}  // namespace

BlockInfo DetailEnhance::describe() {
  return BlockInfo("Photo/DetailEnhance",
                   "Boosts the fine detail of a photo (cv::detailEnhance): an edge-preserving filter (the "
                   "domain transform of Gastal and Oliveira) splits the image into a smooth base and the "
                   "detail, which is amplified and added back. Makes texture and small structures crisper "
                   "without the halos of unsharp masking.")
      .in(kImage, type::Image, kBgrInput)
      .out(kResult, type::Image, "Enhanced image, same size and type")
      .param(sigmaS(10))
      .param(sigmaR(0.15));
}

void DetailEnhance::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  cv::Mat out;
  cv::detailEnhance(in, out, static_cast<float>(param<double>("sigma-s")), static_cast<float>(param<double>("sigma-r")));
  ctx.out(kResult, std::move(out));
}

BlockInfo EdgePreservingFilter::describe() {
  return BlockInfo("Photo/EdgePreservingFilter",
                   "Smooths a photo while keeping its edges (cv::edgePreservingFilter, the domain "
                   "transform of Gastal and Oliveira): flat areas are averaged over about 'sigma-s' pixels, "
                   "but not across colour steps larger than 'sigma-r'. Much faster than a bilateral filter "
                   "of the same extent.")
      .in(kImage, type::Image, kBgrInput)
      .out(kResult, type::Image, "Filtered image, same size and type")
      .param(ParamSpec::choice("filter", {"recursive", "normalized"}, "recursive")
                 .withDoc("How the transformed signal is filtered")
                 .withChoiceDocs({"recursive filtering (RECURS_FILTER): the faster, smooths more strongly",
                                  "normalized convolution (NORMCONV_FILTER): sharper edges"}))
      .param(sigmaS(60))
      .param(sigmaR(0.4));
}

void EdgePreservingFilter::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  const int flags = param<std::string>("filter") == "recursive" ? cv::RECURS_FILTER : cv::NORMCONV_FILTER;
  cv::Mat out;
  cv::edgePreservingFilter(in, out, flags, static_cast<float>(param<double>("sigma-s")),
                           static_cast<float>(param<double>("sigma-r")));
  ctx.out(kResult, std::move(out));
}

BlockInfo Stylization::describe() {
  return BlockInfo("Photo/Stylization",
                   "Turns a photo into a watercolour-like drawing (cv::stylization): an edge-preserving "
                   "filter flattens regions of low contrast, and the strong edges are darkened.")
      .in(kImage, type::Image, kBgrInput)
      .out(kResult, type::Image, "Stylized image, same size and type")
      .param(sigmaS(60))
      .param(sigmaR(0.45));
}

void Stylization::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  cv::Mat out;
  cv::stylization(in, out, static_cast<float>(param<double>("sigma-s")), static_cast<float>(param<double>("sigma-r")));
  ctx.out(kResult, std::move(out));
}

BlockInfo PencilSketch::describe() {
  return BlockInfo("Photo/PencilSketch",
                   "Draws a photo as a pencil sketch (cv::pencilSketch): the edges that an edge-preserving "
                   "filter (the domain transform) keeps become pencil strokes, shaded by 'shade-factor'. Gives "
                   "a gray sketch and a colour one, the sketch over the photo's colours.")
      .in(kImage, type::Image, kBgrInput)
      .out(kGray, type::Image, "Gray sketch, 8-bit single channel (CV_8UC1), same size")
      .out(kColor, type::Image, "Colour sketch, 8-bit BGR (CV_8UC3), same size")
      .param(sigmaS(60))
      .param(ParamSpec::real("sigma-r", 0.07, 0.01, 1, 0.01)
                 .withDoc("How different colours may be and still be averaged, as a fraction of the full range "
                          "(sigma_r, 0 to 1): small values draw more strokes"))
      .param(ParamSpec::real("shade-factor", 0.02, 0, 0.1, 0.005)
                 .withDoc("Brightness of the sketch's shading (OpenCV's range 0 to 0.1): 0 draws the strokes "
                          "darkest"));
}

void PencilSketch::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  cv::Mat gray, color;
  cv::pencilSketch(in, gray, color, static_cast<float>(param<double>("sigma-s")),
                   static_cast<float>(param<double>("sigma-r")), static_cast<float>(param<double>("shade-factor")));
  ctx.out(kGray, std::move(gray));
  ctx.out(kColor, std::move(color));
}

BlockInfo Decolor::describe() {
  return BlockInfo("Photo/Decolor",
                   "Converts a colour photo to gray so that colours of the same brightness stay "
                   "distinguishable (cv::decolor, the contrast-preserving decolorization of Lu, Xu and Jia): "
                   "unlike bgr2gray, a red object on a green background of equal luminance keeps its "
                   "outline. Also gives a colour-boosted version: the photo with its lightness replaced by "
                   "that gray.")
      .in(kImage, type::Image, kBgrInput)
      .out(kGray, type::Image, "Contrast-preserving gray image, 8-bit single channel (CV_8UC1), same size")
      .out(kBoost, type::Image, "Colour boost: 8-bit BGR (CV_8UC3), same size");
}

void Decolor::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  cv::Mat gray, boost;
  cv::decolor(in, gray, boost);
  ctx.out(kGray, std::move(gray));
  ctx.out(kBoost, std::move(boost));
}

BlockInfo OilPainting::describe() {
  return BlockInfo("Photo/OilPainting",
                   "Makes a photo look like an oil painting (cv::xphoto::oilPainting): each pixel takes the "
                   "mean colour of the most frequent intensity in the square around it. The intensity is "
                   "the gray value (COLOR_BGR2GRAY) divided by 'dyn-ratio', so a larger ratio merges more "
                   "shades into one stroke.")
      .in(kImage, type::Image, "8-bit image: BGR (CV_8UC3) or gray (CV_8UC1)")
      .out(kResult, type::Image, "Painted image, same size and type")
      .param(ParamSpec::integer("size", 10, 1, 50)
                 .withDoc("Half-size of the square around each pixel, in pixels: the square is 2 * size + 1 "
                          "wide; the time grows with it"))
      .param(ParamSpec::integer("dyn-ratio", 1, 1, 127)
                 .withDoc("Divisor of the intensity (256 levels / dyn-ratio levels remain): 1 keeps every "
                          "shade, larger values give broader strokes"));
}

void OilPainting::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1, 3});
  requireDepth(ctx, kImage, {CV_8U});
  cv::Mat out;
  cv::xphoto::oilPainting(in, out, param<int>("size"), param<int>("dyn-ratio"));
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::photo
