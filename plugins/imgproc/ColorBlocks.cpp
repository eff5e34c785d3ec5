#include "ColorBlocks.h"

#include <opencv2/imgproc.hpp>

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
      .in("image", type::Image, "Input image, 8-bit, 16-bit or float")
      .out("image", type::Image, "Converted image")
      .param(ParamSpec::choice("conversion", names, "bgr2gray").withDoc("Which conversion").withChoiceDocs(docs));
}

void ConvertColor::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(0);
  const Conversion& c = kConversions[param<int>("conversion")];
  if (in.empty()) throw Error("input image is empty");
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
  ctx.out(0, std::move(out));
}

}  // namespace inet::imgproc
