#include "CornerBlocks.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "logicnet/Payloads.h"

namespace inet::features {

BlockInfo HarrisCorners::describe() {
  return BlockInfo("Features/HarrisCorners",
                   "Harris corner detector (cv::cornerHarris). Computes the corner response of every pixel and "
                   "outputs the pixels whose response exceeds 'threshold' times the largest response of the image, "
                   "optionally only those that are the maximum of their 3x3 neighbourhood.")
      .in(kImage, type::Image, "Gray image, 8-bit or 32-bit float, single channel")
      .out(kPoints, type::Points2D, "Corner pixels (x, y in pixels), in row-major order")
      .out(kResponse, type::Image, "Harris response of every pixel, 32-bit float, same size as the image")
      .out(kCount, type::Int, "Number of corner points")
      .param(ParamSpec::integer("blockSize", 2, 1, 31)
                 .withDoc("Side of the neighbourhood over which the gradient covariance is summed (pixels)"))
      .param(ParamSpec::integer("ksize", 3, 1, 7, 2)
                 .withDoc("Aperture of the Sobel derivative (pixels, odd: 1, 3, 5 or 7)"))
      .param(ParamSpec::real("k", 0.04, 0.0, 0.25, 0.01)
                 .withDoc("Harris free parameter in R = det(M) - k trace(M)^2; typically 0.04 to 0.06"))
      .param(ParamSpec::real("threshold", 0.01, 0.0, 1.0, 0.01)
                 .withDoc("Minimum response as a fraction of the image's largest response (0 to 1)"))
      .param(ParamSpec::boolean("localMaxima", true)
                 .withDoc("Keep only pixels whose response is the maximum of their 3x3 neighbourhood"));
}

void HarrisCorners::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1 && in.type() != CV_32FC1)
    throw Error("input 'image' must be 8-bit or 32-bit float single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat response;
  cv::cornerHarris(in, response, param<int>("blockSize"), param<int>("ksize"), param<double>("k"));
  double maxResponse = 0;
  cv::minMaxLoc(response, nullptr, &maxResponse);
  Points2D points;
  if (maxResponse > 0) {
    const float level = static_cast<float>(param<double>("threshold") * maxResponse);
    cv::Mat dilated;
    const bool localMaxima = param<bool>("localMaxima");
    if (localMaxima) cv::dilate(response, dilated, cv::Mat());
    for (int y = 0; y < response.rows; ++y) {
      const float* r = response.ptr<float>(y);
      const float* d = localMaxima ? dilated.ptr<float>(y) : nullptr;
      for (int x = 0; x < response.cols; ++x)
        if (r[x] > level && (!d || r[x] >= d[x])) points.emplace_back(static_cast<float>(x), static_cast<float>(y));
    }
  }
  const auto count = static_cast<std::int64_t>(points.size());
  ctx.out(kPoints, std::move(points));
  ctx.out(kResponse, std::move(response));
  ctx.out(kCount, count);
}

BlockInfo ShiTomasiCorners::describe() {
  return BlockInfo("Features/ShiTomasiCorners",
                   "Shi-Tomasi 'good features to track' (cv::goodFeaturesToTrack): the strongest corners by the "
                   "minimum eigenvalue of the gradient covariance, at least 'minDistance' apart, strongest first.")
      .in(kImage, type::Image, "Gray image, 8-bit or 32-bit float, single channel")
      .in(kMask, type::Image, "Optional 8-bit single-channel mask of the image's size: corners only where non-zero",
          true)
      .out(kPoints, type::Points2D, "Corners (x, y in pixels), strongest first")
      .out(kCount, type::Int, "Number of corners")
      .param(
          ParamSpec::integer("maxCorners", 100, 0, 100000).withDoc("Largest number of corners returned; 0 = no limit"))
      .param(ParamSpec::real("quality", 0.01, 0.0001, 1.0, 0.01)
                 .withDoc("Minimum corner quality as a fraction of the best corner's (0 < quality <= 1)"))
      .param(ParamSpec::real("minDistance", 10, 0, 10000, 1).withDoc("Minimum distance between corners (pixels)"))
      .param(ParamSpec::integer("blockSize", 3, 1, 31)
                 .withDoc("Side of the neighbourhood over which the gradient covariance is summed (pixels)"))
      .param(ParamSpec::boolean("useHarris", false)
                 .withDoc("Rank corners by the Harris response instead of the minimum eigenvalue"))
      .param(ParamSpec::real("k", 0.04, 0.0, 0.25, 0.01).withDoc("Harris free parameter, used with useHarris"));
}

void ShiTomasiCorners::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1 && in.type() != CV_32FC1)
    throw Error("input 'image' must be 8-bit or 32-bit float single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat mask = optionalMask(ctx, kMask, in);
  Points2D points;
  cv::goodFeaturesToTrack(in, points, param<int>("maxCorners"), param<double>("quality"), param<double>("minDistance"),
                          mask, param<int>("blockSize"), param<bool>("useHarris"), param<double>("k"));
  const auto count = static_cast<std::int64_t>(points.size());
  ctx.out(kPoints, std::move(points));
  ctx.out(kCount, count);
}

BlockInfo Fast::describe() {
  return BlockInfo("Features/FAST",
                   "FAST corner detector (cv::FastFeatureDetector): a pixel is a corner when enough contiguous "
                   "pixels on a circle around it are all brighter or all darker than it by 'threshold'. Very fast; "
                   "keypoints only, no descriptors.")
      .in(kImage, type::Image, "Gray image, 8-bit single channel")
      .in(kMask, type::Image, "Optional 8-bit single-channel mask of the image's size: keypoints only where non-zero",
          true)
      .out(kKeypoints, type::KeyPoints, "Corners as keypoints (position in pixels, size 7, response = FAST score)")
      .out(kCount, type::Int, "Number of keypoints")
      .param(
          ParamSpec::integer("threshold", 10, 0, 255).withDoc("Intensity difference to the centre pixel (gray levels)"))
      .param(ParamSpec::boolean("nonmaxSuppression", true).withDoc("Keep only corners whose score is a local maximum"))
      .param(ParamSpec::choice("type", {"9_16", "7_12", "5_8"}, "9_16")
                 .withDoc("Contiguous pixels needed _ pixels on the circle")
                 .withChoiceDocs({"9 of 16 (radius 3)", "7 of 12", "5 of 8"}));
}

void Fast::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat mask = optionalMask(ctx, kMask, in);
  static const cv::FastFeatureDetector::DetectorType types[] = {
      cv::FastFeatureDetector::TYPE_9_16, cv::FastFeatureDetector::TYPE_7_12, cv::FastFeatureDetector::TYPE_5_8};
  KeyPoints keypoints;
  cv::FastFeatureDetector::create(param<int>("threshold"), param<bool>("nonmaxSuppression"), types[param<int>("type")])
      ->detect(in, keypoints, mask);
  const auto count = static_cast<std::int64_t>(keypoints.size());
  ctx.out(kKeypoints, std::move(keypoints));
  ctx.out(kCount, count);
}

}  // namespace inet::features
