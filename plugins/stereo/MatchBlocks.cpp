// Stereo/BlockMatching and Stereo/SemiGlobalMatching.

#include "StereoBlocks.h"
#include "StereoCommon.h"

namespace inet::stereo {

namespace {

const char* kOutDisparity =
    "Disparity of each left-image pixel in pixels, CV_32FC1 (OpenCV's fixed-point value / 16); "
    "NaN where the matcher found no reliable match";
const char* kOutRaw =
    "The matcher's raw disparity, CV_16SC1 in 1/16 pixel; invalid pixels hold 16 x (minDisparity - 1). "
    "Feed it to Stereo/SpeckleFilter or Stereo/WLSFilter";

const char* kOutRight =
    "With 'rightView': the right view's raw disparity (cv::ximgproc::createRightMatcher), CV_16SC1 in 1/16 "
    "pixel, for the confidence of Stereo/WLSFilter; an empty image otherwise";
const char* kRightDoc =
    "Also match the right image against the left one (a second matching, about twice the time) and give "
    "'rightRaw', which lets Stereo/WLSFilter weigh each pixel by its left-right consistency";

/// The right view's disparity by the matcher configured like `left` (an empty Mat when off).
cv::Mat rightDisparity(bool on, const cv::Ptr<cv::StereoMatcher>& left, const cv::Mat& l, const cv::Mat& r) {
  cv::Mat out;
  if (on) cv::ximgproc::createRightMatcher(left)->compute(r, l, out);
  return out;
}

}  // namespace

BlockInfo BlockMatching::describe() {
  return BlockInfo("Stereo/BlockMatching",
                   "Disparity of a rectified stereo pair by block matching (cv::StereoBM): for each pixel of the "
                   "left image it searches the same row of the right image for the block of pixels that matches "
                   "best (sum of absolute differences). Near objects have large disparities, far ones small. "
                   "Fast; needs texture, so flat regions and occlusions come out invalid.")
      .in(kLeft, type::Image, "Left image of the rectified pair, 8-bit gray (CV_8UC1)")
      .in(kRight, type::Image, "Right image, 8-bit gray, the same size as 'left'")
      .out(kDisparity, type::Image, kOutDisparity)
      .out(kRaw, type::Image, kOutRaw)
      .out(kRightRaw, type::Image, kOutRight)
      .param(ParamSpec::integer("minDisparity", 0, -1024, 1024)
                 .withDoc("Smallest disparity searched, in pixels, -1024 to 1024 (usually 0)"))
      .param(ParamSpec::integer("numDisparities", 64, 16, 1024, 16)
                 .withDoc("Number of disparities searched, in pixels: a multiple of 16 from 16 to 1024. The "
                          "search covers minDisparity to minDisparity + numDisparities - 1; the image must be "
                          "wider than that"))
      .param(ParamSpec::integer("blockSize", 21, 5, 255, 2)
                 .withDoc("Side of the square matching block in pixels, odd, 5 to 255. Larger is smoother "
                          "and more reliable, smaller keeps detail"))
      .param(ParamSpec::choice("preFilterType", {"xsobel", "normalized_response"}, "xsobel")
                 .withDoc("Pre-filter applied to both images before matching")
                 .withChoiceDocs({"horizontal Sobel derivative (OpenCV's default)",
                                  "normalised response: image minus its local mean"}))
      .param(ParamSpec::integer("preFilterSize", 9, 5, 255, 2)
                 .withDoc("Window of the normalised-response pre-filter in pixels, odd, 5 to 255"))
      .param(ParamSpec::integer("preFilterCap", 31, 1, 63)
                 .withDoc("Pre-filtered values are clipped to [-cap, cap], 1 to 63"))
      .param(ParamSpec::integer("textureThreshold", 10, 0, 100000)
                 .withDoc("Minimum texture (sum of absolute pre-filtered values in the block) for a valid "
                          "match, 0 to 100000; 0 accepts flat regions"))
      .param(ParamSpec::integer("uniquenessRatio", 15, 0, 100)
                 .withDoc("Margin in percent by which the best match must beat the second best, 0 to 100"))
      .param(ParamSpec::integer("speckleWindowSize", 0, 0, 100000)
                 .withDoc("Largest blob of similar disparities (pixels) treated as noise and made invalid, "
                          "0 to 100000; 0 turns the speckle filter off"))
      .param(ParamSpec::integer("speckleRange", 0, 0, 1024)
                 .withDoc("Largest disparity step inside one blob for the speckle filter, in pixels, 0 to 1024"))
      .param(ParamSpec::integer("disp12MaxDiff", -1, -1, 1024)
                 .withDoc("Largest left-right consistency difference in pixels, -1 (check off) to 1024"))
      .param(ParamSpec::boolean("rightView", false).withDoc(kRightDoc));
}

void BlockMatching::process(ProcessContext& ctx) {
  requirePair(ctx, kLeft, kRight, {1}, "8-bit gray (convert colour images with Color/ConvertColor bgr2gray)");
  const cv::Mat& left = ctx.in<cv::Mat>(kLeft);
  const cv::Mat& right = ctx.in<cv::Mat>(kRight);
  const int minD = param<int>("minDisparity"), numD = param<int>("numDisparities"), bs = param<int>("blockSize");
  requireWideEnough(left.size(), minD, numD, bs);
  if (!bm_) bm_ = cv::StereoBM::create(numD, bs);
  bm_->setMinDisparity(minD);
  bm_->setNumDisparities(numD);
  bm_->setBlockSize(bs);
  bm_->setPreFilterType(param<int>("preFilterType") == 0 ? cv::StereoBM::PREFILTER_XSOBEL
                                                          : cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE);
  bm_->setPreFilterSize(param<int>("preFilterSize"));
  bm_->setPreFilterCap(param<int>("preFilterCap"));
  bm_->setTextureThreshold(param<int>("textureThreshold"));
  bm_->setUniquenessRatio(param<int>("uniquenessRatio"));
  bm_->setSpeckleWindowSize(param<int>("speckleWindowSize"));
  bm_->setSpeckleRange(param<int>("speckleRange") * static_cast<int>(kDispScale));  // StereoBM takes 1/16 px
  bm_->setDisp12MaxDiff(param<int>("disp12MaxDiff"));
  cv::Mat raw;
  bm_->compute(left, right, raw);
  ctx.out(kDisparity, rawToPixels(raw, minD));
  ctx.out(kRaw, std::move(raw));
  ctx.out(kRightRaw, rightDisparity(param<bool>("rightView"), bm_, left, right));
}

BlockInfo SemiGlobalMatching::describe() {
  return BlockInfo("Stereo/SemiGlobalMatching",
                   "Disparity of a rectified stereo pair by semi-global matching (cv::StereoSGBM, after "
                   "Hirschmueller): block costs are smoothed along several directions, with penalties P1 for "
                   "disparity steps of 1 and P2 for larger jumps. Denser and cleaner than block matching at "
                   "several times its cost.")
      .in(kLeft, type::Image, "Left image of the rectified pair, 8-bit gray or BGR (CV_8UC1 or CV_8UC3)")
      .in(kRight, type::Image, "Right image, the same size and type as 'left'")
      .out(kDisparity, type::Image, kOutDisparity)
      .out(kRaw, type::Image, kOutRaw)
      .out(kRightRaw, type::Image, kOutRight)
      .param(ParamSpec::integer("minDisparity", 0, -1024, 1024)
                 .withDoc("Smallest disparity searched, in pixels, -1024 to 1024 (usually 0)"))
      .param(ParamSpec::integer("numDisparities", 64, 16, 1024, 16)
                 .withDoc("Number of disparities searched, in pixels: a multiple of 16 from 16 to 1024"))
      .param(ParamSpec::integer("blockSize", 5, 1, 31, 2)
                 .withDoc("Side of the matched block in pixels, odd, 1 to 31 (3 to 11 is usual)"))
      .param(ParamSpec::integer("P1", 0, 0, 1000000)
                 .withDoc("Penalty for a disparity change of 1 between neighbours, 0 to 1000000; 0 = "
                          "8 x channels x blockSize^2, as OpenCV's sample uses"))
      .param(ParamSpec::integer("P2", 0, 0, 1000000)
                 .withDoc("Penalty for larger disparity jumps, 0 to 1000000, must exceed P1; 0 = "
                          "32 x channels x blockSize^2"))
      .param(ParamSpec::integer("disp12MaxDiff", 1, -1, 1024)
                 .withDoc("Largest left-right consistency difference in pixels, -1 (check off) to 1024"))
      .param(ParamSpec::integer("preFilterCap", 63, 1, 1023)
                 .withDoc("Clip of the x-derivative pre-filter, 1 to 1023"))
      .param(ParamSpec::integer("uniquenessRatio", 10, 0, 100)
                 .withDoc("Margin in percent by which the best cost must beat the second best, 0 to 100 "
                          "(5 to 15 is usual)"))
      .param(ParamSpec::integer("speckleWindowSize", 100, 0, 100000)
                 .withDoc("Largest blob of similar disparities (pixels) made invalid as noise, 0 to 100000; "
                          "0 turns the speckle filter off"))
      .param(ParamSpec::integer("speckleRange", 2, 0, 1024)
                 .withDoc("Largest disparity step inside one blob for the speckle filter, in pixels, 0 to 1024"))
      .param(ParamSpec::choice("mode", {"sgbm", "hh", "sgbm_3way", "hh4"}, "sgbm")
                 .withDoc("Cost aggregation")
                 .withChoiceDocs({"5 directions, one pass (OpenCV's default)", "full 8-direction two-pass (more memory)",
                                  "3 directions, fastest", "4 directions, two passes"}))
      .param(ParamSpec::boolean("rightView", false).withDoc(kRightDoc));
}

void SemiGlobalMatching::process(ProcessContext& ctx) {
  requirePair(ctx, kLeft, kRight, {1, 3}, "8-bit gray or BGR");
  const cv::Mat& left = ctx.in<cv::Mat>(kLeft);
  const cv::Mat& right = ctx.in<cv::Mat>(kRight);
  const int minD = param<int>("minDisparity"), numD = param<int>("numDisparities"), bs = param<int>("blockSize");
  requireWideEnough(left.size(), minD, numD, bs);
  const int cn = left.channels();
  int p1 = param<int>("P1"), p2 = param<int>("P2");
  if (p1 == 0) p1 = 8 * cn * bs * bs;
  if (p2 == 0) p2 = 32 * cn * bs * bs;
  if (p2 <= p1)
    throw Error("parameter 'P2' (" + std::to_string(p2) + ") must be greater than 'P1' (" + std::to_string(p1) + ")");
  static const int kModes[] = {cv::StereoSGBM::MODE_SGBM, cv::StereoSGBM::MODE_HH, cv::StereoSGBM::MODE_SGBM_3WAY,
                               cv::StereoSGBM::MODE_HH4};
  if (!sgbm_) sgbm_ = cv::StereoSGBM::create();
  sgbm_->setMinDisparity(minD);
  sgbm_->setNumDisparities(numD);
  sgbm_->setBlockSize(bs);
  sgbm_->setP1(p1);
  sgbm_->setP2(p2);
  sgbm_->setDisp12MaxDiff(param<int>("disp12MaxDiff"));
  sgbm_->setPreFilterCap(param<int>("preFilterCap"));
  sgbm_->setUniquenessRatio(param<int>("uniquenessRatio"));
  sgbm_->setSpeckleWindowSize(param<int>("speckleWindowSize"));
  sgbm_->setSpeckleRange(param<int>("speckleRange"));  // StereoSGBM scales it by 16 itself
  sgbm_->setMode(kModes[param<int>("mode")]);
  cv::Mat raw;
  sgbm_->compute(left, right, raw);
  ctx.out(kDisparity, rawToPixels(raw, minD));
  ctx.out(kRaw, std::move(raw));
  ctx.out(kRightRaw, rightDisparity(param<bool>("rightView"), sgbm_, left, right));
}

}  // namespace inet::stereo
