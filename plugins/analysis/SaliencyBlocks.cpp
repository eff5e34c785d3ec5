#include "SaliencyBlocks.h"

#include <opencv2/saliency.hpp>

namespace inet::analysis {

namespace {

constexpr const char* kImageDoc = "Image, 8-bit gray or BGR (CV_8UC1 or CV_8UC3), at least 3x3 pixels";
constexpr const char* kBinaryDoc =
    "The salient region, 8-bit single channel (CV_8UC1), the image's size: 255 salient, 0 not "
    "(computeBinaryMap: the saliency values are clustered into 5 levels by k-means, then split by Otsu's "
    "threshold)";
constexpr const char* kBinaryText =
    " The binary map comes from StaticSaliency::computeBinaryMap, whose k-means starts from random centres: "
    "the block draws them from a generator seeded with OpenCV's default state (cv::RNG()), so the map is "
    "the same on every run and every thread.";

/// The binary map of `map` by computeBinaryMap, its k-means started from cv::RNG()'s state; the caller's
/// thread generator is left as it was.
cv::Mat binaryMap(cv::saliency::StaticSaliency& s, const cv::Mat& map) {
  cv::RNG& rng = cv::theRNG();
  const std::uint64_t callerState = rng.state;
  rng.state = cv::RNG().state;
  cv::Mat binary;
  try {
    s.computeBinaryMap(map, binary);
  } catch (...) {
    rng.state = callerState;
    throw;
  }
  rng.state = callerState;
  return binary;
}

const cv::Mat& saliencyInput(const ProcessContext& ctx, int i) {
  const cv::Mat& m = require8Bit(ctx, i, {1, 3}, "8-bit gray or BGR (CV_8UC1 or CV_8UC3)");
  requireMinSize(ctx, i, 3, "a saliency map");
  return m;
}

}  // namespace

BlockInfo SpectralResidual::describe() {
  return BlockInfo("Saliency/SpectralResidual",
                   std::string("Finds what stands out of an image by its spectral residual "
                               "(cv::saliency::StaticSaliencySpectralResidual::computeSaliency; Hou and Zhang, "
                               "2007): the gray image is shrunk to 'width' x 'height', the logarithm of its "
                               "Fourier amplitude minus its local mean (the part that is not the smooth 1/f "
                               "spectrum of natural images) is transformed back with the original phase, "
                               "squared, blurred and stretched to 0..1, and enlarged to the image's size. Fast "
                               "and coarse: it marks the regions worth a look, not their exact outline.") +
                       kBinaryText)
      .in(kImage, type::Image, kImageDoc)
      .out(kSaliency, type::Image,
           "Saliency map, 32-bit float (CV_32FC1), the image's size, values 0 (background) to 1 (most salient)")
      .out(kBinary, type::Image, kBinaryDoc)
      .param(ParamSpec::integer("width", 64, 8, 1024)
                 .withDoc("Width in pixels (8 to 1024) of the shrunk image the spectrum is taken of; OpenCV's "
                          "default 64. Larger values find smaller salient details"))
      .param(ParamSpec::integer("height", 64, 8, 1024)
                 .withDoc("Height in pixels (8 to 1024) of the shrunk image; OpenCV's default 64"));
}

void SpectralResidual::run(ProcessContext& ctx) {
  const cv::Mat& in = saliencyInput(ctx, kImage);
  cv::Ptr<cv::saliency::StaticSaliencySpectralResidual> s = cv::saliency::StaticSaliencySpectralResidual::create();
  s->setImageWidth(param<int>("width"));
  s->setImageHeight(param<int>("height"));
  cv::Mat map;
  if (!s->computeSaliency(in, map) || map.empty())
    throw Error("StaticSaliencySpectralResidual::computeSaliency gave no map for input '" + inputName(ctx, kImage) +
                "' (" + describeMat(in) + ")");
  cv::Point bad;
  if (!cv::checkRange(map, true, &bad))
    throw Error("input '" + inputName(ctx, kImage) + "' (" + describeMat(in) +
                ") has no spectral residual: its saliency map is not finite (a constant image?)");
  cv::Mat binary = binaryMap(*s, map);
  ctx.out(kSaliency, std::move(map));
  ctx.out(kBinary, std::move(binary));
}

BlockInfo FineGrained::describe() {
  return BlockInfo("Saliency/FineGrained",
                   std::string("Finds what stands out of an image by centre-surround differences of its "
                               "intensity (cv::saliency::StaticSaliencyFineGrained::computeSaliency; Montabone "
                               "and Soto, 2010, after Itti's model): the gray image is smoothed twice, and at "
                               "six scales (surrounds reaching 12 to 112 pixels from it) each pixel's brightness is compared "
                               "with the mean of its surround, computed on an integral image; the 'on' (brighter "
                               "than the surround) and 'off' (darker) differences are summed over the scales "
                               "and combined. Keeps the full resolution: outlines and fine detail are kept, "
                               "unlike Saliency/SpectralResidual.") +
                       kBinaryText)
      .in(kImage, type::Image, std::string(kImageDoc) + ", not constant")
      .out(kSaliency, type::Image,
           "Saliency map, 32-bit float (CV_32FC1), the image's size, values 0 to 1 (multiples of 1/255)")
      .out(kBinary, type::Image, kBinaryDoc);
}

void FineGrained::run(ProcessContext& ctx) {
  const cv::Mat& in = saliencyInput(ctx, kImage);
  // OpenCV divides by the largest centre-surround difference, which is 0 on a constant image.
  requireNotConstant(ctx, kImage, "nothing stands out of it");
  cv::Ptr<cv::saliency::StaticSaliencyFineGrained> s = cv::saliency::StaticSaliencyFineGrained::create();
  cv::Mat map;
  if (!s->computeSaliency(in, map) || map.empty())
    throw Error("StaticSaliencyFineGrained::computeSaliency gave no map for input '" + inputName(ctx, kImage) +
                "' (" + describeMat(in) + ")");
  cv::Mat binary = binaryMap(*s, map);
  ctx.out(kSaliency, std::move(map));
  ctx.out(kBinary, std::move(binary));
}

}  // namespace inet::analysis
