#include "ThresholdBlocks.h"

#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"

namespace inet::segmentation {

BlockInfo Threshold::describe() {
  return BlockInfo("Segmentation/Threshold",
                   "Applies a threshold to every pixel (cv::threshold). With method 'fixed' the level is the "
                   "'value' parameter; 'otsu' and 'triangle' choose it from the histogram of an 8-bit gray "
                   "image and output the level they chose.")
      .in(kImageIn, type::Image,
          "Single-channel image (8-bit for otsu and triangle); colour images are thresholded per channel with 'fixed'")
      .out(kImageOut, type::Image, "Thresholded image, same size and depth")
      .out(kThreshold, type::Double, "The level used (the chosen one for otsu and triangle)")
      .param(ParamSpec::real("value", 128, 0, 255, 1).withDoc("Threshold level, for method 'fixed'"))
      .param(ParamSpec::real("max", 255, 0, 255, 1).withDoc("Value given to pixels that pass (binary types)"))
      .param(ParamSpec::choice("type", {"binary", "binary_inv", "trunc", "tozero", "tozero_inv"})
                 .withDoc("What happens to pixels above and below the level")
                 .withChoiceDocs({"above: max, else 0", "above: 0, else max", "above: level, else unchanged",
                                  "above: unchanged, else 0", "above: 0, else unchanged"}))
      .param(ParamSpec::choice("method", {"fixed", "otsu", "triangle"})
                 .withDoc("How the level is chosen")
                 .withChoiceDocs({"the 'value' parameter", "Otsu's method (maximum between-class variance)",
                                  "the triangle method"}));
}

void Threshold::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  if (in.empty()) throw Error("input image is empty");
  static const int types[] = {cv::THRESH_BINARY, cv::THRESH_BINARY_INV, cv::THRESH_TRUNC, cv::THRESH_TOZERO,
                              cv::THRESH_TOZERO_INV};
  static const int methods[] = {0, cv::THRESH_OTSU, cv::THRESH_TRIANGLE};
  int method = param<int>("method");
  if (method != 0 && (in.type() != CV_8UC1))
    throw Error("methods otsu and triangle need an 8-bit single-channel image, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  cv::Mat out;
  double level = cv::threshold(in, out, param<double>("value"), param<double>("max"),
                               types[param<int>("type")] | methods[method]);
  ctx.out(kImageOut, std::move(out));
  ctx.out(kThreshold, level);
}

BlockInfo AdaptiveThreshold::describe() {
  return BlockInfo("Segmentation/AdaptiveThreshold",
                   "Thresholds each pixel against a level computed from its neighbourhood (cv::adaptiveThreshold): "
                   "the mean or the Gaussian-weighted mean of a blockSize x blockSize window, minus C. Copes with "
                   "uneven lighting where one global level does not.")
      .in(kImageIn, type::Image, "8-bit single-channel (gray) image")
      .out(kImageOut, type::Image, "Binary 8-bit image: 'max' where the pixel passes, 0 elsewhere")
      .param(ParamSpec::choice("method", {"mean", "gaussian"})
                 .withDoc("How the neighbourhood level is computed")
                 .withChoiceDocs({"plain mean of the window", "Gaussian-weighted mean of the window"}))
      .param(ParamSpec::choice("type", {"binary", "binary_inv"})
                 .withDoc("Which side of the level becomes 'max'")
                 .withChoiceDocs({"above the level: max, else 0", "above the level: 0, else max"}))
      .param(ParamSpec::integer("blockSize", 11, 3, 255, 2).withDoc("Window width and height in pixels (odd, >= 3)"))
      .param(ParamSpec::real("C", 2, -255, 255, 1)
                 .withDoc("Constant subtracted from the neighbourhood level, in gray levels (may be negative)"))
      .param(ParamSpec::real("max", 255, 0, 255, 1).withDoc("Value given to pixels that pass, in gray levels"));
}

void AdaptiveThreshold::process(ProcessContext& ctx) {
  requireType(ctx, kImageIn, CV_8UC1, "convert to gray first");
  const cv::Mat& in = ctx.in<cv::Mat>(kImageIn);
  static const int methods[] = {cv::ADAPTIVE_THRESH_MEAN_C, cv::ADAPTIVE_THRESH_GAUSSIAN_C};
  static const int types[] = {cv::THRESH_BINARY, cv::THRESH_BINARY_INV};
  cv::Mat out;
  cv::adaptiveThreshold(in, out, param<double>("max"), methods[param<int>("method")], types[param<int>("type")],
                        param<int>("blockSize"), param<double>("C"));
  ctx.out(kImageOut, std::move(out));
}

}  // namespace inet::segmentation
