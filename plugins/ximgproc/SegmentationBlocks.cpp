#include "SegmentationBlocks.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace inet::ximgproc {

// --- NiblackThreshold --------------------------------------------------------------------------

BlockInfo NiblackThreshold::describe() {
  return BlockInfo("Segmentation/NiblackThreshold",
                   "Thresholds each pixel against a level computed from the mean m and the standard deviation "
                   "s of the block-size x block-size window around it (cv::ximgproc::niBlackThreshold): Niblack "
                   "T = m + k s; Sauvola T = m (1 + k (s / r - 1)); Wolf T = m + k (s / s_max - 1) (m - min), "
                   "over the whole image's largest s and smallest gray value; NICK T = m + k sqrt(s^2 + m^2). "
                   "Made for documents under uneven light: text stays readable where one global threshold "
                   "loses it. Pixels above T become 'max-value' (or 0 with 'invert').")
      .in(kImage, type::Image, "Gray image, 8-bit with one channel (CV_8UC1)")
      .out(kResult, type::Image, "Binary image, 8-bit single channel: 'max-value' and 0")
      .param(ParamSpec::choice("method", {"niblack", "sauvola", "wolf", "nick"}, "sauvola")
                 .withDoc("Formula of the local threshold T (see above)")
                 .withChoiceDocs({"Niblack 1985 (BINARIZATION_NIBLACK): k about -0.2 for dark text",
                                  "Sauvola 1997 (BINARIZATION_SAUVOLA): k about 0.2 to 0.5, uses 'r'",
                                  "Wolf 2004 (BINARIZATION_WOLF): k about 0.5",
                                  "NICK, Khurshid 2009 (BINARIZATION_NICK): k about -0.1 to -0.2"}))
      .param(ParamSpec::integer("block-size", 31, 3, 401, 2)
                 .withDoc("Side of the window the mean and deviation are taken over, in pixels (odd): about "
                          "the size of a character or larger"))
      .param(ParamSpec::real("k", 0.2, -2, 2, 0.05)
                 .withDoc("Weight of the standard deviation in T (no unit); its sign and size depend on the "
                          "method, see 'method'"))
      .param(ParamSpec::real("r", 128, 1, 255, 1)
                 .withDoc("Dynamic range of the standard deviation, in gray levels (Sauvola only; 128 for "
                          "8-bit images)"))
      .param(ParamSpec::real("max-value", 255, 1, 255, 1)
                 .withDoc("Value of the pixels above the threshold (below it with 'invert'), in gray levels"))
      .param(ParamSpec::boolean("invert", false)
                 .withDoc("Give 'max-value' to the pixels at or below the threshold instead (THRESH_BINARY_INV): "
                          "dark text becomes white"));
}

void NiblackThreshold::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireType(ctx, kImage, CV_8UC1, "an 8-bit gray image; convert with Color/ConvertColor");
  const int block = param<int>("block-size");
  if (block > std::min(in.rows, in.cols))
    throw Error("'block-size' (" + std::to_string(block) + ") is larger than input '" + inputName(ctx, kImage) +
                "' (" + describeMat(in) + ")");
  static const int methods[] = {cv::ximgproc::BINARIZATION_NIBLACK, cv::ximgproc::BINARIZATION_SAUVOLA,
                                cv::ximgproc::BINARIZATION_WOLF, cv::ximgproc::BINARIZATION_NICK};
  cv::Mat out;
  cv::ximgproc::niBlackThreshold(in, out, param<double>("max-value"),
                                 param<bool>("invert") ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY, block,
                                 param<double>("k"), methods[param<int>("method")], param<double>("r"));
  ctx.out(kResult, std::move(out));
}

// --- Superpixels -------------------------------------------------------------------------------

BlockInfo Superpixels::describe() {
  return BlockInfo("Segmentation/Superpixels",
                   "Splits an image into superpixels, compact regions of similar colour about 'region-size' "
                   "pixels wide (cv::ximgproc::createSuperpixelSLIC, then iterate, "
                   "enforceLabelConnectivity, getLabels and getLabelContourMask). The clustering starts from a "
                   "grid of region-size x region-size cells and moves their borders to colour edges; an image "
                   "of W x H pixels gives about W H / region-size^2 superpixels. OpenCV advises a 3x3 Gaussian "
                   "blur and a conversion to CIE L*a*b* (Color/ConvertColor) first for colour images.")
      .in(kImage, type::Image, "Image to split: 8-bit or 32-bit float, 1 to 4 channels (BGR or L*a*b* for colour)")
      .out(kLabels, type::Image,
           "Superpixel of every pixel, 32-bit signed integer (CV_32SC1), same size: 0 to count - 1")
      .out(kCount, type::Int, "Number of superpixels")
      .out(kContours, type::Image,
           "Superpixel borders: 8-bit single-channel mask (CV_8UC1), 255 on the borders, 0 elsewhere")
      // (LSC, cv::ximgproc::createSuperpixelLSC, is left out: in OpenCV 4.6 its labels change from
      // call to call on the same image.)
      .param(ParamSpec::choice("algorithm", {"slic", "slico", "mslic"}, "slico")
                 .withDoc("Clustering algorithm")
                 .withChoiceDocs({"SLIC of Achanta et al. (SLIC): compactness set by 'ruler'",
                                  "zero-parameter SLIC (SLICO): adapts the compactness to each region, 'ruler' "
                                  "unused",
                                  "manifold SLIC (MSLIC): smaller superpixels where the content is detailed; "
                                  "several times slower"}))
      .param(ParamSpec::integer("region-size", 20, 2, 1000)
                 .withDoc("Average superpixel width, in pixels"))
      .param(ParamSpec::real("ruler", 10, 0.01, 1000, 1)
                 .withDoc("Smoothness (compactness) of SLIC and MSLIC superpixels, no unit: larger = squarer "
                          "superpixels, smaller = closer to the colour edges"))
      .param(ParamSpec::integer("iterations", 10, 1, 100)
                 .withDoc("Number of clustering iterations; 10 is usually enough"))
      .param(ParamSpec::integer("min-element-size", 25, 0, 100)
                 .withDoc("Superpixels smaller than this percentage of region-size^2 are merged into a "
                          "neighbour (enforceLabelConnectivity), which also makes every superpixel connected; "
                          "0 = no merging"))
      .param(ParamSpec::boolean("thick-contours", true)
                 .withDoc("Mark the border pixels on both sides of each border in 'contours' (two pixels "
                          "wide); off: one pixel wide"));
}

void Superpixels::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_32F}, "8-bit or 32-bit float; convert with Arithmetic/ConvertDepth");
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  const int size = param<int>("region-size");
  if (size > std::max(in.rows, in.cols))
    throw Error("'region-size' (" + std::to_string(size) + ") is larger than input '" + inputName(ctx, kImage) +
                "' (" + describeMat(in) + ")");
  const int algorithm = param<int>("algorithm");
  const int iterations = param<int>("iterations"), minSize = param<int>("min-element-size");
  const bool thick = param<bool>("thick-contours");
  static const int kinds[] = {cv::ximgproc::SLIC, cv::ximgproc::SLICO, cv::ximgproc::MSLIC};
  cv::Ptr<cv::ximgproc::SuperpixelSLIC> slic =
      cv::ximgproc::createSuperpixelSLIC(in, kinds[algorithm], size, static_cast<float>(param<double>("ruler")));
  slic->iterate(iterations);
  if (minSize > 0) slic->enforceLabelConnectivity(minSize);
  cv::Mat labels, contours;
  slic->getLabels(labels);
  slic->getLabelContourMask(contours, thick);
  const int count = slic->getNumberOfSuperpixels();
  ctx.out(kLabels, std::move(labels));
  ctx.out(kCount, std::int64_t{count});
  ctx.out(kContours, std::move(contours));
}

// --- GraphSegmentation -------------------------------------------------------------------------

BlockInfo GraphSegmentation::describe() {
  return BlockInfo("Segmentation/GraphSegmentation",
                   "Splits an image into regions by the graph-based segmentation of Felzenszwalb and "
                   "Huttenlocher (cv::ximgproc::segmentation::createGraphSegmentation, processImage): the "
                   "image is smoothed by a Gaussian of 'sigma', the pixels are the nodes of a graph whose "
                   "edges to their 8 neighbours weigh the colour difference, and regions are merged along "
                   "the lightest edges while the edge between them is lighter than their inner variation "
                   "plus k / region size. Larger k gives fewer, larger regions; regions smaller than "
                   "'min-size' pixels are merged into a neighbour. Regions need not be compact.")
      .in(kImage, type::Image, "Image to split: 8-bit, 16-bit unsigned or 32-bit float, 1 or 3 channels")
      .out(kLabels, type::Image, "Region of every pixel, 32-bit signed integer (CV_32SC1), same size: 0 to count - 1")
      .out(kCount, type::Int, "Number of regions")
      .param(ParamSpec::real("sigma", 0.5, 0, 10, 0.1)
                 .withDoc("Standard deviation of the Gaussian smoothing before the segmentation, in pixels; 0 = "
                          "none"))
      .param(ParamSpec::real("k", 300, 1, 1e6, 50)
                 .withDoc("Scale of the merging threshold, in colour-difference units times pixels: larger = "
                          "fewer, larger regions"))
      .param(ParamSpec::integer("min-size", 100, 1, 1000000)
                 .withDoc("Smallest region, in pixels; smaller ones are merged into a neighbour"));
}

void GraphSegmentation::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F}, "8-bit, 16-bit unsigned or 32-bit float");
  requireChannels(ctx, kImage, {1, 3});
  cv::Ptr<cv::ximgproc::segmentation::GraphSegmentation> gs = cv::ximgproc::segmentation::createGraphSegmentation(
      param<double>("sigma"), static_cast<float>(param<double>("k")), param<int>("min-size"));
  cv::Mat labels;
  gs->processImage(in, labels);
  double lo = 0, hi = -1;
  cv::minMaxLoc(labels, &lo, &hi);
  ctx.out(kLabels, std::move(labels));
  ctx.out(kCount, static_cast<std::int64_t>(hi) + 1);
}

}  // namespace inet::ximgproc
