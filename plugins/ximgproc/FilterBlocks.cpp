#include "FilterBlocks.h"

#include <opencv2/ximgproc.hpp>

namespace inet::ximgproc {

namespace {
ParamSpec diameterParam() {
  return ParamSpec::integer("diameter", -1, -1, 51)
      .withDoc("Diameter of the neighbourhood each pixel is averaged over, in pixels; 0 or -1 = derived from "
               "'sigma-space' (radius 1.5 * sigma-space, rounded). The time grows with its square");
}
ParamSpec sigmaColorParam(double def) {
  return ParamSpec::real("sigma-color", def, 0.1, 1000, 1)
      .withDoc("How different two values may be and still be averaged, in the image's units (gray levels for "
               "8-bit images; for float images in [0, 1] use values below 1). Larger = flatter regions");
}
ParamSpec sigmaSpaceParam(double def) {
  return ParamSpec::real("sigma-space", def, 0.1, 100, 0.5)
      .withDoc("Spatial standard deviation of the weights, in pixels; with 'diameter' <= 0 it also sets the "
               "neighbourhood");
}
}  // namespace

// --- GuidedFilter ------------------------------------------------------------------------------

BlockInfo GuidedFilter::describe() {
  return BlockInfo("Filter/GuidedFilter",
                   "Edge-preserving smoothing by the guided filter of He, Sun and Tang "
                   "(cv::ximgproc::guidedFilter): in every (2 radius + 1)-wide window the output is a linear "
                   "function a * guide + b of the guide fitted to the image by least squares, so it follows "
                   "the guide's edges while flat parts are averaged. Without a guide the image guides itself "
                   "(edge-preserving smoothing); with a sharp guide it transfers the guide's edges to a "
                   "blurry or noisy image (a depth map, an alpha mask). The time does not depend on the "
                   "radius.")
      .in(kImage, type::Image, "Image to filter: 8-bit or 32-bit float, 1 to 4 channels")
      .in(kGuide, type::Image,
          "Optional guide: 8-bit or 32-bit float, 1 or 3 channels, the image's size. Unlinked or empty: the "
          "image guides itself (it must then have 1 or 3 channels)",
          true)
      .out(kResult, type::Image, "Filtered image, same size and type as 'image'")
      .param(ParamSpec::integer("radius", 8, 1, 200)
                 .withDoc("Radius of the window, in pixels: the window is 2 * radius + 1 wide"))
      .param(ParamSpec::real("eps", 100, 0.0001, 1e6, 10)
                 .withDoc("Regularisation, in squared units of the guide (gray levels squared for an 8-bit "
                          "guide, so 100 = edges of about 10 gray levels are smoothed; 0.01 for a float guide in "
                          "[0, 1]): variations of the guide well below sqrt(eps) are smoothed away, larger ones "
                          "kept"));
}

void GuidedFilter::run(ProcessContext& ctx) {
  const cv::Mat& in = require8uOr32f(ctx, kImage, {1, 2, 3, 4});
  const int g = guidePort(ctx, kGuide, kImage);
  const cv::Mat& guide = require8uOr32f(ctx, g, {1, 3});
  cv::Mat out;
  cv::ximgproc::guidedFilter(guide, in, out, param<int>("radius"), param<double>("eps"));
  ctx.out(kResult, std::move(out));
}

// --- DomainTransform ---------------------------------------------------------------------------

BlockInfo DomainTransform::describe() {
  return BlockInfo("Filter/DomainTransform",
                   "Edge-preserving smoothing by the domain transform of Gastal and Oliveira "
                   "(cv::ximgproc::dtFilter): the image rows and columns are stretched by the guide's "
                   "gradients (a colour step of 'sigma-color' counts like a distance of 'sigma-spatial' "
                   "pixels), then filtered along them in alternating horizontal and vertical passes, so "
                   "nothing is averaged across the guide's edges. Linear time in the pixels, whatever the "
                   "sigmas. Without a guide the image guides itself.")
      .in(kImage, type::Image, "Image to filter: 8-bit or 32-bit float, 1 to 4 channels")
      .in(kGuide, type::Image,
          "Optional guide (joint image) whose edges are kept: 8-bit or 32-bit float, 1 to 4 channels, the "
          "image's size. Unlinked or empty: the image guides itself",
          true)
      .out(kResult, type::Image, "Filtered image, same size and type as 'image'")
      .param(ParamSpec::choice("mode", {"nc", "ic", "rf"}, "nc")
                 .withDoc("How the transformed rows and columns are filtered")
                 .withChoiceDocs({"normalized convolution (DTF_NC): a box filter in the transformed domain",
                                  "interpolated convolution (DTF_IC): the box filter on the linearly "
                                  "interpolated signal, a little smoother",
                                  "recursive filtering (DTF_RF): an exponential recursive filter, the fastest, "
                                  "smooths the most"}))
      .param(ParamSpec::real("sigma-spatial", 10, 0.5, 1000, 1)
                 .withDoc("Spatial extent of the smoothing, in pixels (sigma_H of the paper)"))
      .param(ParamSpec::real("sigma-color", 25, 0.1, 1000, 1)
                 .withDoc("Colour steps of the guide that are kept, in the guide's units (gray levels for an "
                          "8-bit guide; for a float guide in [0, 1] use values below 1): steps much larger "
                          "than sigma-color stop the smoothing (sigma_r of the paper)"))
      .param(ParamSpec::integer("iterations", 3, 1, 10)
                 .withDoc("Number of horizontal plus vertical passes; 3 is enough for most images"));
}

void DomainTransform::run(ProcessContext& ctx) {
  const cv::Mat& in = require8uOr32f(ctx, kImage, {1, 2, 3, 4});
  const cv::Mat& guide = require8uOr32f(ctx, guidePort(ctx, kGuide, kImage), {1, 2, 3, 4});
  static const int modes[] = {cv::ximgproc::DTF_NC, cv::ximgproc::DTF_IC, cv::ximgproc::DTF_RF};
  cv::Mat out;
  cv::ximgproc::dtFilter(guide, in, out, param<double>("sigma-spatial"), param<double>("sigma-color"),
                         modes[param<int>("mode")], param<int>("iterations"));
  ctx.out(kResult, std::move(out));
}

// --- RollingGuidance ---------------------------------------------------------------------------

BlockInfo RollingGuidance::describe() {
  return BlockInfo("Filter/RollingGuidance",
                   "Removes small structures (texture, fine detail, noise) while keeping the edges of large "
                   "ones, by the rolling guidance filter of Zhang, Shen, Xu and Jia "
                   "(cv::ximgproc::rollingGuidanceFilter): starting from a constant guide, the image is "
                   "filtered again and again by a joint bilateral filter guided by the previous result, so "
                   "structures smaller than about 'sigma-space' vanish and the large edges come back sharp.")
      .in(kImage, type::Image, "Image to filter: 8-bit or 32-bit float, 1 or 3 channels")
      .out(kResult, type::Image, "Filtered image, same size and type")
      .param(diameterParam())
      .param(sigmaColorParam(25))
      .param(sigmaSpaceParam(3))
      .param(ParamSpec::integer("iterations", 4, 1, 20)
                 .withDoc("Number of joint bilateral passes; each pass restores more of the large edges"));
}

void RollingGuidance::run(ProcessContext& ctx) {
  const cv::Mat& in = require8uOr32f(ctx, kImage, {1, 3});
  cv::Mat out;
  cv::ximgproc::rollingGuidanceFilter(in, out, param<int>("diameter"), param<double>("sigma-color"),
                                      param<double>("sigma-space"), param<int>("iterations"));
  ctx.out(kResult, std::move(out));
}

// --- FastGlobalSmoother ------------------------------------------------------------------------

BlockInfo FastGlobalSmoother::describe() {
  return BlockInfo("Filter/FastGlobalSmoother",
                   "Edge-preserving smoothing by the fast global smoother of Min et al. "
                   "(cv::ximgproc::fastGlobalSmootherFilter): a weighted-least-squares smoothing of the whole "
                   "image, solved approximately by 1-D passes along rows and columns, whose weights come from "
                   "the guide's colour differences. Gives flat, cartoon-like regions with sharp borders; "
                   "without a guide the image guides itself (it must then be 8-bit with 1 or 3 channels).")
      .in(kImage, type::Image, "Image to filter: 8-bit, 16-bit signed or 32-bit float, 1 to 4 channels")
      .in(kGuide, type::Image,
          "Optional guide whose edges are kept: 8-bit, 1 or 3 channels, the image's size. Unlinked or empty: "
          "the image guides itself",
          true)
      .out(kResult, type::Image, "Filtered image, same size and type as 'image'")
      .param(ParamSpec::real("lambda", 100, 0.1, 1e5, 10)
                 .withDoc("Strength of the smoothing (regularisation weight, no unit): 10 smooths lightly, "
                          "1000 and more flatten large regions"))
      .param(ParamSpec::real("sigma-color", 5, 0.1, 255, 0.5)
                 .withDoc("Colour differences of the guide that stop the smoothing, in gray levels of the "
                          "8-bit guide (the paper's sigma times 255)"))
      .param(ParamSpec::real("lambda-attenuation", 0.25, 0, 1, 0.05)
                 .withDoc("Factor lambda is multiplied by after each iteration; OpenCV advises 0.25, 1 may "
                          "leave streaks"))
      .param(ParamSpec::integer("iterations", 3, 1, 20)
                 .withDoc("Number of row-and-column passes; 3 is usually enough"));
}

void FastGlobalSmoother::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_16S, CV_32F}, "8-bit, 16-bit signed or 32-bit float");
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  const int g = guidePort(ctx, kGuide, kImage);
  const cv::Mat& guide = requireImage(ctx, g);
  requireDepth(ctx, g, {CV_8U}, g == kImage ? "8-bit to guide itself; link an 8-bit 'guide'" : "8-bit");
  requireChannels(ctx, g, {1, 3});
  cv::Mat out;
  cv::ximgproc::fastGlobalSmootherFilter(guide, in, out, param<double>("lambda"), param<double>("sigma-color"),
                                         param<double>("lambda-attenuation"), param<int>("iterations"));
  ctx.out(kResult, std::move(out));
}

// --- JointBilateral ----------------------------------------------------------------------------

BlockInfo JointBilateral::describe() {
  return BlockInfo("Filter/JointBilateral",
                   "Bilateral filter whose colour weights come from a second image "
                   "(cv::ximgproc::jointBilateralFilter): each pixel of 'image' becomes a mean of its "
                   "neighbours weighted by their distance and by how similar 'joint' is at the two places "
                   "(L1 colour distance). Smooths a noisy image (a flash-less photo, a depth map) along the "
                   "edges of a clean one. Filter/Bilateral is the case joint = image.")
      .in(kImage, type::Image, "Image to filter: 8-bit or 32-bit float, 1 or 3 channels")
      .in(kJoint, type::Image,
          "Image the colour weights are taken from: same size and depth as 'image', 1 or 3 channels")
      .out(kResult, type::Image, "Filtered image, same size and type as 'image'")
      .param(diameterParam())
      .param(sigmaColorParam(25))
      .param(sigmaSpaceParam(5));
}

void JointBilateral::run(ProcessContext& ctx) {
  const cv::Mat& in = require8uOr32f(ctx, kImage, {1, 3});
  const cv::Mat& joint = require8uOr32f(ctx, kJoint, {1, 3});
  requireSameSize(ctx, kJoint, kImage);
  if (joint.depth() != in.depth())
    throw Error("input '" + inputName(ctx, kJoint) + "' (" + describeMat(joint) + ") must have the depth of input '" +
                inputName(ctx, kImage) + "' (" + describeMat(in) + ")");
  cv::Mat out;
  cv::ximgproc::jointBilateralFilter(joint, in, out, param<int>("diameter"), param<double>("sigma-color"),
                                     param<double>("sigma-space"));
  ctx.out(kResult, std::move(out));
}

// --- WeightedMedian ----------------------------------------------------------------------------

BlockInfo WeightedMedian::describe() {
  return BlockInfo("Filter/WeightedMedian",
                   "Weighted median filter of Zhang, Xu and Jia (cv::ximgproc::weightedMedianFilter): each "
                   "pixel becomes the weighted median of the (2 radius + 1)-wide square around it, each "
                   "neighbour weighted by how similar the joint image is at the two places. Removes outliers "
                   "and noise like a median, but keeps the joint image's edges; refines depth maps and "
                   "optical flow. A 3-channel joint image is first reduced to a few colours by k-means, "
                   "whose random start is seeded by 'seed', so the result is reproducible.")
      .in(kImage, type::Image, "Image to filter: 8-bit or 32-bit float, 1 or 3 channels")
      .in(kJoint, type::Image,
          "Optional joint image the weights are taken from: 8-bit, 1 or 3 channels, the image's size. "
          "Unlinked or empty: the image itself (it must then be 8-bit)",
          true)
      .in(kMask, type::Image,
          "Optional 8-bit single-channel mask of the image's size: pixels where it is 0 are left out of the "
          "medians (occlusions, invalid depth)",
          true)
      .out(kResult, type::Image, "Filtered image, same size and type as 'image'")
      .param(ParamSpec::integer("radius", 7, 1, 50)
                 .withDoc("Radius of the square, in pixels: it is 2 * radius + 1 wide"))
      .param(ParamSpec::real("sigma", 25.5, 0.1, 1000, 0.5)
                 .withDoc("Range standard deviation of the weights, in gray levels of the joint image (exp, "
                          "iv1 and iv2 weights)"))
      .param(ParamSpec::choice("weight", {"exp", "iv1", "iv2", "cos", "jac", "off"}, "exp")
                 .withDoc("How the weight of a neighbour follows from the joint values I1, I2 of the two pixels")
                 .withChoiceDocs({"exp(-|I1 - I2|^2 / (2 sigma^2)) (WMF_EXP)", "1 / (|I1 - I2| + sigma) (WMF_IV1)",
                                  "1 / (|I1 - I2|^2 + sigma^2) (WMF_IV2)",
                                  "cosine of the angle between the colours, I1.I2 / (|I1| |I2|) (WMF_COS)",
                                  "Jaccard: sum of the channel minima / sum of the channel maxima (WMF_JAC)",
                                  "no weights: the plain median (WMF_OFF)"}))
      .param(ParamSpec::integer("seed", 1, 0, 2147483647)
                 .withDoc("Seed of the k-means colour quantisation of a 3-channel joint image (cv::RNG); the "
                          "same seed gives the same result"));
}

void WeightedMedian::run(ProcessContext& ctx) {
  const cv::Mat& in = require8uOr32f(ctx, kImage, {1, 3});
  const int j = hasImage(ctx, kJoint) ? kJoint : kImage;
  if (j == kJoint) requireSameSize(ctx, kJoint, kImage);
  const cv::Mat& joint = requireImage(ctx, j);
  requireDepth(ctx, j, {CV_8U}, j == kImage ? "8-bit to weight itself; link an 8-bit 'joint'" : "8-bit");
  requireChannels(ctx, j, {1, 3});
  cv::Mat mask = optionalMask(ctx, kMask, in);
  static const int weights[] = {cv::ximgproc::WMF_EXP, cv::ximgproc::WMF_IV1, cv::ximgproc::WMF_IV2,
                                cv::ximgproc::WMF_COS, cv::ximgproc::WMF_JAC, cv::ximgproc::WMF_OFF};
  // OpenCV quantises a colour joint image by cv::kmeans, which draws from this thread's cv::theRNG():
  // seed it, and give the caller's generator back afterwards.
  const cv::RNG saved = cv::theRNG();
  cv::theRNG() = cv::RNG(static_cast<std::uint64_t>(param<std::int64_t>("seed")));
  cv::Mat out;
  try {
    cv::ximgproc::weightedMedianFilter(joint, in, out, param<int>("radius"), param<double>("sigma"),
                                       weights[param<int>("weight")], mask);
  } catch (...) {
    cv::theRNG() = saved;
    throw;
  }
  cv::theRNG() = saved;
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::ximgproc
