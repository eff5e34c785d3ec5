#include "RegionBlocks.h"

#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"

namespace inet::segmentation {

BlockInfo ConnectedComponents::describe() {
  return BlockInfo("Segmentation/ConnectedComponents",
                   "Labels the connected regions of non-zero pixels of a binary image and measures each one "
                   "(cv::connectedComponentsWithStats). Label 0 is the background (the zero pixels); the "
                   "statistics are listed in label order.")
      .in(kImage, type::Image, "8-bit single-channel binary image; every non-zero pixel is foreground")
      .out(kLabels, type::Image, "Label of every pixel, CV_32S, same size; 0 = background, 1..n = components")
      .out(kCount, type::Int, "Number of components (without the background when 'dropBackground' is on)")
      .out(kAreas, type::Numbers, "Area of each component in pixels")
      .out(kBoxes, type::Rects, "Bounding box of each component, in pixels")
      .out(kCentroids, type::Points2D, "Centroid of each component, in pixels")
      .param(ParamSpec::choice("connectivity", {"8", "4"})
                 .withDoc("Which neighbours join a region")
                 .withChoiceDocs({"the 8 neighbours, diagonals included", "the 4 horizontal and vertical neighbours"}))
      .param(ParamSpec::boolean("dropBackground", true)
                 .withDoc("Leave label 0 (the background) out of 'count' and the statistics; the first entry is "
                          "then label 1"));
}

void ConnectedComponents::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC1, "threshold the image first");
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  cv::Mat labels, stats, centroids;
  int n =
      cv::connectedComponentsWithStats(in, labels, stats, centroids, param<int>("connectivity") == 0 ? 8 : 4, CV_32S);
  int first = param<bool>("dropBackground") ? 1 : 0;
  Numbers areas;
  Rects boxes;
  Points2D points;
  for (int i = first; i < n; ++i) {
    const int* s = stats.ptr<int>(i);
    areas.push_back(s[cv::CC_STAT_AREA]);
    boxes.emplace_back(s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT]);
    const double* c = centroids.ptr<double>(i);
    points.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]));
  }
  ctx.out(kLabels, std::move(labels));
  ctx.out(kCount, std::int64_t{n - first});
  ctx.out(kAreas, std::move(areas));
  ctx.out(kBoxes, std::move(boxes));
  ctx.out(kCentroids, std::move(points));
}

BlockInfo DistanceTransform::describe() {
  return BlockInfo("Segmentation/DistanceTransform",
                   "For every non-zero pixel, the distance to the nearest zero pixel (cv::distanceTransform). "
                   "With L1 and C the result is exact with any mask; the mask size matters for L2 only.")
      .in(kImageIn, type::Image, "8-bit single-channel binary image; zero pixels are the distance origins")
      .out(kImageOut, type::Image, "Distances in pixels, CV_32F, same size; 0 on zero pixels")
      .param(ParamSpec::choice("distance", {"L2", "L1", "C"}, "L2")
                 .withDoc("The metric")
                 .withChoiceDocs({"Euclidean", "city block: |dx| + |dy|", "chessboard: max(|dx|, |dy|)"}))
      .param(ParamSpec::choice("mask", {"3", "5", "precise"}, "3")
                 .withDoc("Mask the distance is propagated with (L2 only)")
                 .withChoiceDocs(
                     {"3x3 approximation (fast, coarse)", "5x5 approximation (better)", "exact Euclidean distance"}));
}

void DistanceTransform::process(ProcessContext& ctx) {
  requireType(ctx, kImageIn, CV_8UC1, "threshold the image first");
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  static const int distances[] = {cv::DIST_L2, cv::DIST_L1, cv::DIST_C};
  static const int masks[] = {cv::DIST_MASK_3, cv::DIST_MASK_5, cv::DIST_MASK_PRECISE};
  cv::Mat out;
  cv::distanceTransform(in, out, distances[param<int>("distance")], masks[param<int>("mask")], CV_32F);
  ctx.out(kImageOut, std::move(out));
}

BlockInfo Watershed::describe() {
  return BlockInfo("Segmentation/Watershed",
                   "Grows labelled seed regions over a colour image until they meet (cv::watershed, Meyer's "
                   "marker-based flooding). Seeds are positive labels in 'markers'; 0 marks the unknown pixels "
                   "to be assigned.")
      .in(kImage, type::Image, "8-bit 3-channel (BGR) image")
      .in(kMarkersIn, type::Image,
          "Seed labels, CV_32S single channel, same size as 'image' (e.g. from ConnectedComponents): "
          "> 0 seed of that region, 0 unknown")
      .out(kMarkersOut, type::Image, "Region label of every pixel, CV_32S; -1 on the boundaries between regions");
}

void Watershed::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC3, "convert gray images to BGR first");
  requireType(ctx, kMarkersIn, CV_32SC1, "labels from ConnectedComponents are CV_32S");
  requireSameSize(ctx, kImage, kMarkersIn);
  const cv::Mat& img = ctx.in<cv::Mat>(kImage);
  const cv::Mat& markers = ctx.in<cv::Mat>(kMarkersIn);
  cv::Mat out = markers.clone();  // cv::watershed writes into the markers; the input stays untouched
  cv::watershed(img, out);
  ctx.out(kMarkersOut, std::move(out));
}

BlockInfo FloodFill::describe() {
  return BlockInfo("Segmentation/FloodFill",
                   "Fills the connected region around a seed pixel with a value (cv::floodFill). A neighbour "
                   "joins the region when it lies within [-loDiff, +upDiff] of the pixel it is reached from "
                   "('floating') or of the seed ('fixed'). Works on a copy: the input image is never changed.")
      .in(kImageIn, type::Image, "8-bit or 32-bit float image with 1 or 3 channels")
      .out(kImageOut, type::Image, "Copy of the input with the region set to 'value'")
      .out(kMask, type::Image, "8-bit single-channel image, same size: 255 in the filled region, 0 elsewhere")
      .out(kArea, type::Int, "Number of pixels filled")
      .param(ParamSpec::integer("x", 0, 0, 100000).withDoc("Seed column in pixels (must lie inside the image)"))
      .param(ParamSpec::integer("y", 0, 0, 100000).withDoc("Seed row in pixels (must lie inside the image)"))
      .param(ParamSpec::real("value", 255, -1e6, 1e6, 1)
                 .withDoc("Value written into the region, in every channel (saturated for 8-bit images)"))
      .param(ParamSpec::real("loDiff", 20, 0, 1e6, 1).withDoc("Largest step down still joined, in pixel units"))
      .param(ParamSpec::real("upDiff", 20, 0, 1e6, 1).withDoc("Largest step up still joined, in pixel units"))
      .param(ParamSpec::choice("connectivity", {"4", "8"})
                 .withDoc("Which neighbours are visited")
                 .withChoiceDocs({"horizontal and vertical", "also diagonal"}))
      .param(ParamSpec::choice("range", {"floating", "fixed"})
                 .withDoc("What a neighbour is compared with")
                 .withChoiceDocs({"the pixel it is reached from", "the seed pixel"}));
}

void FloodFill::process(ProcessContext& ctx) {
  requireDepth(ctx, kImageIn, {CV_8U, CV_32F});
  requireChannels(ctx, kImageIn, {1, 3});
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  int x = param<int>("x"), y = param<int>("y");
  if (x >= in.cols || y >= in.rows)
    throw Error("seed (" + std::to_string(x) + ", " + std::to_string(y) + ") lies outside the " +
                std::to_string(in.cols) + "x" + std::to_string(in.rows) + " image");
  int flags = (param<int>("connectivity") == 0 ? 4 : 8) | (255 << 8);
  if (param<int>("range") == 1) flags |= cv::FLOODFILL_FIXED_RANGE;
  cv::Mat out = in.clone();  // cv::floodFill fills in place; the input is shared and must stay as it is
  cv::Mat mask = cv::Mat::zeros(in.rows + 2, in.cols + 2, CV_8UC1);
  double lo = param<double>("loDiff"), up = param<double>("upDiff");
  int area = cv::floodFill(out, mask, cv::Point(x, y), cv::Scalar::all(param<double>("value")), nullptr,
                           cv::Scalar::all(lo), cv::Scalar::all(up), flags);
  ctx.out(kImageOut, std::move(out));
  ctx.out(kMask, mask(cv::Rect(1, 1, in.cols, in.rows)));  // cv::floodFill's mask has a 1-pixel frame
  ctx.out(kArea, std::int64_t{area});
}

BlockInfo GrabCut::describe() {
  return BlockInfo("Segmentation/GrabCut",
                   "Separates a foreground object from the background (cv::grabCut): everything outside the "
                   "rectangle is background, the inside is split by iterated graph cuts over colour models. "
                   "The colour models start from a fixed random seed, so equal inputs give equal masks.")
      .in(kImage, type::Image, "8-bit 3-channel (BGR) image")
      .out(kMask, type::Image, "8-bit single-channel, same size: 255 on (probable) foreground, 0 elsewhere")
      .out(kLabels, type::Image,
           "8-bit single-channel grabCut labels: 0 background, 1 foreground, 2 probable background, "
           "3 probable foreground")
      .param(ParamSpec::integer("x", 0, 0, 100000).withDoc("Left edge of the rectangle around the object, pixels"))
      .param(ParamSpec::integer("y", 0, 0, 100000).withDoc("Top edge of the rectangle, pixels"))
      .param(ParamSpec::integer("width", 100, 1, 100000).withDoc("Rectangle width in pixels (clipped to the image)"))
      .param(ParamSpec::integer("height", 100, 1, 100000).withDoc("Rectangle height in pixels (clipped to the image)"))
      .param(ParamSpec::integer("iterations", 5, 1, 100).withDoc("Number of graph-cut iterations"));
}

void GrabCut::process(ProcessContext& ctx) {
  requireType(ctx, kImage, CV_8UC3, "convert gray images to BGR first");
  const cv::Mat& in = ctx.in<cv::Mat>(kImage);
  cv::Rect rect(param<int>("x"), param<int>("y"), param<int>("width"), param<int>("height"));
  cv::Rect inside = rect & cv::Rect(0, 0, in.cols, in.rows);
  if (inside.empty())
    throw Error("the rectangle (" + std::to_string(rect.x) + ", " + std::to_string(rect.y) + ", " +
                std::to_string(rect.width) + "x" + std::to_string(rect.height) + ") lies outside the " +
                std::to_string(in.cols) + "x" + std::to_string(in.rows) + " image");
  if (inside.area() == in.cols * in.rows)
    throw Error("the rectangle covers the whole image: grabCut needs some background outside it");
  cv::Mat labels, bgd, fgd;
  // grabCut seeds its colour models with k-means, which draws from the thread's cv::theRNG().
  cv::RNG saved = cv::theRNG();
  cv::theRNG() = cv::RNG();
  try {
    cv::grabCut(in, labels, inside, bgd, fgd, param<int>("iterations"), cv::GC_INIT_WITH_RECT);
  } catch (const cv::Exception& e) {
    cv::theRNG() = saved;
    throw Error(std::string("grabCut failed: ") + e.err);
  }
  cv::theRNG() = saved;
  cv::Mat mask = (labels & 1) * 255;  // GC_FGD (1) and GC_PR_FGD (3) have bit 0 set
  ctx.out(kMask, std::move(mask));
  ctx.out(kLabels, std::move(labels));
}

}  // namespace inet::segmentation
