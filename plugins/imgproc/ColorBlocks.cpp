#include "ColorBlocks.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"

namespace inet::imgproc {

namespace {
struct Conversion {
  const char* name;
  int code;
  int channelsIn;  // 0: any
  const char* doc;
};
const Conversion kConversions[] = {
    {"bgr2gray", cv::COLOR_BGR2GRAY, 3, "BGR colour to gray (also accepts BGRA and gray)"},
    {"rgb2gray", cv::COLOR_RGB2GRAY, 3, "RGB colour to gray"},
    {"gray2bgr", cv::COLOR_GRAY2BGR, 1, "gray to 3-channel BGR"},
    {"bgr2rgb", cv::COLOR_BGR2RGB, 3, "swap red and blue"},
    {"bgr2hsv", cv::COLOR_BGR2HSV, 3, "BGR to HSV (H in 0..179 for 8-bit)"},
    {"hsv2bgr", cv::COLOR_HSV2BGR, 3, "HSV to BGR"},
    {"bgr2lab", cv::COLOR_BGR2Lab, 3, "BGR to CIE L*a*b*"},
    {"lab2bgr", cv::COLOR_Lab2BGR, 3, "CIE L*a*b* to BGR"},
    {"bgr2ycrcb", cv::COLOR_BGR2YCrCb, 3, "BGR to YCrCb"},
    {"ycrcb2bgr", cv::COLOR_YCrCb2BGR, 3, "YCrCb to BGR"},
    {"bgr2hls", cv::COLOR_BGR2HLS, 3, "BGR to HLS"},
    {"hls2bgr", cv::COLOR_HLS2BGR, 3, "HLS to BGR"},
    {"bgra2bgr", cv::COLOR_BGRA2BGR, 4, "drop the alpha channel"},
    {"bgr2bgra", cv::COLOR_BGR2BGRA, 3, "add an opaque alpha channel"},
};
}  // namespace

BlockInfo ConvertColor::describe() {
  std::vector<std::string> names, docs;
  for (const auto& c : kConversions) {
    names.emplace_back(c.name);
    docs.emplace_back(c.doc);
  }
  return BlockInfo("Color/ConvertColor", "Converts an image between colour spaces (cv::cvtColor).")
      .in(kImage, type::Image, "Input image, 8-bit, 16-bit or float")
      .out(kResult, type::Image, "Converted image")
      .param(ParamSpec::choice("conversion", names, "bgr2gray").withDoc("Which conversion").withChoiceDocs(docs));
}

void ConvertColor::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  const Conversion& c = kConversions[param<int>("conversion")];
  if (in.empty()) throw Error("input image is empty");
  if (in.depth() != CV_8U && in.depth() != CV_16U && in.depth() != CV_32F)
    throw Error("input 'image' must be 8-bit, 16-bit unsigned or 32-bit float, got " + cv::typeToString(in.type()) +
                " (convert it with Arithmetic/ConvertDepth)");
  // OpenCV's HSV, HLS and L*a*b* conversions have no 16-bit version.
  static const int kNo16Bit[] = {cv::COLOR_BGR2HSV, cv::COLOR_HSV2BGR, cv::COLOR_BGR2Lab,
                                 cv::COLOR_Lab2BGR, cv::COLOR_BGR2HLS, cv::COLOR_HLS2BGR};
  if (in.depth() == CV_16U && std::find(std::begin(kNo16Bit), std::end(kNo16Bit), c.code) != std::end(kNo16Bit))
    throw Error(std::string("conversion ") + c.name + " needs an 8-bit or float image, got " +
                cv::typeToString(in.type()));
  cv::Mat out;
  if (c.code == cv::COLOR_BGR2GRAY && in.channels() == 1) {
    out = in;  // already gray: share, do not copy
  } else if (c.code == cv::COLOR_BGR2GRAY && in.channels() == 4) {
    cv::cvtColor(in, out, cv::COLOR_BGRA2GRAY);
  } else {
    if (c.channelsIn && in.channels() != c.channelsIn)
      throw Error(std::string("conversion ") + c.name + " needs " + std::to_string(c.channelsIn) +
                  "-channel input, got " + std::to_string(in.channels()) + " channels");
    cv::cvtColor(in, out, c.code);
  }
  ctx.out(kResult, std::move(out));
}

BlockInfo SplitChannels::describe() {
  return BlockInfo("Color/SplitChannels",
                   "Splits an image into its channels (cv::split): c0 is the first channel (blue of a BGR "
                   "image), c1 the second and so on. Outputs beyond the image's channel count stay empty.")
      .in(kImage, type::Image, "Image with 1 to 4 channels, any depth")
      .out(kC0, type::Image, "Channel 0, single-channel, same size and depth")
      .out(kC1, type::Image, "Channel 1 (empty for a 1-channel image)")
      .out(kC2, type::Image, "Channel 2 (empty for fewer than 3 channels)")
      .out(kC3, type::Image, "Channel 3, alpha of BGRA (empty for fewer than 4 channels)");
}

void SplitChannels::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  if (in.channels() == 1) {
    ctx.out(kC0, in);  // nothing to split: share the pixels
    return;
  }
  std::vector<cv::Mat> channels;
  cv::split(in, channels);
  const Out ports[] = {kC0, kC1, kC2, kC3};
  for (std::size_t c = 0; c < channels.size(); ++c) ctx.out(ports[c], std::move(channels[c]));
}

BlockInfo MergeChannels::describe() {
  return BlockInfo("Color/MergeChannels",
                   "Merges single-channel images into one multi-channel image (cv::merge), c0 first. Link "
                   "c0 and then c1, c2, c3 in order; the number of linked inputs is the channel count.")
      .in(kC0, type::Image, "Channel 0 (blue of a BGR image), single-channel")
      .in(kC1, type::Image, "Channel 1, same size and depth as c0", true)
      .in(kC2, type::Image, "Channel 2, same size and depth as c0", true)
      .in(kC3, type::Image, "Channel 3 (alpha of BGRA), same size and depth as c0", true)
      .out(kImage, type::Image, "Image with as many channels as linked inputs");
}

void MergeChannels::run(ProcessContext& ctx) {
  const In ports[] = {kC0, kC1, kC2, kC3};
  std::vector<cv::Mat> channels;
  for (int i = 0; i < 4; ++i) {
    if (i > 0 && !ctx.has(ports[i])) {
      for (int j = i + 1; j < 4; ++j)
        if (ctx.has(ports[j]))
          throw Error("input '" + inputName(ctx, ports[j]) + "' has a value but '" + inputName(ctx, ports[i]) +
                      "' has none; link the channels in order");
      break;
    }
    const cv::Mat& c = requireImage(ctx, ports[i]);
    requireChannels(ctx, ports[i], {1});
    if (i > 0) requireSameSizeAndType(ctx, kC0, ports[i]);
    channels.push_back(c);
  }
  if (channels.size() == 1) {
    ctx.out(kImage, channels.front());
    return;
  }
  cv::Mat out;
  cv::merge(channels, out);
  ctx.out(kImage, std::move(out));
}

BlockInfo InRange::describe() {
  BlockInfo info("Color/InRange",
                 "Marks the pixels whose every channel lies within [low, high] (cv::inRange), e.g. a colour "
                 "range in HSV (for 8-bit HSV, hue is 0..179, saturation and value 0..255). Bounds beyond "
                 "the image's channel count are ignored.");
  std::move(info)
      .in(kImage, type::Image, "Image with 1 to 4 channels, any depth (often HSV from Color/ConvertColor)")
      .out(kMask, type::Image, "8-bit mask: 255 where every channel is within its range, else 0");
  for (int c = 0; c < 4; ++c) {
    std::string n = std::to_string(c);
    std::move(info)
        .param(ParamSpec::real("low" + n, 0, -1e9, 1e9, 1)
                   .withDoc("Lower bound of channel " + n + ", inclusive, in pixel units"))
        .param(ParamSpec::real("high" + n, 255, -1e9, 1e9, 1)
                   .withDoc("Upper bound of channel " + n + ", inclusive, in pixel units"));
  }
  return info;
}

void InRange::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  cv::Scalar low, high;
  for (int c = 0; c < 4; ++c) {
    low[c] = param<double>("low" + std::to_string(c));
    high[c] = param<double>("high" + std::to_string(c));
  }
  cv::Mat mask;
  cv::inRange(in, low, high, mask);
  ctx.out(kMask, std::move(mask));
}

BlockInfo EqualizeHist::describe() {
  return BlockInfo("Color/EqualizeHist",
                   "Spreads the gray levels of an 8-bit gray image over 0..255 so that its histogram becomes "
                   "flat, which raises the contrast (cv::equalizeHist). For colour, equalize the luminance "
                   "channel (e.g. Y of YCrCb) or use Color/CLAHE.")
      .in(kImage, type::Image, "8-bit single-channel image")
      .out(kResult, type::Image, "Equalized image, same size and type");
}

void EqualizeHist::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat out;
  cv::equalizeHist(in, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo Clahe::describe() {
  return BlockInfo("Color/CLAHE",
                   "Contrast-limited adaptive histogram equalization (cv::CLAHE): equalizes each tile of a "
                   "grid on its own, clipping the histogram to limit how much noise is amplified.")
      .in(kImage, type::Image, "8-bit or 16-bit single-channel image")
      .out(kResult, type::Image, "Equalized image, same size and type")
      .param(ParamSpec::real("clip", 2.0, 0, 1000, 0.1)
                 .withDoc("Clip limit, relative to a flat histogram (1 = no contrast gain); 0 disables clipping"))
      .param(ParamSpec::integer("tiles_x", 8, 1, 256).withDoc("Number of tiles across"))
      .param(ParamSpec::integer("tiles_y", 8, 1, 256).withDoc("Number of tiles down"));
}

void Clahe::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1});
  requireDepth(ctx, kImage, {CV_8U, CV_16U});
  cv::Size tiles(param<int>("tiles_x"), param<int>("tiles_y"));
  if (tiles.width > in.cols || tiles.height > in.rows)
    throw Error("a " + std::to_string(tiles.width) + "x" + std::to_string(tiles.height) + " tile grid does not fit a " +
                std::to_string(in.cols) + "x" + std::to_string(in.rows) + " image");
  cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(param<double>("clip"), tiles);
  cv::Mat out;
  clahe->apply(in, out);
  ctx.out(kResult, std::move(out));
}

BlockInfo GammaLut::describe() {
  return BlockInfo("Color/GammaLUT",
                   "Applies a gamma curve out = 255 * (in / 255)^gamma to every channel of an 8-bit image "
                   "through a look-up table (cv::LUT). A gamma below 1 brightens dark tones, above 1 darkens.")
      .in(kImage, type::Image, "8-bit image, 1 to 4 channels")
      .out(kResult, type::Image, "Corrected image, same size and type")
      .param(ParamSpec::real("gamma", 1.0, 0.01, 10, 0.01).withDoc("Exponent of the curve (> 0); 1 leaves the image"));
}

void GammaLut::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U});
  cv::Mat out;
  cv::LUT(in, gammaTable(param<double>("gamma")), out);
  ctx.out(kResult, std::move(out));
}

BlockInfo WhiteBalance::describe() {
  return BlockInfo("Color/WhiteBalance",
                   "Gray-world white balance: assumes the scene averages to gray and scales the blue, green "
                   "and red channels so that their means become equal (to the mean of the three). Removes "
                   "a colour cast of the illumination. An alpha channel is kept unchanged.")
      .in(kImage, type::Image, "BGR or BGRA image, 8-bit, 16-bit or 32-bit float")
      .out(kResult, type::Image, "Balanced image, same size and type (saturating)");
}

void WhiteBalance::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {3, 4});
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F});
  ctx.out(kResult, grayWorld(in));
}

}  // namespace inet::imgproc
