#include "ShapeBlocks.h"

#include <opencv2/imgproc.hpp>

#include "logicnet/Payloads.h"

namespace inet::shape {

namespace {

/// Index of the contour with the largest area; fails when there is none.
std::size_t largest(const Contours& cs, const char* port) {
  if (cs.empty()) throw Error(std::string("input '") + port + "' holds no contour");
  std::size_t best = 0;
  double bestArea = -1;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    double a = cs[i].empty() ? -1 : cv::contourArea(cs[i]);
    if (a > bestArea) {
      bestArea = a;
      best = i;
    }
  }
  if (cs[best].empty()) throw Error(std::string("input '") + port + "' holds only empty contours");
  return best;
}

}  // namespace

BlockInfo BoundingRects::describe() {
  return BlockInfo("Shape/BoundingRects",
                   "The upright bounding box of each contour (cv::boundingRect): the smallest axis-aligned "
                   "rectangle holding all its points.")
      .in(kContours, type::Contours, "Contours")
      .out(kRects, type::Rects, "One box per contour, in pixels (an empty contour gives an empty box)");
}

void BoundingRects::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  Rects out;
  out.reserve(in.size());
  for (const auto& c : in) out.push_back(c.empty() ? cv::Rect() : cv::boundingRect(c));
  ctx.out(kRects, std::move(out));
}

BlockInfo MinAreaRects::describe() {
  return BlockInfo("Shape/MinAreaRects",
                   "The rotated rectangle of smallest area around each contour (cv::minAreaRect, rotating "
                   "calipers).")
      .in(kContours, type::Contours, "Contours")
      .out(kRects, type::RotatedRects,
           "One rectangle per contour: centre and size in pixels, angle in degrees (an empty contour gives an "
           "empty rectangle)");
}

void MinAreaRects::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  RotatedRects out;
  out.reserve(in.size());
  for (const auto& c : in) out.push_back(c.empty() ? cv::RotatedRect() : cv::minAreaRect(c));
  ctx.out(kRects, std::move(out));
}

BlockInfo Moments::describe() {
  return BlockInfo("Shape/Moments",
                   "The spatial moments of each contour's polygon (cv::moments, Green's formula): m00 is its "
                   "area, (m10/m00, m01/m00) its centroid; plus the seven Hu invariants (cv::HuMoments).")
      .in(kContours, type::Contours, "Contours")
      .out(kM00, type::Numbers, "Zeroth moment (area) of each contour, in square pixels")
      .out(kCentroids, type::Points2D,
           "Centroid of each contour, in pixels; for a contour of zero area the mean of its points")
      .out(kHu, type::Matrix, "N x 7 CV_64F matrix: the Hu moment invariants of each contour");
}

void Moments::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  Numbers m00;
  Points2D centroids;
  cv::Mat hu(static_cast<int>(in.size()), 7, CV_64F, cv::Scalar(0));
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& c = in[i];
    cv::Moments m = c.empty() ? cv::Moments() : cv::moments(c);
    m00.push_back(m.m00);
    if (m.m00 != 0) {
      centroids.emplace_back(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
    } else if (!c.empty()) {
      cv::Scalar mean = cv::mean(c);  // a line or a point has no area: its points' mean stands in
      centroids.emplace_back(static_cast<float>(mean[0]), static_cast<float>(mean[1]));
    } else {
      centroids.emplace_back(0.f, 0.f);
    }
    cv::HuMoments(m, hu.ptr<double>(static_cast<int>(i)));
  }
  ctx.out(kM00, std::move(m00));
  ctx.out(kCentroids, std::move(centroids));
  ctx.out(kHu, std::move(hu));
}

BlockInfo MinEnclosingCircle::describe() {
  return BlockInfo("Shape/MinEnclosingCircle", "The smallest circle around each contour (cv::minEnclosingCircle).")
      .in(kContours, type::Contours, "Contours")
      .out(kCircles, type::Circles,
           "One circle per contour: centre x, y and radius, in pixels (an empty contour gives radius 0)");
}

void MinEnclosingCircle::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  Circles out;
  out.reserve(in.size());
  for (const auto& c : in) {
    cv::Point2f centre;
    float r = 0;
    if (!c.empty()) cv::minEnclosingCircle(c, centre, r);
    out.emplace_back(centre.x, centre.y, r);
  }
  ctx.out(kCircles, std::move(out));
}

BlockInfo FitEllipse::describe() {
  return BlockInfo("Shape/FitEllipse",
                   "Fits an ellipse to the points of each contour (cv::fitEllipse and its variants). An ellipse "
                   "needs 5 points: shorter contours are skipped and counted.")
      .in(kContours, type::Contours, "Contours")
      .out(kEllipses, type::RotatedRects,
           "The fitted ellipses as rotated rectangles: centre, full axis lengths in pixels, angle in degrees")
      .out(kIndices, type::Numbers, "Input index of the contour each ellipse was fitted to")
      .out(kSkipped, type::Int, "Number of contours with fewer than 5 points, which give no ellipse")
      .param(ParamSpec::choice("method", {"least_squares", "ams", "direct"})
                 .withDoc("Fitting method")
                 .withChoiceDocs({"algebraic least squares (cv::fitEllipse)",
                                  "Approximate Mean Square (cv::fitEllipseAMS)",
                                  "Direct least squares, always an ellipse (cv::fitEllipseDirect)"}));
}

void FitEllipse::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  int method = param<int>("method");
  RotatedRects out;
  Numbers indices;
  std::int64_t skipped = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& c = in[i];
    if (c.size() < 5) {
      ++skipped;
      continue;
    }
    out.push_back(method == 0 ? cv::fitEllipse(c) : method == 1 ? cv::fitEllipseAMS(c) : cv::fitEllipseDirect(c));
    indices.push_back(static_cast<double>(i));
  }
  ctx.out(kEllipses, std::move(out));
  ctx.out(kIndices, std::move(indices));
  ctx.out(kSkipped, skipped);
}

BlockInfo MatchShapes::describe() {
  return BlockInfo("Shape/MatchShapes",
                   "Compares the largest contour (by area) of 'a' with the largest of 'b' through their Hu "
                   "invariants (cv::matchShapes); 0 means the same shape, independent of position, scale and "
                   "rotation.")
      .in(kA, type::Contours, "First contours; the largest one is compared")
      .in(kB, type::Contours, "Second contours; the largest one is compared")
      .out(kDistance, type::Double, "Shape distance, >= 0 (no unit; smaller is more alike)")
      .param(ParamSpec::choice("method", {"I1", "I2", "I3"})
                 .withDoc("How the Hu invariants are compared")
                 .withChoiceDocs({"sum of |1/mA - 1/mB|", "sum of |mA - mB|", "max of |mA - mB| / |mA|"}));
}

void MatchShapes::process(ProcessContext& ctx) {
  const Contours& a = ctx.in<Contours>(kA);
  const Contours& b = ctx.in<Contours>(kB);
  static const int methods[] = {cv::CONTOURS_MATCH_I1, cv::CONTOURS_MATCH_I2, cv::CONTOURS_MATCH_I3};
  const auto& ca = a[largest(a, "a")];
  const auto& cb = b[largest(b, "b")];
  ctx.out(kDistance, cv::matchShapes(ca, cb, methods[param<int>("method")], 0));
}

BlockInfo ContourAreas::describe() {
  return BlockInfo("Shape/ContourAreas", "The area enclosed by each contour (cv::contourArea, Green's formula).")
      .in(kContours, type::Contours, "Contours")
      .out(kAreas, type::Numbers, "Area of each contour, in square pixels")
      .param(ParamSpec::boolean("oriented", false)
                 .withDoc("Signed areas: the sign tells the contour's orientation (clockwise or not)"));
}

void ContourAreas::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  bool oriented = param<bool>("oriented");
  Numbers out;
  out.reserve(in.size());
  for (const auto& c : in) out.push_back(c.empty() ? 0.0 : cv::contourArea(c, oriented));
  ctx.out(kAreas, std::move(out));
}

BlockInfo Perimeters::describe() {
  return BlockInfo("Shape/Perimeters", "The length of each contour (cv::arcLength).")
      .in(kContours, type::Contours, "Contours")
      .out(kLengths, type::Numbers, "Length of each contour, in pixels")
      .param(ParamSpec::boolean("closed", true).withDoc("Count the segment from the last point back to the first"));
}

void Perimeters::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  bool closed = param<bool>("closed");
  Numbers out;
  out.reserve(in.size());
  for (const auto& c : in) out.push_back(c.empty() ? 0.0 : cv::arcLength(c, closed));
  ctx.out(kLengths, std::move(out));
}

}  // namespace inet::shape
