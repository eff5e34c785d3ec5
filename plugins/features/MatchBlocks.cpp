#include "MatchBlocks.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "logicnet/Payloads.h"

namespace inet::features {

BlockInfo MatchDescriptors::describe() {
  return BlockInfo("Features/MatchDescriptors",
                   "Brute-force matching of two descriptor sets (cv::BFMatcher): for each query descriptor the "
                   "nearest train descriptor. 'auto' uses the Hamming norm for 8-bit (binary) descriptors and L2 for "
                   "float ones. Lowe's ratio test keeps a match only when it is clearly better than the second best; "
                   "cross check keeps it only when the two descriptors are each other's nearest.")
      .in(kQuery, type::Matrix, "Query descriptors, one row each (e.g. of the object image)")
      .in(kTrain, type::Matrix, "Train descriptors, one row each, same type and width as the query")
      .out(kMatches, type::Matches, "Matches: queryIdx, trainIdx and distance (in the norm's unit)")
      .out(kCount, type::Int, "Number of matches")
      .param(ParamSpec::choice("norm", {"auto", "l2", "l1", "hamming", "hamming2"}, "auto")
                 .withDoc("Distance between descriptors")
                 .withChoiceDocs({"hamming for 8-bit descriptors, l2 for float ones", "Euclidean (float descriptors)",
                                  "sum of absolute differences (float descriptors)",
                                  "number of differing bits (8-bit binary descriptors)",
                                  "for ORB with wtaK 3 or 4 (8-bit descriptors)"}))
      .param(ParamSpec::real("ratio", 0.75, 0.0, 1.0, 0.05)
                 .withDoc("Lowe ratio test: keep a match when best < ratio x second best (0 to 1); 0 = off"))
      .param(ParamSpec::boolean("crossCheck", false)
                 .withDoc("Keep only mutual nearest neighbours; needs ratio 0 (the two filters exclude each other)"));
}

void MatchDescriptors::process(ProcessContext& ctx) {
  const cv::Mat& query = ctx.in<cv::Mat>(kQuery);
  const cv::Mat& train = ctx.in<cv::Mat>(kTrain);
  const double ratio = param<double>("ratio");
  const bool crossCheck = param<bool>("crossCheck");
  if (crossCheck && ratio > 0)
    throw Error("crossCheck needs ratio 0: the ratio test and cross check exclude each other");
  Matches matches;
  // No keypoints in one of the views is an ordinary outcome: no matches.
  if (query.empty() || train.empty()) {
    ctx.out(kMatches, std::move(matches));
    ctx.out(kCount, std::int64_t{0});
    return;
  }
  for (In port : {kQuery, kTrain}) {
    const cv::Mat& m = port == kQuery ? query : train;
    if (m.channels() != 1 || (m.depth() != CV_8U && m.depth() != CV_32F))
      throw Error("input '" + inputName(ctx, port) +
                  "' must be an 8-bit or 32-bit float single-channel descriptor matrix, got " +
                  cv::typeToString(m.type()));
  }
  if (query.type() != train.type() || query.cols != train.cols)
    throw Error("inputs 'query' and 'train' must have the same type and width, got " + describeMat(query) + " and " +
                describeMat(train));
  static const int norms[] = {-1, cv::NORM_L2, cv::NORM_L1, cv::NORM_HAMMING, cv::NORM_HAMMING2};
  int norm = norms[param<int>("norm")];
  if (norm < 0) norm = query.depth() == CV_8U ? cv::NORM_HAMMING : cv::NORM_L2;
  const bool binaryNorm = norm == cv::NORM_HAMMING || norm == cv::NORM_HAMMING2;
  if (binaryNorm && query.depth() != CV_8U)
    throw Error("the Hamming norms need 8-bit descriptors, got " + cv::typeToString(query.type()) + " (use l2)");
  if (!binaryNorm && query.depth() != CV_32F)
    throw Error("the l1 and l2 norms need float descriptors, got " + cv::typeToString(query.type()) + " (use hamming)");
  cv::BFMatcher matcher(norm, crossCheck);
  if (ratio > 0) {
    std::vector<Matches> knn;
    matcher.knnMatch(query, train, knn, 2);
    for (const auto& pair : knn) {
      // A single candidate (one train descriptor) has no second best to compare with; keep it.
      if (pair.size() == 1 || (pair.size() == 2 && pair[0].distance < ratio * pair[1].distance))
        matches.push_back(pair[0]);
    }
  } else {
    matcher.match(query, train, matches);
  }
  const auto count = static_cast<std::int64_t>(matches.size());
  ctx.out(kMatches, std::move(matches));
  ctx.out(kCount, count);
}

BlockInfo FindHomography::describe() {
  return BlockInfo("Features/FindHomography",
                   "Estimates the perspective transform (homography) that maps the query keypoints onto the train "
                   "keypoints of their matches (cv::findHomography), robustly with RANSAC by default, and tells "
                   "which matches agree with it. Needs at least 4 matches.")
      .in(kKeypoints1, type::KeyPoints, "Query keypoints (the 'query' view of the matches, e.g. the object)")
      .in(kKeypoints2, type::KeyPoints, "Train keypoints (the 'train' view of the matches, e.g. the scene)")
      .in(kMatches, type::Matches, "Matches between keypoints1 (queryIdx) and keypoints2 (trainIdx)")
      .out(kHomography, type::Matrix, "3x3 homography, 64-bit float, mapping view 1 pixels to view 2 pixels")
      .out(kInliers, type::Int, "Number of matches consistent with the homography")
      .out(kInlierMatches, type::Matches, "The consistent matches, in input order")
      .param(ParamSpec::choice("method", {"ransac", "lmeds", "rho", "all"}, "ransac")
                 .withDoc("Estimation method")
                 .withChoiceDocs(
                     {"RANSAC (robust, uses 'threshold')", "least median of squares (robust, needs > 50% inliers)",
                      "PROSAC-based RHO (robust, uses 'threshold')", "least squares over all matches (not robust)"}))
      .param(ParamSpec::real("threshold", 3.0, 0.1, 100.0, 0.5)
                 .withDoc("Largest reprojection error of an inlier, RANSAC and RHO (pixels)"))
      .param(ParamSpec::integer("maxIters", 2000, 1, 1000000).withDoc("Largest number of RANSAC iterations"))
      .param(ParamSpec::real("confidence", 0.995, 0.5, 0.999999, 0.001)
                 .withDoc("Wanted probability that the result is right, RANSAC and LMedS (0.5 to 1)"));
}

void FindHomography::process(ProcessContext& ctx) {
  const auto& kp1 = ctx.in<KeyPoints>(kKeypoints1);
  const auto& kp2 = ctx.in<KeyPoints>(kKeypoints2);
  const auto& matches = ctx.in<Matches>(kMatches);
  if (matches.size() < 4)
    throw Error("input 'matches' needs at least 4 matches to estimate a homography, got " +
                std::to_string(matches.size()));
  std::vector<cv::Point2f> from, to;
  from.reserve(matches.size());
  to.reserve(matches.size());
  for (const auto& m : matches) {
    if (m.queryIdx < 0 || static_cast<std::size_t>(m.queryIdx) >= kp1.size() || m.trainIdx < 0 ||
        static_cast<std::size_t>(m.trainIdx) >= kp2.size())
      throw Error("match " + std::to_string(m.queryIdx) + " -> " + std::to_string(m.trainIdx) +
                  " refers to a keypoint that does not exist (keypoints1 has " + std::to_string(kp1.size()) +
                  ", keypoints2 has " + std::to_string(kp2.size()) +
                  "); connect the keypoints the matches were made from");
    from.push_back(kp1[static_cast<std::size_t>(m.queryIdx)].pt);
    to.push_back(kp2[static_cast<std::size_t>(m.trainIdx)].pt);
  }
  static const int methods[] = {cv::RANSAC, cv::LMEDS, cv::RHO, 0};
  std::vector<unsigned char> mask;
  cv::Mat h;
  try {
    h = cv::findHomography(from, to, methods[param<int>("method")], param<double>("threshold"), mask,
                           param<int>("maxIters"), param<double>("confidence"));
  } catch (const cv::Exception& e) {
    throw Error(std::string("homography estimation failed: ") + e.err);
  }
  if (h.empty())
    throw Error("no homography found for " + std::to_string(matches.size()) +
                " matches (the points are degenerate, e.g. collinear, or too few agree)");
  Matches inliers;
  for (std::size_t i = 0; i < matches.size() && i < mask.size(); ++i)
    if (mask[i]) inliers.push_back(matches[i]);
  const auto count = static_cast<std::int64_t>(inliers.size());
  ctx.out(kHomography, std::move(h));
  ctx.out(kInliers, count);
  ctx.out(kInlierMatches, std::move(inliers));
}

BlockInfo MatchTemplate::describe() {
  return BlockInfo("Features/MatchTemplate",
                   "Slides a template over the image and scores every position (cv::matchTemplate); outputs the "
                   "score map and the best position (the minimum for the sqdiff methods, the maximum otherwise).")
      .in(kImage, type::Image, "Image searched, 8-bit or 32-bit float, 1 to 4 channels")
      .in(kTemplate, type::Image, "Template, same type as the image and not larger than it")
      .out(kResult, type::Image, "Score of every template position, 32-bit float, (W-w+1) x (H-h+1)")
      .out(kLocation, type::Points2D, "Top-left corner of the best match (one point, pixels)")
      .out(kRect, type::Rects, "The best match as a rectangle of the template's size (one rect, pixels)")
      .out(kScore, type::Double, "Score of the best match, in the method's unit")
      .param(ParamSpec::choice("method",
                               {"sqdiff", "sqdiff_normed", "ccorr", "ccorr_normed", "ccoeff", "ccoeff_normed"},
                               "ccoeff_normed")
                 .withDoc("Score function")
                 .withChoiceDocs({"sum of squared differences (best = lowest)",
                                  "normalised squared differences, 0..1 (best = lowest)", "cross-correlation",
                                  "normalised cross-correlation, 0..1", "correlation of mean-free values",
                                  "normalised correlation coefficient, -1..1"}));
}

void MatchTemplate::process(ProcessContext& ctx) {
  const cv::Mat& image = requireImage(ctx, kImage);
  const cv::Mat& templ = requireImage(ctx, kTemplate);
  requireDepth(ctx, kImage, {CV_8U, CV_32F}, "8-bit or 32-bit float");
  if (templ.type() != image.type())
    throw Error("input 'template' must have the type of the image (" + cv::typeToString(image.type()) + "), got " +
                cv::typeToString(templ.type()));
  if (templ.cols > image.cols || templ.rows > image.rows)
    throw Error("input 'template' (" + describeMat(templ) + ") must not be larger than the image (" +
                describeMat(image) + ")");
  const int method = param<int>("method");  // the choices are in the order of cv::TemplateMatchModes
  cv::Mat result;
  cv::matchTemplate(image, templ, result, method);
  double minVal = 0, maxVal = 0;
  cv::Point minLoc, maxLoc;
  cv::minMaxLoc(result, &minVal, &maxVal, &minLoc, &maxLoc);
  const bool lowestBest = method == cv::TM_SQDIFF || method == cv::TM_SQDIFF_NORMED;
  const cv::Point best = lowestBest ? minLoc : maxLoc;
  ctx.out(kResult, std::move(result));
  ctx.out(kLocation, Points2D{cv::Point2f(static_cast<float>(best.x), static_cast<float>(best.y))});
  ctx.out(kRect, Rects{cv::Rect(best, templ.size())});
  ctx.out(kScore, lowestBest ? minVal : maxVal);
}

BlockInfo TransformPoints::describe() {
  return BlockInfo("Features/TransformPoints",
                   "Maps 2-D points through a 3x3 perspective transform (cv::perspectiveTransform). With the "
                   "homography of FindHomography and the object image linked to 'image', it outlines the object in "
                   "the scene: without points, the four corners of 'image' are transformed.")
      .in(kPointsIn, type::Points2D, "Points to map (pixels)", true)
      .in(kImage, type::Image,
          "Optional image whose corners (0,0), (w,0), (w,h), (0,h) are mapped when 'points' is not linked", true)
      .in(kMatrix, type::Matrix, "3x3 transform, 32-bit or 64-bit float (e.g. a homography)")
      .out(kPointsOut, type::Points2D, "Mapped points (pixels), in input order");
}

void TransformPoints::process(ProcessContext& ctx) {
  const cv::Mat& m = ctx.in<cv::Mat>(kMatrix);
  if (m.rows != 3 || m.cols != 3 || m.channels() != 1 || (m.depth() != CV_32F && m.depth() != CV_64F))
    throw Error("input 'matrix' must be a 3x3 single-channel float matrix, got " + describeMat(m));
  Points2D points;
  if (ctx.has(kPointsIn)) {
    points = ctx.in<Points2D>(kPointsIn);
  } else if (ctx.has(kImage)) {
    const cv::Mat& image = requireImage(ctx, kImage);
    const auto w = static_cast<float>(image.cols), h = static_cast<float>(image.rows);
    points = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  } else {
    throw Error("link 'points' or 'image': there is nothing to transform");
  }
  Points2D mapped;
  if (!points.empty()) cv::perspectiveTransform(points, mapped, m);
  ctx.out(kPointsOut, std::move(mapped));
}

}  // namespace inet::features
