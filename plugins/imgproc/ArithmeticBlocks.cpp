#include "ArithmeticBlocks.h"

#include <opencv2/core.hpp>

namespace inet::imgproc {

namespace {
// The ports of the blocks built on binaryInfo().
constexpr In kA{0, "a"}, kB{1, "b"};
constexpr Out kResult{0, "image"};

// Two images of the same size and type in, one out.
BlockInfo binaryInfo(const char* type, const std::string& desc, const char* outDoc) {
  return BlockInfo(type, desc)
      .in(kA, type::Image, "First image, any depth and 1 to 4 channels")
      .in(kB, type::Image, "Second image, same size and type as 'a'")
      .out(kResult, type::Image, outDoc);
}

// Checks the inputs of a two-image block and returns them.
std::pair<const cv::Mat&, const cv::Mat&> twoImages(const ProcessContext& ctx) {
  const cv::Mat& a = requireImage(ctx, kA);
  const cv::Mat& b = requireImage(ctx, kB);
  requireSameSizeAndType(ctx, kA, kB);
  return {a, b};
}

const char* kSaturate =
    " Results outside the depth's range saturate (8-bit: 250 + 10 = 255, 5 - 10 = 0); integer results are "
    "rounded.";
}  // namespace

BlockInfo Add::describe() {
  return binaryInfo("Arithmetic/Add", std::string("Adds two images pixel by pixel: a + b (cv::add).") + kSaturate,
                    "a + b, same size and type");
}

void Add::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::add(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Subtract::describe() {
  return binaryInfo("Arithmetic/Subtract",
                    std::string("Subtracts one image from another pixel by pixel: a - b (cv::subtract).") + kSaturate,
                    "a - b, same size and type");
}

void Subtract::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::subtract(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo AbsDiff::describe() {
  return binaryInfo("Arithmetic/AbsDiff",
                    "The absolute difference of two images pixel by pixel: |a - b| (cv::absdiff); e.g. what "
                    "changed between two frames.",
                    "|a - b|, same size and type");
}

void AbsDiff::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::absdiff(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Multiply::describe() {
  return binaryInfo("Arithmetic/Multiply",
                    std::string("Multiplies two images pixel by pixel: scale * a * b (cv::multiply).") + kSaturate,
                    "scale * a * b, same size and type")
      .param(ParamSpec::real("scale", 1, -1e6, 1e6, 0.001)
                 .withDoc("Factor applied to the product (1/255 keeps two 8-bit images in 0..255)"));
}

void Multiply::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::multiply(a, b, out, param<double>("scale"));
  ctx.out(kResult, std::move(out));
}

BlockInfo AddWeighted::describe() {
  return binaryInfo("Arithmetic/AddWeighted",
                    std::string("Blends two images: alpha * a + beta * b + gamma (cv::addWeighted).") + kSaturate,
                    "alpha * a + beta * b + gamma, same size and type")
      .param(ParamSpec::real("alpha", 0.5, -1e6, 1e6, 0.01).withDoc("Weight of 'a'"))
      .param(ParamSpec::real("beta", 0.5, -1e6, 1e6, 0.01).withDoc("Weight of 'b'"))
      .param(ParamSpec::real("gamma", 0, -1e9, 1e9, 1).withDoc("Added to every pixel, in pixel units"));
}

void AddWeighted::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::addWeighted(a, param<double>("alpha"), b, param<double>("beta"), param<double>("gamma"), out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Min::describe() {
  return binaryInfo("Arithmetic/Min", "The smaller of two images, pixel by pixel and channel by channel (cv::min).",
                    "min(a, b), same size and type");
}

void Min::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::min(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Max::describe() {
  return binaryInfo("Arithmetic/Max", "The larger of two images, pixel by pixel and channel by channel (cv::max).",
                    "max(a, b), same size and type");
}

void Max::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::max(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Normalize::describe() {
  return BlockInfo("Arithmetic/Normalize",
                   "Scales and shifts an image's values (cv::normalize): with 'minmax' so that they span "
                   "[alpha, beta]; with a norm so that the image's norm becomes alpha. With a mask, only the "
                   "masked pixels are measured and written; the others are 0.")
      .in(kImage, type::Image, "Input image, any depth; one channel when a mask is linked with 'minmax'")
      .in(kMask, type::Image, "8-bit single-channel mask, same size: nonzero pixels take part", true)
      .out(kResult, type::Image, "Normalized image, same size, depth as 'depth' says")
      .param(ParamSpec::choice("norm", {"minmax", "inf", "l1", "l2"}, "minmax")
                 .withDoc("What is normalized")
                 .withChoiceDocs({"the range: min becomes alpha, max becomes beta", "the largest absolute value",
                                  "the sum of absolute values", "the square root of the sum of squares"}))
      .param(ParamSpec::real("alpha", 0, -1e9, 1e9, 1)
                 .withDoc("Lower end of the range ('minmax') or the norm's new value (the others)"))
      .param(ParamSpec::real("beta", 255, -1e9, 1e9, 1).withDoc("Upper end of the range ('minmax'; unused otherwise)"))
      .param(depthParam("depth", true, "same").withDoc("Depth of the output"));
}

void Normalize::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  static const int norms[] = {cv::NORM_MINMAX, cv::NORM_INF, cv::NORM_L1, cv::NORM_L2};
  int norm = norms[param<int>("norm")];
  cv::Mat mask;
  if (ctx.has(kMask)) {
    mask = requireImage(ctx, kMask);
    if (mask.type() != CV_8UC1)
      throw Error("input 'mask' must be 8-bit single-channel, got " + cv::typeToString(mask.type()));
    requireSameSize(ctx, kImage, kMask);
    if (norm == cv::NORM_MINMAX && in.channels() != 1)
      throw Error("'minmax' with a mask needs a single-channel image, got " + cv::typeToString(in.type()));
  }
  cv::Mat out;
  cv::normalize(in, out, param<double>("alpha"), param<double>("beta"), norm, depthFlag(*this, "depth"), mask);
  ctx.out(kResult, std::move(out));
}

BlockInfo ConvertDepth::describe() {
  return BlockInfo("Arithmetic/ConvertDepth",
                   "Converts an image to another depth, computing alpha * pixel + beta "
                   "(cv::Mat::convertTo); e.g. 8-bit to float in 0..1 with alpha = 1/255. Results saturate "
                   "to the target depth and are rounded for integer depths.")
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .out(kResult, type::Image, "Converted image, same size and channel count")
      .param(depthParam("depth", false, "32f").withDoc("Depth of the output"))
      .param(ParamSpec::real("alpha", 1, -1e9, 1e9, 0.001).withDoc("Factor applied to every pixel"))
      .param(ParamSpec::real("beta", 0, -1e9, 1e9, 1).withDoc("Added after scaling, in output units"));
}

void ConvertDepth::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  int depth = depthFlag(*this, "depth");
  double alpha = param<double>("alpha"), beta = param<double>("beta");
  if (depth == in.depth() && alpha == 1 && beta == 0) {
    ctx.out(kResult, in);  // nothing changes: share the pixels
    return;
  }
  cv::Mat out;
  in.convertTo(out, depth, alpha, beta);
  ctx.out(kResult, std::move(out));
}

BlockInfo ApplyMask::describe() {
  return BlockInfo("Arithmetic/ApplyMask",
                   "Keeps the pixels of an image where a mask is nonzero and sets the others to a "
                   "background value (cv::Mat::copyTo with a mask).")
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .in(kMask, type::Image,
          "8-bit mask, same size; single-channel, or as many channels as the image to mask each channel")
      .out(kResult, type::Image, "Masked image, same size and type")
      .param(ParamSpec::real("background", 0, -1e9, 1e9, 1)
                 .withDoc("Value (every channel) of the pixels outside the mask"));
}

void ApplyMask::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  const cv::Mat& mask = requireImage(ctx, kMask);
  requireDepth(ctx, kMask, {CV_8U});
  if (mask.channels() != 1 && mask.channels() != in.channels())
    throw Error("input 'mask' must have 1 channel or as many as 'image' (" + std::to_string(in.channels()) + "), got " +
                cv::typeToString(mask.type()));
  requireSameSize(ctx, kImage, kMask);
  cv::Mat out(in.size(), in.type(), cv::Scalar::all(param<double>("background")));
  in.copyTo(out, mask);
  ctx.out(kResult, std::move(out));
}

namespace {
const char* kBitwise = " Works on the bits of integer pixels; on a 0/255 mask it is the logical operation.";
}

BlockInfo BitwiseAnd::describe() {
  return binaryInfo(
      "Arithmetic/BitwiseAnd",
      std::string("Bitwise AND of two images (cv::bitwise_and), e.g. the intersection of two masks.") + kBitwise,
      "a AND b, same size and type");
}

void BitwiseAnd::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::bitwise_and(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo BitwiseOr::describe() {
  return binaryInfo("Arithmetic/BitwiseOr",
                    std::string("Bitwise OR of two images (cv::bitwise_or), e.g. the union of two masks.") + kBitwise,
                    "a OR b, same size and type");
}

void BitwiseOr::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::bitwise_or(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo BitwiseXor::describe() {
  return binaryInfo("Arithmetic/BitwiseXor",
                    std::string("Bitwise exclusive OR of two images (cv::bitwise_xor), e.g. where two masks "
                                "disagree.") +
                        kBitwise,
                    "a XOR b, same size and type");
}

void BitwiseXor::run(ProcessContext& ctx) {
  auto [a, b] = twoImages(ctx);
  cv::Mat out;
  cv::bitwise_xor(a, b, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo BitwiseNot::describe() {
  return BlockInfo("Arithmetic/BitwiseNot",
                   std::string("Inverts every bit of an image (cv::bitwise_not): 255 - pixel for 8-bit, so a "
                               "mask's foreground and background swap.") +
                       kBitwise)
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .out(kResult, type::Image, "NOT image, same size and type");
}

void BitwiseNot::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  cv::Mat out;
  cv::bitwise_not(in, out);
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::imgproc
