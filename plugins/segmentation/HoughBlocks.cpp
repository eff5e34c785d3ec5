#include "HoughBlocks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"

namespace inet::segmentation {

namespace {
constexpr double kDegree = CV_PI / 180.0;

ParamSpec rhoParam() {
  return ParamSpec::real("rho", 1, 0.1, 100, 0.1).withDoc("Distance resolution of the accumulator, in pixels");
}
ParamSpec thetaParam() {
  return ParamSpec::real("theta", 1, 0.01, 90, 0.1).withDoc("Angle resolution of the accumulator, in degrees");
}
}  // namespace

bool clipHoughLine(float rho, float theta, cv::Size size, cv::Vec4f& segment) {
  double c = std::cos(theta), s = std::sin(theta);
  double x0 = c * rho, y0 = s * rho;  // the point of the line nearest the origin
  double dx = -s, dy = c;             // its direction
  double tmin = -std::numeric_limits<double>::infinity(), tmax = std::numeric_limits<double>::infinity();
  // Liang-Barsky: narrow the parameter range to each slab of the rectangle.
  auto slab = [&](double p, double d, double hi) {
    if (std::abs(d) < 1e-12) return p >= 0 && p <= hi;
    double t1 = (0 - p) / d, t2 = (hi - p) / d;
    if (t1 > t2) std::swap(t1, t2);
    tmin = std::max(tmin, t1);
    tmax = std::min(tmax, t2);
    return true;
  };
  if (!slab(x0, dx, size.width - 1) || !slab(y0, dy, size.height - 1) || tmin > tmax) return false;
  segment = cv::Vec4f(static_cast<float>(x0 + tmin * dx), static_cast<float>(y0 + tmin * dy),
                      static_cast<float>(x0 + tmax * dx), static_cast<float>(y0 + tmax * dy));
  return true;
}

BlockInfo HoughLines::describe() {
  return BlockInfo("Edges/HoughLines",
                   "Finds straight lines in a binary edge image with the standard Hough transform "
                   "(cv::HoughLines). Each line is given as (rho, theta) and as the segment where it crosses "
                   "the image; lines are ordered by votes, strongest first.")
      .in(kImage, type::Image, "8-bit single-channel binary image, usually Canny edges; non-zero pixels vote")
      .out(kSegments, type::Segments,
           "Each line clipped to the image rectangle, in pixels (a line that misses the rectangle gives no segment)")
      .out(kLines, type::Matrix,
           "N x 2 CV_32F matrix: rho (pixels, distance from the top-left corner) and theta (radians, angle of the "
           "line's normal) per line")
      .out(kCount, type::Int, "Number of lines")
      .param(rhoParam())
      .param(thetaParam())
      .param(ParamSpec::integer("threshold", 100, 1, 1000000).withDoc("Votes a line needs (edge pixels on it)"))
      .param(ParamSpec::real("minTheta", 0, 0, 180, 1).withDoc("Smallest normal angle searched, in degrees"))
      .param(ParamSpec::real("maxTheta", 180, 0, 180, 1).withDoc("Largest normal angle searched, in degrees"));
}

void HoughLines::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC1, "use an edge map such as the output of Edges/Canny");
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  double minTheta = param<double>("minTheta"), maxTheta = param<double>("maxTheta");
  if (minTheta >= maxTheta)
    throw Error("minTheta (" + std::to_string(minTheta) + ") must be less than maxTheta (" + std::to_string(maxTheta) +
                ")");
  std::vector<cv::Vec2f> lines;
  cv::HoughLines(in, lines, param<double>("rho"), param<double>("theta") * kDegree, param<int>("threshold"), 0, 0,
                 minTheta * kDegree, maxTheta * kDegree);
  Segments segments;
  for (const auto& l : lines) {
    cv::Vec4f s;
    if (clipHoughLine(l[0], l[1], in.size(), s)) segments.push_back(s);
  }
  cv::Mat matrix(static_cast<int>(lines.size()), 2, CV_32F);
  for (int i = 0; i < matrix.rows; ++i) {
    matrix.at<float>(i, 0) = lines[static_cast<std::size_t>(i)][0];
    matrix.at<float>(i, 1) = lines[static_cast<std::size_t>(i)][1];
  }
  ctx.out(kSegments, std::move(segments));
  ctx.out(kLines, std::move(matrix));
  ctx.out(kCount, static_cast<std::int64_t>(lines.size()));
}

BlockInfo HoughLinesP::describe() {
  return BlockInfo("Edges/HoughLinesP",
                   "Finds line segments in a binary edge image with the probabilistic Hough transform "
                   "(cv::HoughLinesP).")
      .in(kImage, type::Image, "8-bit single-channel binary image, usually Canny edges; non-zero pixels vote")
      .out(kSegments, type::Segments, "Segments found, end points in pixels")
      .out(kCount, type::Int, "Number of segments")
      .param(rhoParam())
      .param(thetaParam())
      .param(ParamSpec::integer("threshold", 50, 1, 1000000).withDoc("Votes a line needs (edge pixels on it)"))
      .param(ParamSpec::real("minLength", 50, 0, 100000, 1).withDoc("Shortest segment kept, in pixels"))
      .param(
          ParamSpec::real("maxGap", 10, 0, 100000, 1).withDoc("Largest gap between points of one segment, in pixels"));
}

void HoughLinesP::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC1, "use an edge map such as the output of Edges/Canny");
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  std::vector<cv::Vec4i> found;
  cv::HoughLinesP(in, found, param<double>("rho"), param<double>("theta") * kDegree, param<int>("threshold"),
                  param<double>("minLength"), param<double>("maxGap"));
  Segments segments(found.begin(), found.end());
  ctx.out(kSegments, std::move(segments));
  ctx.out(kCount, static_cast<std::int64_t>(found.size()));
}

BlockInfo HoughCircles::describe() {
  return BlockInfo("Edges/HoughCircles",
                   "Finds circles in a gray image with the Hough gradient method (cv::HoughCircles); it runs "
                   "Canny itself, so give it the gray image (smoothed), not an edge map.")
      .in(kImage, type::Image, "8-bit single-channel gray image")
      .out(kCircles, type::Circles, "Circles found: centre x, y and radius, in pixels; strongest first")
      .out(kCount, type::Int, "Number of circles")
      .param(ParamSpec::choice("method", {"gradient", "gradient_alt"})
                 .withDoc("Detection method")
                 .withChoiceDocs({"HOUGH_GRADIENT: 'param2' is the accumulator threshold in votes",
                                  "HOUGH_GRADIENT_ALT: more accurate; 'param2' is a perfectness in (0, 1]"}))
      .param(ParamSpec::real("dp", 1, 1, 8, 0.1)
                 .withDoc("Image size / accumulator size (1: full resolution; 1.5 suits gradient_alt)"))
      .param(ParamSpec::real("minDist", 20, 0.1, 100000, 1).withDoc("Smallest distance between centres, pixels"))
      .param(ParamSpec::real("param1", 100, 1, 10000, 1)
                 .withDoc("Upper Canny threshold, in gradient-magnitude units (the lower is half of it)"))
      .param(ParamSpec::real("param2", 30, 0.01, 10000, 1)
                 .withDoc("gradient: votes a centre needs (smaller finds more, false ones too); gradient_alt: "
                          "perfectness in (0, 1], e.g. 0.9"))
      .param(ParamSpec::integer("minRadius", 0, 0, 100000).withDoc("Smallest radius, pixels"))
      .param(ParamSpec::integer("maxRadius", 0, 0, 100000).withDoc("Largest radius, pixels; 0 = no limit"));
}

void HoughCircles::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC1, "convert to gray first");
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  bool alt = param<int>("method") == 1;
  double p2 = param<double>("param2");
  if (alt && p2 > 1)
    throw Error("with method gradient_alt, param2 is a perfectness in (0, 1], got " + std::to_string(p2));
  int minR = param<int>("minRadius"), maxR = param<int>("maxRadius");
  if (maxR > 0 && maxR < minR)
    throw Error("maxRadius (" + std::to_string(maxR) + ") is less than minRadius (" + std::to_string(minR) + ")");
  Circles circles;
  cv::HoughCircles(in, circles, alt ? cv::HOUGH_GRADIENT_ALT : cv::HOUGH_GRADIENT, param<double>("dp"),
                   param<double>("minDist"), param<double>("param1"), p2, minR, maxR);
  auto n = static_cast<std::int64_t>(circles.size());
  ctx.out(kCircles, std::move(circles));
  ctx.out(kCount, n);
}

}  // namespace inet::segmentation
