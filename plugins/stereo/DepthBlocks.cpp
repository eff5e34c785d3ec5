// Stereo/DisparityToDepth and Stereo/DepthColorMap.

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "StereoBlocks.h"
#include "StereoCommon.h"

namespace inet::stereo {

namespace {

const char* kQDoc =
    "Optional 4x4 reprojection matrix Q (cv::stereoRectify's, CV_64F or CV_32F); when linked it replaces "
    "the focalLength, baseline and doffs parameters";

struct ColorMapChoice {
  const char* name;
  int code;
};
const ColorMapChoice kMaps[] = {
    {"jet", cv::COLORMAP_JET},         {"turbo", cv::COLORMAP_TURBO},   {"viridis", cv::COLORMAP_VIRIDIS},
    {"magma", cv::COLORMAP_MAGMA},     {"inferno", cv::COLORMAP_INFERNO}, {"plasma", cv::COLORMAP_PLASMA},
    {"hot", cv::COLORMAP_HOT},         {"rainbow", cv::COLORMAP_RAINBOW}, {"bone", cv::COLORMAP_BONE},
    {"ocean", cv::COLORMAP_OCEAN},     {"parula", cv::COLORMAP_PARULA},   {"cividis", cv::COLORMAP_CIVIDIS},
};

}  // namespace

BlockInfo DisparityToDepth::describe() {
  return withQParams(
      BlockInfo("Stereo/DisparityToDepth",
                "Depth of each pixel from its disparity: Z = focalLength x baseline / (d + doffs), or with a "
                "reprojection matrix Q, Z = Q[2][3] / (Q[3][2] d + Q[3][3]) as cv::reprojectImageTo3D computes "
                "it. Invalid disparities (NaN) and points that would lie at or behind the camera (Z <= 0 or "
                "infinite) give NaN.")
          .in(kDisparity, type::Image, "Disparity in pixels, CV_32FC1 (a matcher's 'disparity' output; NaN = invalid)")
          .in(kQ, type::Matrix, kQDoc, true)
          .out(kDepth, type::Image, "Depth along the optical axis, CV_32FC1, in the unit of 'baseline' (or of Q); NaN "
                                     "where unknown"),
      false);
}

void DisparityToDepth::process(ProcessContext& ctx) {
  const cv::Mat& disp = requireDisparity(ctx, kDisparity);
  const cv::Matx44d q = chooseQ(ctx, *this, kQ, disp.size());
  const double a = q(3, 2), b = q(3, 3), f = q(2, 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::Mat depth(disp.size(), CV_32FC1);
  for (int y = 0; y < disp.rows; ++y) {
    const float* d = disp.ptr<float>(y);
    float* z = depth.ptr<float>(y);
    for (int x = 0; x < disp.cols; ++x) {
      const double w = a * d[x] + b;
      const double zz = f / w;
      z[x] = (std::isfinite(d[x]) && w != 0 && std::isfinite(zz) && zz > 0) ? static_cast<float>(zz) : nan;
    }
  }
  ctx.out(kDepth, std::move(depth));
}

BlockInfo DepthColorMap::describe() {
  std::vector<std::string> names;
  for (const auto& m : kMaps) names.emplace_back(m.name);
  return BlockInfo("Stereo/DepthColorMap",
                   "Shows a depth or disparity map in false colour (cv::applyColorMap): values are scaled "
                   "linearly from [min, max] to the 256 colours of the map (values outside are clipped to its "
                   "ends); invalid pixels (NaN or infinite) are black. The range is either the valid pixels' own "
                   "minimum and maximum ('autoRange') or fixed.")
      .in(kImageIn, type::Image, "Single-channel depth or disparity map: CV_32F or CV_64F (NaN = invalid), or 8-bit, "
                                "16-bit unsigned or signed")
      .out(kImageOut, type::Image, "False-colour image, CV_8UC3 (BGR), the size of the input")
      .out(kMin, type::Double, "The value shown with the map's first colour (image units)")
      .out(kMax, type::Double, "The value shown with the map's last colour (image units)")
      .param(ParamSpec::choice("colormap", names, "jet").withDoc("The colour map (OpenCV's COLORMAP_*)"))
      .param(ParamSpec::boolean("autoRange", true)
                 .withDoc("true: scale from the smallest to the largest valid value; false: use 'min' and 'max'"))
      .param(ParamSpec::real("min", 0, -1e9, 1e9, 1).withDoc("Value shown with the first colour when 'autoRange' is "
                                                            "false (image units)"))
      .param(ParamSpec::real("max", 255, -1e9, 1e9, 1)
                 .withDoc("Value shown with the last colour when 'autoRange' is false (image units); must "
                          "exceed 'min'"))
      .param(ParamSpec::boolean("invert", false)
                 .withDoc("Reverse the map: small values get the last colour (e.g. near depths red with jet)"));
}

void DepthColorMap::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImageIn);
  requireChannels(ctx, kImageIn, {1}, "a single-channel depth or disparity map");
  requireDepth(ctx, kImageIn, {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F}, "8-bit, 16-bit or float single-channel");
  cv::Mat f;
  if (in.depth() == CV_32F)
    f = in;
  else
    in.convertTo(f, CV_32F);
  cv::Mat valid(f.size(), CV_8UC1);
  for (int y = 0; y < f.rows; ++y) {
    const float* s = f.ptr<float>(y);
    uchar* m = valid.ptr<uchar>(y);
    for (int x = 0; x < f.cols; ++x) m[x] = std::isfinite(s[x]) ? 255 : 0;
  }
  double lo = 0, hi = 0;
  if (param<bool>("autoRange")) {
    if (cv::countNonZero(valid) > 0) cv::minMaxLoc(f, &lo, &hi, nullptr, nullptr, valid);
  } else {
    lo = param<double>("min");
    hi = param<double>("max");
    if (!(hi > lo))
      throw Error("parameter 'max' (" + std::to_string(hi) + ") must be greater than 'min' (" + std::to_string(lo) +
                  ")");
  }
  const double alpha = hi > lo ? 255.0 / (hi - lo) : 0.0;
  cv::Mat u8;
  f.convertTo(u8, CV_8U, alpha, -lo * alpha);
  if (param<bool>("invert")) cv::subtract(cv::Scalar::all(255), u8, u8);
  cv::Mat colour;
  cv::applyColorMap(u8, colour, kMaps[param<int>("colormap")].code);
  colour.setTo(cv::Scalar::all(0), ~valid);
  ctx.out(kImageOut, std::move(colour));
  ctx.out(kMin, lo);
  ctx.out(kMax, hi);
}

}  // namespace inet::stereo
