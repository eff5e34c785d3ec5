// Stereo/WLSFilter and Stereo/SpeckleFilter: post-filters of a raw disparity map.

#include "StereoBlocks.h"
#include "StereoCommon.h"

namespace inet::stereo {

BlockInfo WlsFilter::describe() {
  return BlockInfo("Stereo/WLSFilter",
                   "Edge-aware smoothing of a disparity map guided by the left image "
                   "(cv::ximgproc::DisparityWLSFilter, weighted least squares): disparities are smoothed within "
                   "regions of similar colour and kept sharp at image edges, and holes are filled from their "
                   "neighbours. With the right view's disparity linked ('rightRaw', from a matcher with "
                   "'rightView' on), each pixel is weighted by its left-right consistency, which keeps "
                   "mismatches and invalid pixels from spreading; without it the whole map is smoothed as it is.")
      .in(kRawIn, type::Image, "Raw disparity of the left view, CV_16SC1 in 1/16 pixel (a matcher's 'raw' output)")
      .in(kGuide, type::Image, "Left image the disparity was computed for, 8-bit gray or BGR, the same size")
      .in(kRightRaw, type::Image,
          "Optional raw disparity of the right view, CV_16SC1, the same size (a matcher's 'rightRaw' output)", true)
      .out(kDisparity, type::Image,
           "Filtered disparity in pixels, CV_32FC1; NaN where the filtered value is below 'minDisparity'")
      .out(kRawOut, type::Image, "Filtered disparity, CV_16SC1 in 1/16 pixel")
      .out(kConfidence, type::Image,
           "With 'rightRaw': the confidence of each input disparity, CV_32FC1 from 0 (none) to 255 (full); an "
           "empty image otherwise")
      .param(ParamSpec::real("lambda", 8000, 0, 1000000, 100)
                 .withDoc("Strength of the smoothing, 0 to 1000000 (8000 is usual); larger follows the guide's "
                          "edges more closely"))
      .param(ParamSpec::real("sigmaColor", 1.5, 0.01, 10, 0.1)
                 .withDoc("How sensitive the smoothing is to colour differences of the guide, 0.01 to 10 "
                          "(0.8 to 2 is usual); small values stop at weak edges"))
      .param(ParamSpec::integer("lrcThresh", 24, 0, 1024)
                 .withDoc("With 'rightRaw': left and right disparities further apart than this (1/16 pixel, 0 "
                          "to 1024) get no confidence"))
      .param(ParamSpec::integer("depthDiscontinuityRadius", 7, 1, 255)
                 .withDoc("With 'rightRaw': radius in pixels (1 to 255) around depth jumps where confidence is "
                          "lowered; about a third of the matcher's block size"))
      .param(ParamSpec::integer("minDisparity", 0, -1024, 1024)
                 .withDoc("Filtered disparities below this (pixels) are invalid (NaN) in 'disparity', -1024 "
                          "to 1024; use the matcher's minDisparity"));
}

void WlsFilter::process(ProcessContext& ctx) {
  const cv::Mat& raw = requireRawDisparity(ctx, kRawIn);
  const cv::Mat& guide = requireImage(ctx, kGuide);
  requireDepth(ctx, kGuide, {CV_8U}, "8-bit gray or BGR");
  requireChannels(ctx, kGuide, {1, 3}, "8-bit gray or BGR");
  requireSameSize(ctx, kRawIn, kGuide);
  cv::Mat right;
  if (ctx.has(kRightRaw)) {
    if (ctx.in<cv::Mat>(kRightRaw).empty())
      throw Error("input 'rightRaw' is empty: turn on 'rightView' of the matcher that feeds it");
    right = requireRawDisparity(ctx, kRightRaw);
    requireSameSize(ctx, kRawIn, kRightRaw);
  }
  const bool confidence = !right.empty();
  if (!wls_ || confidence != withConfidence_) {
    wls_ = cv::ximgproc::createDisparityWLSFilterGeneric(confidence);
    withConfidence_ = confidence;
  }
  wls_->setLambda(param<double>("lambda"));
  wls_->setSigmaColor(param<double>("sigmaColor"));
  wls_->setLRCthresh(param<int>("lrcThresh"));
  wls_->setDepthDiscontinuityRadius(param<int>("depthDiscontinuityRadius"));
  cv::Mat filtered;
  wls_->filter(raw, guide, filtered, right, cv::Rect(0, 0, raw.cols, raw.rows));
  ctx.out(kDisparity, rawToPixels(filtered, param<int>("minDisparity")));
  ctx.out(kRawOut, std::move(filtered));
  ctx.out(kConfidence, confidence ? wls_->getConfidenceMap().clone() : cv::Mat());
}

BlockInfo SpeckleFilter::describe() {
  return BlockInfo("Stereo/SpeckleFilter",
                   "Removes speckles from a disparity map (cv::filterSpeckles): connected blobs of similar "
                   "disparity smaller than 'maxSpeckleSize' pixels are isolated mismatches and are marked "
                   "invalid.")
      .in(kRawIn, type::Image, "Raw disparity, CV_16SC1 in 1/16 pixel (a matcher's 'raw' output)")
      .out(kDisparity, type::Image, "Filtered disparity in pixels, CV_32FC1; NaN where invalid")
      .out(kRawOut, type::Image, "Filtered disparity, CV_16SC1; removed pixels hold 16 x (minDisparity - 1)")
      .param(ParamSpec::integer("maxSpeckleSize", 100, 0, 1000000)
                 .withDoc("Blobs of at most this many pixels are removed, 0 to 1000000 (0 removes nothing)"))
      .param(ParamSpec::real("maxDiff", 1, 0, 1024, 0.0625)
                 .withDoc("Neighbours whose disparities differ by at most this many pixels belong to one "
                          "blob, 0 to 1024"))
      .param(ParamSpec::integer("minDisparity", 0, -1024, 1024)
                 .withDoc("The matcher's minDisparity, -1024 to 1024: raw values below 16 x minDisparity are "
                          "invalid, and removed pixels get 16 x (minDisparity - 1)"));
}

void SpeckleFilter::process(ProcessContext& ctx) {
  const cv::Mat& raw = requireRawDisparity(ctx, kRawIn);
  const int minD = param<int>("minDisparity");
  cv::Mat out = raw.clone();  // filterSpeckles works in place; inputs are never written
  cv::filterSpeckles(out, (minD - 1) * kDispScale, param<int>("maxSpeckleSize"), param<double>("maxDiff") * kDispScale);
  ctx.out(kDisparity, rawToPixels(out, minD));
  ctx.out(kRawOut, std::move(out));
}

}  // namespace inet::stereo
