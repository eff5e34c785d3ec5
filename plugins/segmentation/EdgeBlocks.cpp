#include "EdgeBlocks.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"

namespace inet::segmentation {

namespace {

const int kDepths[] = {CV_16S, CV_32F, CV_64F};
const int kBorders[] = {cv::BORDER_REFLECT_101, cv::BORDER_REPLICATE, cv::BORDER_REFLECT, cv::BORDER_CONSTANT};

ParamSpec depthParam() {
  return ParamSpec::choice("depth", {"16S", "32F", "64F"}, "32F")
      .withDoc("Depth of the output (derivatives are signed; 16S only from 8-bit input)")
      .withChoiceDocs({"16-bit signed integers", "32-bit float", "64-bit float"});
}
ParamSpec scaleParam() {
  return ParamSpec::real("scale", 1, -1e6, 1e6, 0.1).withDoc("Factor applied to the derivative (no unit)");
}
ParamSpec deltaParam() {
  return ParamSpec::real("delta", 0, -1e6, 1e6, 1).withDoc("Value added to the result, in output units");
}
ParamSpec borderParam() {
  return ParamSpec::choice("border", {"reflect101", "replicate", "reflect", "constant"})
      .withDoc("How pixels outside the image are extrapolated");
}

/// The derivative filters accept 8U, 16U, 16S, 32F and 64F input (at `image`); the output depth must hold it.
int checkedDepth(const ProcessContext& ctx, In image, int choice) {
  requireDepth(ctx, image, {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F});
  const cv::Mat& in = ctx.in<cv::Mat>(image);
  int sd = in.depth(), dd = kDepths[choice];
  bool ok = dd == CV_64F || (dd == CV_32F && sd != CV_64F) || (dd == CV_16S && sd == CV_8U);
  if (!ok)
    throw Error(std::string("output depth ") + (dd == CV_16S ? "16S" : "32F") + " cannot hold derivatives of a " +
                cv::typeToString(in.type()) + " image; choose a wider depth");
  return dd;
}

}  // namespace

BlockInfo Canny::describe() {
  return BlockInfo("Edges/Canny",
                   "Finds edges with the Canny detector (cv::Canny): gradient magnitude, non-maximum "
                   "suppression and hysteresis. Pixels above threshold2 start edges, pixels above threshold1 "
                   "continue them.")
      .in(kImage, type::Image, "8-bit image, 1 or 3 channels (colour: the strongest channel gradient counts)")
      .out(kEdges, type::Image, "8-bit single-channel edge map: 255 on edges, 0 elsewhere")
      .param(ParamSpec::real("threshold1", 100, 0, 100000, 1)
                 .withDoc("Lower hysteresis threshold, in gradient-magnitude units"))
      .param(ParamSpec::real("threshold2", 200, 0, 100000, 1)
                 .withDoc("Upper hysteresis threshold, in gradient-magnitude units"))
      .param(ParamSpec::integer("aperture", 3, 3, 7, 2).withDoc("Sobel aperture in pixels: 3, 5 or 7"))
      .param(ParamSpec::boolean("L2gradient", false)
                 .withDoc("Use the exact magnitude sqrt(dx^2 + dy^2) instead of |dx| + |dy|"));
}

void Canny::process(ProcessContext& ctx) {
  requireDepth(ctx, kImage, {CV_8U});
  requireChannels(ctx, kImage, {1, 3});
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  cv::Mat out;
  cv::Canny(in, out, param<double>("threshold1"), param<double>("threshold2"), param<int>("aperture"),
            param<bool>("L2gradient"));
  ctx.out(kEdges, std::move(out));
}

BlockInfo Sobel::describe() {
  return BlockInfo("Edges/Sobel",
                   "Image derivative of order (dx, dy) with a Sobel kernel (cv::Sobel): dst = scale * "
                   "derivative + delta. Kernel size 1 uses a 3x1 or 1x3 kernel without smoothing.")
      .in(kImageIn, type::Image, "Image, 8-bit, 16-bit or floating point, any channel count")
      .out(kImageOut, type::Image, "Derivative, same size and channel count, depth from 'depth'")
      .param(ParamSpec::integer("dx", 1, 0, 6).withDoc("Order of the x derivative (less than max(ksize, 3))"))
      .param(ParamSpec::integer("dy", 0, 0, 6).withDoc("Order of the y derivative (less than max(ksize, 3))"))
      .param(ParamSpec::integer("ksize", 3, 1, 7, 2).withDoc("Kernel size in pixels: 1, 3, 5 or 7"))
      .param(depthParam())
      .param(scaleParam())
      .param(deltaParam())
      .param(borderParam());
}

void Sobel::process(ProcessContext& ctx) {
  int depth = checkedDepth(ctx, kImageIn, param<int>("depth"));
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  int dx = param<int>("dx"), dy = param<int>("dy"), k = param<int>("ksize");
  if (dx + dy == 0) throw Error("dx and dy are both 0: choose at least one derivative order");
  int limit = std::max(k, 3);
  if (dx >= limit || dy >= limit)
    throw Error("derivative orders must be less than " + std::to_string(limit) + " with ksize " + std::to_string(k) +
                ", got dx " + std::to_string(dx) + ", dy " + std::to_string(dy));
  cv::Mat out;
  cv::Sobel(in, out, depth, dx, dy, k, param<double>("scale"), param<double>("delta"), kBorders[param<int>("border")]);
  ctx.out(kImageOut, std::move(out));
}

BlockInfo Scharr::describe() {
  return BlockInfo("Edges/Scharr",
                   "First x or y derivative with the 3x3 Scharr kernel (cv::Scharr), more rotation-accurate than "
                   "a 3x3 Sobel: dst = scale * derivative + delta.")
      .in(kImageIn, type::Image, "Image, 8-bit, 16-bit or floating point, any channel count")
      .out(kImageOut, type::Image, "Derivative, same size and channel count, depth from 'depth'")
      .param(ParamSpec::choice("direction", {"x", "y"})
                 .withDoc("Which derivative")
                 .withChoiceDocs({"d/dx (responds to vertical edges)", "d/dy (responds to horizontal edges)"}))
      .param(depthParam())
      .param(scaleParam())
      .param(deltaParam())
      .param(borderParam());
}

void Scharr::process(ProcessContext& ctx) {
  int depth = checkedDepth(ctx, kImageIn, param<int>("depth"));
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  bool x = param<int>("direction") == 0;
  cv::Mat out;
  cv::Scharr(in, out, depth, x ? 1 : 0, x ? 0 : 1, param<double>("scale"), param<double>("delta"),
             kBorders[param<int>("border")]);
  ctx.out(kImageOut, std::move(out));
}

BlockInfo Laplacian::describe() {
  return BlockInfo("Edges/Laplacian",
                   "Laplacian d2/dx2 + d2/dy2 of the image (cv::Laplacian), from Sobel second derivatives; "
                   "ksize 1 uses the 3x3 kernel [0 1 0; 1 -4 1; 0 1 0]. dst = scale * laplacian + delta.")
      .in(kImageIn, type::Image, "Image, 8-bit, 16-bit or floating point, any channel count")
      .out(kImageOut, type::Image, "Laplacian, same size and channel count, depth from 'depth'")
      .param(ParamSpec::integer("ksize", 1, 1, 31, 2).withDoc("Aperture in pixels (odd, 1 to 31)"))
      .param(depthParam())
      .param(scaleParam())
      .param(deltaParam())
      .param(borderParam());
}

void Laplacian::process(ProcessContext& ctx) {
  int depth = checkedDepth(ctx, kImageIn, param<int>("depth"));
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  cv::Mat out;
  cv::Laplacian(in, out, depth, param<int>("ksize"), param<double>("scale"), param<double>("delta"),
                kBorders[param<int>("border")]);
  ctx.out(kImageOut, std::move(out));
}

}  // namespace inet::segmentation
