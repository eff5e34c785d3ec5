#include "ViewBlocks.h"

#include <opencv2/imgproc.hpp>

namespace inet::viz {

namespace {
struct Map {
  const char* name;
  int code;
};
const Map kMaps[] = {
    {"autumn", cv::COLORMAP_AUTUMN},     {"bone", cv::COLORMAP_BONE},
    {"jet", cv::COLORMAP_JET},           {"winter", cv::COLORMAP_WINTER},
    {"rainbow", cv::COLORMAP_RAINBOW},   {"ocean", cv::COLORMAP_OCEAN},
    {"summer", cv::COLORMAP_SUMMER},     {"spring", cv::COLORMAP_SPRING},
    {"cool", cv::COLORMAP_COOL},         {"hsv", cv::COLORMAP_HSV},
    {"pink", cv::COLORMAP_PINK},         {"hot", cv::COLORMAP_HOT},
    {"parula", cv::COLORMAP_PARULA},     {"magma", cv::COLORMAP_MAGMA},
    {"inferno", cv::COLORMAP_INFERNO},   {"plasma", cv::COLORMAP_PLASMA},
    {"viridis", cv::COLORMAP_VIRIDIS},   {"cividis", cv::COLORMAP_CIVIDIS},
    {"twilight", cv::COLORMAP_TWILIGHT}, {"twilight_shifted", cv::COLORMAP_TWILIGHT_SHIFTED},
    {"turbo", cv::COLORMAP_TURBO},       {"deepgreen", cv::COLORMAP_DEEPGREEN},
};
}  // namespace

BlockInfo ColorMap::describe() {
  std::vector<std::string> names;
  for (const auto& m : kMaps) names.emplace_back(m.name);
  return BlockInfo("View/ColorMap",
                   "Shows intensities in false colour (cv::applyColorMap), e.g. a depth map, a distance transform "
                   "or a difference image. 8-bit images are mapped as they are; 16-bit and float images are first "
                   "scaled to 0..255, by their own minimum and maximum or by a given range.")
      .in(kImage, type::Image,
          "8-bit gray or BGR image (BGR is mapped by its gray level), or a single-channel "
          "image of another depth")
      .out(kResult, type::Image, "BGR false-colour image")
      .param(ParamSpec::choice("map", names, "jet").withDoc("Colour map, as OpenCV's COLORMAP_* tables"))
      .param(ParamSpec::choice("scaling", {"minmax", "range"})
                 .withDoc("How images that are not 8-bit are brought to 0..255")
                 .withChoiceDocs({"the image's minimum becomes 0 and its maximum 255",
                                  "'low' becomes 0 and 'high' 255; values outside are clipped"}))
      .param(ParamSpec::real("low", 0, -1e12, 1e12, 1).withDoc("Value shown as 0 with scaling 'range' (image units)"))
      .param(ParamSpec::real("high", 1, -1e12, 1e12, 1)
                 .withDoc("Value shown as 255 with scaling 'range' (image units); must exceed 'low'"))
      .flag(DesignerOnly);
}

void ColorMap::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  if (in.empty()) throw Error("input 'image' is empty");
  cv::Mat eight;
  if (in.depth() == CV_8U) {
    if (in.channels() != 1 && in.channels() != 3)
      throw Error("input 'image' must be 8-bit gray or BGR, got " + cv::typeToString(in.type()));
    eight = in;
  } else {
    if (in.channels() != 1)
      throw Error("input 'image' of depth " + cv::typeToString(in.type()) +
                  " must be single-channel to be scaled to 8 bits");
    if (param<int>("scaling") == 0) {
      cv::normalize(in, eight, 0, 255, cv::NORM_MINMAX, CV_8U);
    } else {
      double lo = param<double>("low"), hi = param<double>("high");
      if (!(hi > lo))
        throw Error("parameter 'high' (" + std::to_string(hi) + ") must be greater than 'low' (" + std::to_string(lo) +
                    ")");
      double a = 255.0 / (hi - lo);
      in.convertTo(eight, CV_8U, a, -lo * a);
    }
  }
  cv::Mat out;
  cv::applyColorMap(eight, out, kMaps[param<int>("map")].code);
  ctx.out(kResult, std::move(out));
}

BlockInfo SideBySide::describe() {
  return BlockInfo("View/SideBySide",
                   "Puts two images next to each other, e.g. before and after a filter. The right image is scaled "
                   "to the left one's height, keeping its aspect ratio; gray and BGRA images become BGR.")
      .in(kLeft, type::Image, "Left image, 8-bit gray, BGR or BGRA")
      .in(kRight, type::Image, "Right image, 8-bit gray, BGR or BGRA")
      .out(kImage, type::Image, "BGR image: left, then right, at the left image's height")
      .flag(DesignerOnly);
}

void SideBySide::process(ProcessContext& ctx) {
  cv::Mat left = asBgr(ctx, kLeft), right = asBgr(ctx, kRight);
  if (right.rows != left.rows) {
    int w = std::max(1, cvRound(right.cols * static_cast<double>(left.rows) / right.rows));
    cv::Mat scaled;
    cv::resize(right, scaled, cv::Size(w, left.rows), 0, 0, right.rows > left.rows ? cv::INTER_AREA : cv::INTER_LINEAR);
    right = scaled;
  }
  cv::Mat out;
  cv::hconcat(left, right, out);
  ctx.out(kImage, std::move(out));
}

BlockInfo Overlay::describe() {
  return BlockInfo("View/Overlay",
                   "Tints the pixels of a mask over an image: where the mask is non-zero the result is "
                   "(1 - alpha) image + alpha colour; elsewhere the image is unchanged. Shows a segmentation on "
                   "its source.")
      .in(kImage, type::Image, "Image, 8-bit gray, BGR or BGRA (not modified)")
      .in(kMask, type::Image, "8-bit single-channel mask of the image's size; non-zero pixels are tinted")
      .out(kResult, type::Image, "BGR copy of the image with the mask tinted")
      .param(colorSpec("color", "#ff0000", "Tint colour"))
      .param(ParamSpec::real("alpha", 0.5, 0, 1, 0.05).withDoc("Opacity of the tint, 0 (none) to 1 (solid colour)"))
      .flag(DesignerOnly);
}

void Overlay::process(ProcessContext& ctx) {
  const cv::Mat& img = input8u(ctx, kImage);
  const cv::Mat& mask = ctx.in<cv::Mat>(kMask);
  if (mask.empty()) throw Error("input 'mask' is empty");
  if (mask.type() != CV_8UC1)
    throw Error("input 'mask' must be 8-bit single-channel, got " + cv::typeToString(mask.type()));
  if (mask.size() != img.size())
    throw Error("input 'mask' is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                " but input 'image' is " + std::to_string(img.cols) + "x" + std::to_string(img.rows));
  cv::Scalar color = colorParam(*this, "color");
  cv::Mat bgr = asBgr(ctx, kImage);
  cv::Mat out = bgr.data == img.data ? bgr.clone() : bgr;  // never the input's pixels
  double alpha = param<double>("alpha");
  cv::Mat blend;
  cv::addWeighted(bgr, 1 - alpha, cv::Mat(bgr.size(), CV_8UC3, color), alpha, 0, blend);
  blend.copyTo(out, mask);
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::viz
