#include "MeasureBlocks.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "MeasureCommon.h"
#include "logicnet/Payloads.h"

namespace inet::measure {

namespace {

/// Shannon entropy in bits of a histogram of non-negative counts; `what` names it in errors.
double entropyBits(const float* bins, std::size_t n, const std::string& what) {
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(bins[i] >= 0)) throw Error(what + " has a negative or invalid bin " + std::to_string(i));
    total += bins[i];
  }
  if (total <= 0) throw Error(what + " is empty (all bins are 0)");
  double h = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (bins[i] > 0) {
      double p = bins[i] / total;
      h -= p * std::log2(p);
    }
  return h;
}

}  // namespace

BlockInfo Histogram::describe() {
  return BlockInfo("Measure/Histogram",
                   "Counts the pixels of one channel in equal bins over [low, high) (cv::calcHist); values outside "
                   "the range are not counted. Also gives the centre of the fullest bin as a criterion.")
      .in(kImage, type::Image, "Image, 8-bit, 16-bit unsigned or 32-bit float, 1 to 4 channels")
      .in(kMask, type::Image, "Optional 8-bit single-channel mask of the image's size: only its non-zero pixels count",
          true)
      .out(kHistogram, type::Histogram, "The histogram: counts per bin and the range")
      .out(kMatrix, type::Matrix, "The counts as a bins x 1 CV_32F matrix, as cv::calcHist gives them")
      .out(kMode, type::Double, "Centre of the fullest bin (image units); the lowest such bin on a tie")
      .param(ParamSpec::integer("channel", 0, 0, 3).withDoc("Channel to count, 0 to channels - 1"))
      .param(ParamSpec::integer("bins", 256, 1, 65536).withDoc("Number of equal bins, 1 to 65536"))
      .param(ParamSpec::real("low", 0, -1e9, 1e9, 1).withDoc("Lower edge of the first bin, inclusive (image units)"))
      .param(ParamSpec::real("high", 256, -1e9, 1e9, 1)
                 .withDoc("Upper edge of the last bin, exclusive (image units); must exceed 'low'"));
}

void Histogram::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  int d = in.depth();
  if (d != CV_8U && d != CV_16U && d != CV_32F)
    throw Error("input 'image' must be 8-bit, 16-bit unsigned or 32-bit float, got " + cv::typeToString(in.type()));
  int channel = param<int>("channel");
  if (channel >= in.channels())
    throw Error("parameter 'channel' is " + std::to_string(channel) + " but input 'image' has " +
                std::to_string(in.channels()) + " channel(s)");
  double low = param<double>("low"), high = param<double>("high");
  if (!(high > low))
    throw Error("parameter 'high' (" + std::to_string(high) + ") must be greater than 'low' (" + std::to_string(low) +
                ")");
  cv::Mat mask = evaluatedMask(ctx, kMask, in);
  int bins = param<int>("bins");
  float range[] = {static_cast<float>(low), static_cast<float>(high)};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&in, 1, &channel, mask, hist, 1, &bins, ranges, true, false);
  inet::Histogram h;
  h.low = low;
  h.high = high;
  h.bins.assign(hist.begin<float>(), hist.end<float>());
  int fullest = 0;
  for (int i = 1; i < bins; ++i)
    if (h.bins[static_cast<std::size_t>(i)] > h.bins[static_cast<std::size_t>(fullest)]) fullest = i;
  double width = (high - low) / bins;
  ctx.out(kHistogram, std::move(h));
  ctx.out(kMatrix, std::move(hist));
  ctx.out(kMode, low + (fullest + 0.5) * width);
}

BlockInfo Entropy::describe() {
  return BlockInfo("Measure/Entropy",
                   "Shannon entropy of the gray-level histogram of an 8-bit image: -sum p log2 p over its 256 "
                   "levels. 0 for a flat image, 8 when every level is equally frequent.")
      .in(kImage, type::Image, "8-bit single-channel image")
      .in(kMask, type::Image, "Optional 8-bit single-channel mask of the image's size: only its non-zero pixels count",
          true)
      .out(kEntropy, type::Double, "Entropy in bits, 0 to 8");
}

void Entropy::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat mask = evaluatedMask(ctx, kMask, in);
  int channel = 0, bins = 256;
  float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&in, 1, &channel, mask, hist, 1, &bins, ranges, true, false);
  ctx.out(kEntropy, entropyBits(hist.ptr<float>(), 256, "the histogram"));
}

BlockInfo HistogramEntropy::describe() {
  return BlockInfo("Measure/HistogramEntropy",
                   "Shannon entropy of a histogram: -sum p log2 p with p = count / total over its bins. 0 when "
                   "every count is in one bin, log2(bins) when all bins are equal.")
      .in(kHistogram, type::Histogram, "Histogram with non-negative counts, at least one of them above 0")
      .out(kEntropy, type::Double, "Entropy in bits, 0 to log2(bins)");
}

void HistogramEntropy::process(ProcessContext& ctx) {
  const auto& h = ctx.in<inet::Histogram>(kHistogram);
  if (h.bins.empty()) throw Error("input 'histogram' has no bins");
  std::vector<float> bins(h.bins.begin(), h.bins.end());
  ctx.out(kEntropy, entropyBits(bins.data(), bins.size(), "input 'histogram'"));
}

BlockInfo MeanStdDev::describe() {
  return BlockInfo("Measure/MeanStdDev",
                   "Mean and standard deviation of each channel (cv::meanStdDev), optionally only over the pixels "
                   "of a mask. The values of channel 0 are also given as single numbers.")
      .in(kImage, type::Image, "Image, any depth, 1 to 4 channels")
      .in(kMask, type::Image, "Optional 8-bit single-channel mask of the image's size: only its non-zero pixels count",
          true)
      .out(kMeans, type::Numbers, "Mean of each channel (image units)")
      .out(kStddevs, type::Numbers, "Standard deviation of each channel (image units, population formula)")
      .out(kMean, type::Double, "Mean of channel 0 (image units)")
      .out(kStddev, type::Double, "Standard deviation of channel 0 (image units)");
}

void MeanStdDev::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.channels() > 4) throw Error("input 'image' must have 1 to 4 channels, got " + std::to_string(in.channels()));
  cv::Mat mask = evaluatedMask(ctx, kMask, in);
  cv::Scalar mean, dev;
  cv::meanStdDev(in, mean, dev, mask);
  Numbers means(mean.val, mean.val + in.channels()), devs(dev.val, dev.val + in.channels());
  ctx.out(kMeans, std::move(means));
  ctx.out(kStddevs, std::move(devs));
  ctx.out(kMean, mean[0]);
  ctx.out(kStddev, dev[0]);
}

BlockInfo CountNonZero::describe() {
  return BlockInfo("Measure/CountNonZero",
                   "Counts the non-zero pixels of a single-channel image (cv::countNonZero), e.g. the foreground of "
                   "a binary mask, and their share of the image area.")
      .in(kImage, type::Image, "Single-channel image, any depth")
      .out(kCount, type::Int, "Number of non-zero pixels")
      .out(kRatio, type::Double, "count / (width x height), 0 to 1");
}

void CountNonZero::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireSingleChannel(ctx, kImage, in);
  int n = cv::countNonZero(in);
  ctx.out(kCount, std::int64_t{n});
  ctx.out(kRatio, static_cast<double>(n) / static_cast<double>(in.total()));
}

BlockInfo Sharpness::describe() {
  return BlockInfo("Measure/Sharpness",
                   "Focus measure: the variance of the Laplacian of a gray image (cv::Laplacian to 64-bit float, "
                   "then cv::meanStdDev). Sharper images have stronger edges and a larger variance; use it as the "
                   "criterion of a focus or blur loop.")
      .in(kImage, type::Image, "Single-channel image, 8-bit, 16-bit or float")
      .out(kSharpness, type::Double, "Variance of the Laplacian (squared image units), >= 0")
      .param(ParamSpec::integer("ksize", 1, 1, 31, 2)
                 .withDoc("Aperture of the Laplacian in pixels, odd, 1 to 31 (1 = the 3x3 four-neighbour kernel)"));
}

void Sharpness::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireSingleChannel(ctx, kImage, in);
  int d = in.depth();
  if (d != CV_8U && d != CV_16U && d != CV_16S && d != CV_32F && d != CV_64F)
    throw Error("input 'image' must be 8-bit, 16-bit or float, got " + cv::typeToString(in.type()));
  cv::Mat lap;
  cv::Laplacian(in, lap, CV_64F, param<int>("ksize"));
  cv::Scalar mean, dev;
  cv::meanStdDev(lap, mean, dev);
  ctx.out(kSharpness, dev[0] * dev[0]);
}

BlockInfo Contrast::describe() {
  return BlockInfo("Measure/Contrast",
                   "Global contrast of a gray image. RMS contrast: the standard deviation of the intensities "
                   "normalised to [0, 1] (8-bit divided by 255, 16-bit by 65535, float taken as is). Michelson "
                   "contrast: (max - min) / (max + min), 0 when both are 0.")
      .in(kImage, type::Image, "Single-channel image, 8-bit, 16-bit unsigned or float (float in [0, 1])")
      .out(kRms, type::Double, "RMS contrast, 0 to 0.5 for intensities in [0, 1]")
      .out(kMichelson, type::Double, "Michelson contrast, 0 to 1 for non-negative intensities");
}

void Contrast::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireSingleChannel(ctx, kImage, in);
  double scale = 1;
  switch (in.depth()) {
    case CV_8U:
      scale = 1.0 / 255;
      break;
    case CV_16U:
      scale = 1.0 / 65535;
      break;
    case CV_32F:
    case CV_64F:
      break;
    default:
      throw Error("input 'image' must be 8-bit, 16-bit unsigned or float, got " + cv::typeToString(in.type()));
  }
  cv::Scalar mean, dev;
  cv::meanStdDev(in, mean, dev);
  double lo = 0, hi = 0;
  cv::minMaxLoc(in, &lo, &hi);
  ctx.out(kRms, dev[0] * scale);
  ctx.out(kMichelson, hi + lo == 0 ? 0.0 : (hi - lo) / (hi + lo));
}

BlockInfo CountItems::describe() {
  return BlockInfo("Measure/CountItems",
                   "Counts the elements of a list: contours, keypoints, rectangles, rotated rectangles, points, "
                   "circles, line segments, matches or numbers.")
      .in(kItems, type::Any,
          "A list: contours, keypoints, rects, rotatedrects, points2d, circles, segments, matches or numbers")
      .out(kCount, type::Int, "Number of elements, >= 0");
}

void CountItems::process(ProcessContext& ctx) {
  const Value& v = ctx.value(kItems);
  std::size_t n = 0;
  if (v.is<Contours>())
    n = v.get<Contours>().size();
  else if (v.is<KeyPoints>())
    n = v.get<KeyPoints>().size();
  else if (v.is<Rects>())
    n = v.get<Rects>().size();
  else if (v.is<RotatedRects>())
    n = v.get<RotatedRects>().size();
  else if (v.is<Points2D>())
    n = v.get<Points2D>().size();
  else if (v.is<Circles>())
    n = v.get<Circles>().size();
  else if (v.is<Segments>())
    n = v.get<Segments>().size();
  else if (v.is<Matches>())
    n = v.get<Matches>().size();
  else if (v.is<Numbers>())
    n = v.get<Numbers>().size();
  else
    throw Error(std::string("input 'items' must be a list (contours, keypoints, rects, rotatedrects, points2d, "
                            "circles, segments, matches or numbers), got ") +
                v.type());
  ctx.out(kCount, static_cast<std::int64_t>(n));
}

}  // namespace inet::measure
