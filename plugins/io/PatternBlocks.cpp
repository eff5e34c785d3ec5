#include "PatternBlocks.h"

#include <opencv2/core.hpp>

namespace inet::io {

namespace {
const int kTypes[] = {CV_8UC1, CV_8UC3, CV_16UC1, CV_32FC1, CV_32FC3};
const char* kTypeNames[] = {"gray8", "bgr8", "gray16", "gray32f", "bgr32f"};
const char* kTypeDocs[] = {"8-bit gray", "8-bit BGR", "16-bit gray", "32-bit float gray", "32-bit float BGR"};
ParamSpec typeParam() {
  return ParamSpec::choice("type", std::vector<std::string>(kTypeNames, kTypeNames + 5), "bgr8")
      .withDoc("Pixel type of the image")
      .withChoiceDocs(std::vector<std::string>(kTypeDocs, kTypeDocs + 5));
}
}  // namespace

BlockInfo ConstantImage::describe() {
  return BlockInfo("IO/ConstantImage", "An image of one colour: a blank canvas, a mask of ones, a test input.")
      .out(kImage, type::Image, "The image")
      .param(ParamSpec::integer("width", 640, 1, 16384).withDoc("Width in pixels"))
      .param(ParamSpec::integer("height", 480, 1, 16384).withDoc("Height in pixels"))
      .param(typeParam())
      .param(ParamSpec::real("v0", 0, -1e9, 1e9, 1).withDoc("Value of channel 0 (blue, or gray)"))
      .param(ParamSpec::real("v1", 0, -1e9, 1e9, 1).withDoc("Value of channel 1 (green)"))
      .param(ParamSpec::real("v2", 0, -1e9, 1e9, 1).withDoc("Value of channel 2 (red)"))
      .flag(Source);
}

void ConstantImage::process(ProcessContext& ctx) {
  cv::Mat m(param<int>("height"), param<int>("width"), kTypes[param<int>("type")],
            cv::Scalar(param<double>("v0"), param<double>("v1"), param<double>("v2")));
  ctx.out(kImage, std::move(m));
}

BlockInfo TestPattern::describe() {
  return BlockInfo("IO/TestPattern",
                   "Test images: a checkerboard (black and white squares, like a calibration board), uniform noise "
                   "with a fixed seed, or a horizontal gradient from black to white.")
      .out(kImage, type::Image, "The pattern, 8-bit")
      .param(ParamSpec::choice("pattern", {"checkerboard", "noise", "gradient"})
                 .withDoc("What to draw")
                 .withChoiceDocs({"squares of 'square' pixels, the top-left one black",
                                  "uniform random values 0..255 per pixel and channel", "0 at the left to 255 at the right"}))
      .param(ParamSpec::integer("width", 640, 1, 16384).withDoc("Width in pixels"))
      .param(ParamSpec::integer("height", 480, 1, 16384).withDoc("Height in pixels"))
      .param(ParamSpec::integer("square", 40, 1, 4096).withDoc("Checkerboard square size in pixels"))
      .param(ParamSpec::integer("seed", 1, 0, 2147483647).withDoc("Noise seed: the same seed gives the same image"))
      .param(ParamSpec::boolean("color", false).withDoc("3-channel BGR instead of gray"))
      .flag(Source);
}

void TestPattern::process(ProcessContext& ctx) {
  int w = param<int>("width"), h = param<int>("height");
  cv::Mat m(h, w, CV_8UC1);
  switch (param<int>("pattern")) {
    case 0: {
      int s = param<int>("square");
      for (int r = 0; r < h; ++r) {
        auto* row = m.ptr<uchar>(r);
        for (int c = 0; c < w; ++c) row[c] = ((r / s + c / s) % 2) ? 255 : 0;
      }
      break;
    }
    case 1: {
      cv::RNG rng(static_cast<std::uint64_t>(param<std::int64_t>("seed")));
      if (param<bool>("color")) {
        cv::Mat c(h, w, CV_8UC3);
        rng.fill(c, cv::RNG::UNIFORM, 0, 256);
        ctx.out(kImage, std::move(c));
        return;
      }
      rng.fill(m, cv::RNG::UNIFORM, 0, 256);
      break;
    }
    default:
      for (int c = 0; c < w; ++c) m.col(c).setTo(w > 1 ? (255 * c + (w - 1) / 2) / (w - 1) : 0);
  }
  if (param<bool>("color")) {
    cv::Mat c;
    cv::merge(std::vector<cv::Mat>{m, m, m}, c);
    ctx.out(kImage, std::move(c));
  } else {
    ctx.out(kImage, std::move(m));
  }
}

}  // namespace inet::io
