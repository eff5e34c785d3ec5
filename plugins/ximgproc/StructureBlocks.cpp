#include "StructureBlocks.h"

#include <opencv2/ximgproc.hpp>

#include "logicnet/Payloads.h"

namespace inet::ximgproc {

// --- Thinning ----------------------------------------------------------------------------------

BlockInfo Thinning::describe() {
  return BlockInfo("Morphology/Thinning",
                   "Thins the white regions of a binary image to curves one pixel wide along their middle "
                   "(cv::ximgproc::thinning): border pixels whose removal keeps the region connected are "
                   "peeled off in alternating sub-iterations until none is left. Unlike Morphology/Skeleton "
                   "the result is connected and one pixel thin. Every non-zero input pixel is foreground "
                   "(the block passes OpenCV (image != 0) * 255).")
      .in(kImage, type::Image, "Binary image, 8-bit single channel (CV_8UC1); non-zero = foreground")
      .out(kResult, type::Image, "Thinned image, 8-bit single channel: 255 on the thin curves, 0 elsewhere")
      .param(ParamSpec::choice("method", {"zhang-suen", "guo-hall"}, "zhang-suen")
                 .withDoc("Thinning algorithm")
                 .withChoiceDocs({"Zhang and Suen 1984 (THINNING_ZHANGSUEN)",
                                  "Guo and Hall 1989 (THINNING_GUOHALL): keeps diagonal lines a little better"}));
}

void Thinning::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireType(ctx, kImage, CV_8UC1, "a binary image; threshold it first (Segmentation/Threshold)");
  const cv::Mat binary = in != 0;  // OpenCV divides by 255: values below 128 would count as background
  cv::Mat out;
  cv::ximgproc::thinning(binary, out,
                         param<int>("method") == 0 ? cv::ximgproc::THINNING_ZHANGSUEN : cv::ximgproc::THINNING_GUOHALL);
  ctx.out(kResult, std::move(out));
}

// --- FastLineDetector --------------------------------------------------------------------------

BlockInfo FastLineDetector::describe() {
  return BlockInfo("Edges/FastLineDetector",
                   "Finds straight line segments in a gray image with the fast line detector of Lee et al. "
                   "(cv::ximgproc::createFastLineDetector()->detect): Canny edges are linked into chains, "
                   "which are split into straight pieces where they bend by more than 'distance-threshold' "
                   "pixels; pieces shorter than 'length-threshold' are dropped. Needs no edge map and no "
                   "Hough accumulator; each segment runs so that the brighter side is on its left.")
      .in(kImage, type::Image, "Gray image, 8-bit single channel (CV_8UC1)")
      .out(kSegments, type::Segments, "Line segments found, x1 y1 x2 y2 in pixels (sub-pixel)")
      .out(kCount, type::Int, "Number of segments")
      .param(ParamSpec::integer("length-threshold", 10, 1, 100000)
                 .withDoc("Shortest segment kept, in pixels"))
      .param(ParamSpec::real("distance-threshold", 1.41421356, 0, 100, 0.1)
                 .withDoc("Largest distance of an edge point from the fitted line, in pixels, before the chain "
                          "is split"))
      .param(ParamSpec::real("canny-low", 50, 0, 10000, 1)
                 .withDoc("Lower hysteresis threshold of the Canny edge detector, in gradient units "
                          "(Edges/Canny's 'threshold1')"))
      .param(ParamSpec::real("canny-high", 50, 0, 10000, 1)
                 .withDoc("Upper hysteresis threshold of the Canny edge detector, in gradient units"))
      // (OpenCV's aperture 0, "the input is an edge map already", is left out: its result changes
      // from call to call on the same image in OpenCV 4.6.)
      .param(ParamSpec::integer("canny-aperture", 3, 3, 7, 2)
                 .withDoc("Sobel aperture of the Canny detector, in pixels: 3, 5 or 7"))
      .param(ParamSpec::boolean("merge", false)
                 .withDoc("Merge segments that continue each other (do_merge)"));
}

void FastLineDetector::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireType(ctx, kImage, CV_8UC1, "an 8-bit gray image; convert with Color/ConvertColor");
  cv::Ptr<cv::ximgproc::FastLineDetector> fld = cv::ximgproc::createFastLineDetector(
      param<int>("length-threshold"), static_cast<float>(param<double>("distance-threshold")),
      param<double>("canny-low"), param<double>("canny-high"), param<int>("canny-aperture"), param<bool>("merge"));
  Segments segments;
  fld->detect(in, segments);
  const auto n = static_cast<std::int64_t>(segments.size());
  ctx.out(kSegments, std::move(segments));
  ctx.out(kCount, n);
}

}  // namespace inet::ximgproc
