#include "StereoCommon.h"

#include <cmath>
#include <limits>

namespace inet::stereo {

cv::Mat rawToPixels(const cv::Mat& raw, int minDisparity) {
  cv::Mat out(raw.size(), CV_32FC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int lowest = minDisparity * static_cast<int>(kDispScale);
  const float scale = static_cast<float>(1.0 / kDispScale);
  for (int y = 0; y < raw.rows; ++y) {
    const short* s = raw.ptr<short>(y);
    float* d = out.ptr<float>(y);
    for (int x = 0; x < raw.cols; ++x) d[x] = s[x] < lowest ? nan : static_cast<float>(s[x]) * scale;
  }
  return out;
}

void requirePair(const ProcessContext& ctx, int l, int r, std::initializer_list<int> channels,
                 const std::string& expected) {
  requireImage(ctx, l);
  requireImage(ctx, r);
  requireDepth(ctx, l, {CV_8U}, expected);
  requireChannels(ctx, l, channels, expected);
  requireDepth(ctx, r, {CV_8U}, expected);
  requireChannels(ctx, r, channels, expected);
  requireSameSizeAndType(ctx, l, r);
}

const cv::Mat& requireDisparity(const ProcessContext& ctx, int i) {
  const cv::Mat& d = requireImage(ctx, i);
  requireType(ctx, i, CV_32FC1,
              "a disparity in pixels as the matchers' 'disparity' output gives it (for a raw CV_16S map "
              "use Stereo/SpeckleFilter or Stereo/WLSFilter, whose 'disparity' output is in pixels)");
  return d;
}

const cv::Mat& requireRawDisparity(const ProcessContext& ctx, int i) {
  const cv::Mat& d = requireImage(ctx, i);
  requireType(ctx, i, CV_16SC1, "the raw fixed-point disparity (pixels x 16) of a matcher's 'raw' output");
  return d;
}

cv::Matx44d requireQ(const ProcessContext& ctx, int i) {
  const cv::Mat& q = ctx.in<cv::Mat>(i);
  const std::string name = "input '" + inputName(ctx, i) + "'";
  if (q.empty()) throw Error(name + " is an empty matrix; it must be the 4x4 reprojection matrix Q");
  if (q.rows != 4 || q.cols != 4 || q.channels() != 1 || (q.depth() != CV_32F && q.depth() != CV_64F))
    throw Error(name + " must be a 4x4 CV_64F or CV_32F reprojection matrix Q (as cv::stereoRectify gives it), got " +
                std::to_string(q.rows) + "x" + std::to_string(q.cols) + " " + cv::typeToString(q.type()));
  cv::Matx44d m;
  cv::Mat(q).convertTo(cv::Mat(4, 4, CV_64F, m.val), CV_64F);
  for (double v : m.val)
    if (!std::isfinite(v)) throw Error(name + " has a non-finite entry");
  return m;
}

cv::Matx44d qFromParams(double f, double baseline, double cx, double cy, double doffs) {
  return cv::Matx44d(1, 0, 0, -cx,  //
                     0, 1, 0, -cy,  //
                     0, 0, 0, f,    //
                     0, 0, 1.0 / baseline, doffs / baseline);
}

cv::Matx44d chooseQ(const ProcessContext& ctx, const Block& block, int qInput, cv::Size size) {
  if (ctx.has(qInput)) return requireQ(ctx, qInput);
  double cx = block.findParam("cx") ? block.param<double>("cx") : 0.0;
  double cy = block.findParam("cy") ? block.param<double>("cy") : 0.0;
  if (cx < 0) cx = (size.width - 1) / 2.0;
  if (cy < 0) cy = (size.height - 1) / 2.0;
  return qFromParams(block.param<double>("focalLength"), block.param<double>("baseline"), cx, cy,
                     block.param<double>("doffs"));
}

BlockInfo&& withQParams(BlockInfo&& info, bool principalPoint) {
  std::move(info)
      .param(ParamSpec::real("focalLength", 1000, 0.001, 1000000, 1)
                 .withDoc("Focal length of the rectified cameras in pixels, 0.001 to 1000000 (used when 'Q' is "
                          "not linked)"))
      .param(ParamSpec::real("baseline", 0.1, 0.000001, 1000000, 0.01)
                 .withDoc("Distance between the two camera centres, 0.000001 to 1000000, in the unit the "
                          "depths are wanted in (e.g. metres; used when 'Q' is not linked)"))
      .param(ParamSpec::real("doffs", 0, -100000, 100000, 1)
                 .withDoc("Disparity offset in pixels added to every disparity, -100000 to 100000: the "
                          "difference of the two principal points' x (0 for cv::stereoRectify's "
                          "zero-disparity setting; used when 'Q' is not linked)"));
  if (principalPoint)
    std::move(info)
        .param(ParamSpec::real("cx", -1, -1, 1000000, 1)
                   .withDoc("Principal point x of the left camera in pixels, -1 to 1000000; -1 = the image "
                            "centre (used when 'Q' is not linked)"))
        .param(ParamSpec::real("cy", -1, -1, 1000000, 1)
                   .withDoc("Principal point y of the left camera in pixels, -1 to 1000000; -1 = the image "
                            "centre (used when 'Q' is not linked)"));
  return std::move(info);
}

void requireWideEnough(cv::Size size, int minDisparity, int numDisparities, int blockSize) {
  if (size.width <= numDisparities + std::max(minDisparity, 0) + blockSize / 2)
    throw Error("the images are " + std::to_string(size.width) + " pixels wide, too narrow for 'numDisparities' " +
                std::to_string(numDisparities) + " with 'minDisparity' " + std::to_string(minDisparity) +
                ": lower 'numDisparities' or use larger images");
  if (size.height < blockSize || size.width < blockSize)
    throw Error("the images (" + std::to_string(size.width) + "x" + std::to_string(size.height) +
                ") are smaller than 'blockSize' " + std::to_string(blockSize));
}

}  // namespace inet::stereo
