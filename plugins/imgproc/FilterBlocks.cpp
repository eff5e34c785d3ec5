#include "FilterBlocks.h"

#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"

namespace inet::imgproc {

BlockInfo GaussianBlur::describe() {
  return BlockInfo("Filter/GaussianBlur",
                   "Smooths an image with a Gaussian kernel (cv::GaussianBlur); a sigma of 0 derives it from "
                   "the kernel size.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count")
      .out(kResult, type::Image, "Smoothed image, same size and type")
      .param(ParamSpec::integer("ksize", 5, 1, 255, 2).withDoc("Kernel width and height in pixels (odd)"))
      .param(ParamSpec::real("sigma", 0, 0, 100, 0.1).withDoc("Standard deviation in pixels; 0 = from ksize"))
      .param(ParamSpec::choice("border", {"reflect101", "replicate", "reflect", "constant"})
                 .withDoc("How pixels outside the image are extrapolated"));
}

void GaussianBlur::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  int k = param<int>("ksize");
  double sigma = param<double>("sigma");
  static const int borders[] = {cv::BORDER_REFLECT_101, cv::BORDER_REPLICATE, cv::BORDER_REFLECT, cv::BORDER_CONSTANT};
  cv::Mat out;
  cv::GaussianBlur(in, out, cv::Size(k, k), sigma, sigma, borders[param<int>("border")]);
  ctx.out(kResult, std::move(out));
}

BlockInfo BoxFilter::describe() {
  return BlockInfo("Filter/BoxFilter",
                   "Averages (or sums) the pixels in a rectangle around each pixel (cv::boxFilter): the "
                   "fastest blur.")
      .in(kImage, type::Image, "Input image, any depth but 8S, any channel count")
      .out(kResult, type::Image, "Filtered image, same size and type")
      .param(ParamSpec::integer("ksize_x", 5, 1, 1001).withDoc("Kernel width in pixels"))
      .param(ParamSpec::integer("ksize_y", 5, 1, 1001).withDoc("Kernel height in pixels"))
      .param(ParamSpec::boolean("normalize", true)
                 .withDoc("Divide by the kernel area (the mean); off gives the sum, which saturates easily"))
      .param(borderParam(false, false));
}

void BoxFilter::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_16S, CV_32S, CV_32F, CV_64F});
  cv::Mat out;
  cv::boxFilter(in, out, -1, cv::Size(param<int>("ksize_x"), param<int>("ksize_y")), cv::Point(-1, -1),
                param<bool>("normalize"), borderFlag(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo MedianBlur::describe() {
  return BlockInfo("Filter/MedianBlur",
                   "Replaces each pixel by the median of the square around it (cv::medianBlur): removes "
                   "salt-and-pepper noise and keeps edges. Pixels outside the image repeat the edge.")
      .in(kImage, type::Image,
          "Image with 1, 3 or 4 channels; 8-bit, or for ksize 3 and 5 also 16-bit unsigned or 32-bit float")
      .out(kResult, type::Image, "Filtered image, same size and type")
      .param(ParamSpec::integer("ksize", 5, 1, 255, 2).withDoc("Side of the square in pixels (odd)"));
}

void MedianBlur::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  int k = param<int>("ksize");
  requireChannels(ctx, kImage, {1, 3, 4});
  if (k > 5 && in.depth() != CV_8U)
    throw Error("ksize " + std::to_string(k) + " needs an 8-bit image, got " + cv::typeToString(in.type()) +
                " (ksize 3 and 5 also take 16-bit unsigned and float)");
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F});
  cv::Mat out;
  cv::medianBlur(in, out, k);
  ctx.out(kResult, std::move(out));
}

BlockInfo Bilateral::describe() {
  return BlockInfo("Filter/Bilateral",
                   "Edge-preserving smoothing (cv::bilateralFilter): averages neighbours weighted both by "
                   "their distance and by how similar their value is, so edges stay sharp. Slow for large d.")
      .in(kImage, type::Image, "8-bit or 32-bit float image, 1 or 3 channels")
      .out(kResult, type::Image, "Filtered image, same size and type")
      .param(ParamSpec::integer("d", 9, 0, 51)
                 .withDoc("Diameter of the neighbourhood in pixels; 0 = derived from sigma_space"))
      .param(ParamSpec::real("sigma_color", 75, 0.01, 100000, 1)
                 .withDoc("How different values may be and still be mixed, in pixel units"))
      .param(ParamSpec::real("sigma_space", 75, 0.01, 1000, 1)
                 .withDoc("How far pixels may be and still be mixed, in pixels (when d is 0)"))
      .param(borderParam(false, false));
}

void Bilateral::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1, 3});
  requireDepth(ctx, kImage, {CV_8U, CV_32F});
  cv::Mat out;
  cv::bilateralFilter(in, out, param<int>("d"), param<double>("sigma_color"), param<double>("sigma_space"),
                      borderFlag(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo Filter2D::describe() {
  return BlockInfo("Filter/Filter2D",
                   "Correlates an image with a kernel given as a matrix (cv::filter2D): out(x, y) = sum of "
                   "kernel(i, j) * in(x + i - cx, y + j - cy) + delta, with (cx, cy) the kernel's centre. "
                   "Each channel is filtered on its own.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float, 1 to 4 channels")
      .in(kKernel, type::Matrix, "Single-channel kernel matrix, at most 255x255 (any depth; used as float)")
      .out(kResult, type::Image, "Filtered image, same size; depth as 'depth' says")
      .param(ParamSpec::choice("depth", {"same", "16s", "32f", "64f"}, "same")
                 .withDoc("Depth of the output; a wider one keeps negative or large results")
                 .withChoiceDocs({"the input's depth (saturating)", "16-bit signed, for 8-bit input",
                                  "32-bit float, for any input but 64-bit float",
                                  "64-bit float, for any input but 32-bit float"}))
      .param(ParamSpec::real("delta", 0, -1e9, 1e9, 1).withDoc("Added to every result, in output units"))
      .param(borderParam(false, false));
}

void Filter2D::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  const cv::Mat& kernel = requireImage(ctx, kKernel);
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F});
  if (kernel.channels() != 1 || kernel.rows > 255 || kernel.cols > 255)
    throw Error("input 'kernel' must be a single-channel matrix of at most 255x255, got " + describeMat(kernel));
  static const int depths[] = {-1, CV_16S, CV_32F, CV_64F};
  int depth = depths[param<int>("depth")];
  if ((depth == CV_16S && in.depth() != CV_8U) || (depth == CV_32F && in.depth() == CV_64F) ||
      (depth == CV_64F && in.depth() == CV_32F))
    throw Error("output depth '" + param<std::string>("depth") + "' does not take a " + cv::typeToString(in.type()) +
                " input");
  cv::Mat k = kernel;
  if (k.depth() != CV_32F && k.depth() != CV_64F) kernel.convertTo(k, CV_64F);
  cv::Mat out;
  cv::filter2D(in, out, depth, k, cv::Point(-1, -1), param<double>("delta"), borderFlag(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo Sharpen::describe() {
  return BlockInfo("Filter/Sharpen",
                   "Sharpens an image with the 3x3 kernel [0 -s 0; -s 1+4s -s; 0 -s 0] (cv::filter2D): "
                   "adds s times the negative Laplacian, which steepens edges. Results saturate.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float, 1 to 4 channels")
      .out(kResult, type::Image, "Sharpened image, same size and type")
      .param(ParamSpec::real("strength", 1, 0, 10, 0.1).withDoc("s, the weight of the Laplacian; 0 leaves the image"))
      .param(borderParam(false, false));
}

void Sharpen::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F});
  float s = static_cast<float>(param<double>("strength"));
  cv::Mat kernel = (cv::Mat_<float>(3, 3) << 0, -s, 0, -s, 1 + 4 * s, -s, 0, -s, 0);
  cv::Mat out;
  cv::filter2D(in, out, -1, kernel, cv::Point(-1, -1), 0, borderFlag(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo UnsharpMask::describe() {
  return BlockInfo("Filter/UnsharpMask",
                   "Unsharp masking: out = in + amount * (in - blur), with blur a Gaussian blur of the input "
                   "(cv::GaussianBlur, cv::addWeighted). Where |in - blur| is below 'threshold' the input is "
                   "kept, so flat, noisy areas are not sharpened.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count")
      .out(kResult, type::Image, "Sharpened image, same size and type (saturating)")
      .param(ParamSpec::real("sigma", 2, 0.1, 100, 0.1).withDoc("Standard deviation of the blur in pixels (> 0)"))
      .param(ParamSpec::real("amount", 1, 0, 20, 0.1).withDoc("How much of the detail (in - blur) is added"))
      .param(ParamSpec::real("threshold", 0, 0, 1e6, 1)
                 .withDoc("Smallest |in - blur| that is sharpened, in pixel units; 0 sharpens everywhere"));
}

void UnsharpMask::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  ctx.out(kResult, unsharpMask(in, param<double>("sigma"), param<double>("amount"), param<double>("threshold")));
}

}  // namespace inet::imgproc
