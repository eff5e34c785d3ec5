#include "ContourBlocks.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "Checks.h"
#include "logicnet/Payloads.h"

namespace inet::shape {

BlockInfo FindContours::describe() {
  return BlockInfo("Contours/FindContours",
                   "Traces the outlines of the white regions of a binary image (cv::findContours, Suzuki's "
                   "border following). The hierarchy row of contour i lists the indices of its next and "
                   "previous sibling, first child and parent, -1 where there is none.")
      .in(kImage, type::Image,
          "8-bit single-channel binary image: 0 background, one other value (1 or 255) foreground")
      .out(kContours, type::Contours, "The contours, points in pixels")
      .out(kHierarchy, type::Matrix, "N x 4 CV_32S matrix, one row per contour: next, previous, first child, parent")
      .out(kCount, type::Int, "Number of contours")
      .param(ParamSpec::choice("mode", {"external", "list", "ccomp", "tree"})
                 .withDoc("Which contours are retrieved and how they are related")
                 .withChoiceDocs({"outer contours only", "all contours, no hierarchy",
                                  "all, in two levels: outer borders and holes", "all, in the full nesting tree"}))
      .param(ParamSpec::choice("method", {"simple", "none", "tc89_l1", "tc89_kcos"})
                 .withDoc("How contour points are stored")
                 .withChoiceDocs({"straight runs reduced to their end points", "every border pixel",
                                  "Teh-Chin chain approximation (L1)", "Teh-Chin chain approximation (k-cos)"}));
}

void FindContours::process(ProcessContext& ctx) {
  const cv::Mat& in = requireBinary(ctx, kImage);
  static const int modes[] = {cv::RETR_EXTERNAL, cv::RETR_LIST, cv::RETR_CCOMP, cv::RETR_TREE};
  static const int methods[] = {cv::CHAIN_APPROX_SIMPLE, cv::CHAIN_APPROX_NONE, cv::CHAIN_APPROX_TC89_L1,
                                cv::CHAIN_APPROX_TC89_KCOS};
  Contours contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(in, contours, hierarchy, modes[param<int>("mode")], methods[param<int>("method")]);
  cv::Mat h(static_cast<int>(hierarchy.size()), 4, CV_32S);
  for (int i = 0; i < h.rows; ++i)
    for (int j = 0; j < 4; ++j) h.at<int>(i, j) = hierarchy[static_cast<std::size_t>(i)][j];
  auto n = static_cast<std::int64_t>(contours.size());
  ctx.out(kContours, std::move(contours));
  ctx.out(kHierarchy, std::move(h));
  ctx.out(kCount, n);
}

BlockInfo FilterContours::describe() {
  return BlockInfo("Contours/FilterContours",
                   "Keeps the contours whose area (cv::contourArea), closed perimeter (cv::arcLength) and "
                   "bounding-box aspect ratio (width / height of cv::boundingRect) all lie within the given "
                   "ranges. A maximum of 0 means no upper limit.")
      .in(kContoursIn, type::Contours, "Contours to filter")
      .out(kContoursOut, type::Contours, "The contours kept, in their input order")
      .out(kCount, type::Int, "Number of contours kept")
      .out(kIndices, type::Numbers, "Input index of each kept contour (to look it up in a hierarchy)")
      .param(ParamSpec::real("minArea", 0, 0, 1e12, 1).withDoc("Smallest area, in square pixels"))
      .param(ParamSpec::real("maxArea", 0, 0, 1e12, 1).withDoc("Largest area, in square pixels; 0 = no limit"))
      .param(ParamSpec::real("minPerimeter", 0, 0, 1e9, 1).withDoc("Smallest perimeter, in pixels"))
      .param(ParamSpec::real("maxPerimeter", 0, 0, 1e9, 1).withDoc("Largest perimeter, in pixels; 0 = no limit"))
      .param(ParamSpec::real("minAspect", 0, 0, 1e6, 0.1).withDoc("Smallest bounding-box width / height"))
      .param(ParamSpec::real("maxAspect", 0, 0, 1e6, 0.1).withDoc("Largest bounding-box width / height; 0 = no limit"));
}

void FilterContours::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContoursIn);
  double minA = param<double>("minArea"), maxA = param<double>("maxArea");
  double minP = param<double>("minPerimeter"), maxP = param<double>("maxPerimeter");
  double minR = param<double>("minAspect"), maxR = param<double>("maxAspect");
  auto inRange = [](double v, double lo, double hi) { return v >= lo && (hi <= 0 || v <= hi); };
  Contours kept;
  Numbers indices;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& c = in[i];
    if (c.empty()) continue;
    if (!inRange(cv::contourArea(c), minA, maxA)) continue;
    if (!inRange(cv::arcLength(c, true), minP, maxP)) continue;
    cv::Rect box = cv::boundingRect(c);
    if (!inRange(static_cast<double>(box.width) / box.height, minR, maxR)) continue;
    kept.push_back(c);
    indices.push_back(static_cast<double>(i));
  }
  auto n = static_cast<std::int64_t>(kept.size());
  ctx.out(kContoursOut, std::move(kept));
  ctx.out(kCount, n);
  ctx.out(kIndices, std::move(indices));
}

BlockInfo CountContours::describe() {
  return BlockInfo("Contours/CountContours", "The number of contours in a list (objects found, say).")
      .in(kContours, type::Contours, "Contours")
      .out(kCount, type::Int, "Number of contours");
}

void CountContours::process(ProcessContext& ctx) {
  ctx.out(kCount, static_cast<std::int64_t>(ctx.in<Contours>(kContours).size()));
}

BlockInfo ConvexHull::describe() {
  return BlockInfo("Contours/ConvexHull",
                   "The convex hull of each contour (cv::convexHull, Sklansky's algorithm): the smallest convex "
                   "polygon around its points.")
      .in(kContours, type::Contours, "Contours")
      .out(kHulls, type::Contours, "One hull per input contour, its corner points in pixels")
      .param(ParamSpec::boolean("clockwise", false)
                 .withDoc("Orientation of the hull in image coordinates (y down): clockwise or counter-clockwise"));
}

void ConvexHull::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContours);
  bool cw = param<bool>("clockwise");
  Contours hulls(in.size());
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!in[i].empty()) cv::convexHull(in[i], hulls[i], cw, true);
  ctx.out(kHulls, std::move(hulls));
}

BlockInfo ApproxPoly::describe() {
  return BlockInfo("Contours/ApproxPoly",
                   "Simplifies each contour to a polygon with fewer corners (cv::approxPolyDP, Douglas-Peucker): "
                   "no point of the contour lies farther than epsilon from the polygon.")
      .in(kContoursIn, type::Contours, "Contours")
      .out(kContoursOut, type::Contours, "One polygon per input contour, corners in pixels")
      .param(ParamSpec::real("epsilon", 0.02, 0, 100000, 0.01)
                 .withDoc("Largest distance between contour and polygon, in the unit of 'unit'"))
      .param(ParamSpec::choice("unit", {"fraction", "pixels"})
                 .withDoc("What 'epsilon' is measured in")
                 .withChoiceDocs({"a fraction of each contour's perimeter (0.02 = 2 %)", "pixels"}))
      .param(ParamSpec::boolean("closed", true).withDoc("Treat the contours as closed curves"));
}

void ApproxPoly::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContoursIn);
  double eps = param<double>("epsilon");
  bool fraction = param<int>("unit") == 0, closed = param<bool>("closed");
  Contours out(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i].empty()) continue;
    double e = fraction ? eps * cv::arcLength(in[i], closed) : eps;
    cv::approxPolyDP(in[i], out[i], e, closed);
  }
  ctx.out(kContoursOut, std::move(out));
}

BlockInfo LargestContours::describe() {
  return BlockInfo("Contours/LargestContours",
                   "The 'keep' contours of largest area (cv::contourArea), largest first; equal areas keep their "
                   "input order. Fewer come out when fewer go in.")
      .in(kContoursIn, type::Contours, "Contours")
      .out(kContoursOut, type::Contours, "The largest contours, by decreasing area")
      .out(kIndices, type::Numbers, "Input index of each contour given out")
      .out(kAreas, type::Numbers, "Area of each contour given out, in square pixels")
      .param(ParamSpec::integer("keep", 1, 1, 1000000).withDoc("How many contours to keep"));
}

void LargestContours::process(ProcessContext& ctx) {
  const Contours& in = ctx.in<Contours>(kContoursIn);
  std::vector<double> area(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) area[i] = in[i].empty() ? 0.0 : cv::contourArea(in[i]);
  std::vector<std::size_t> order(in.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  order.resize(std::min(order.size(), static_cast<std::size_t>(param<std::int64_t>("keep"))));
  Contours out;
  Numbers indices, areas;
  for (std::size_t i : order) {
    out.push_back(in[i]);
    indices.push_back(static_cast<double>(i));
    areas.push_back(area[i]);
  }
  ctx.out(kContoursOut, std::move(out));
  ctx.out(kIndices, std::move(indices));
  ctx.out(kAreas, std::move(areas));
}

}  // namespace inet::shape
