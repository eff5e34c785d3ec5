#include "ToneBlocks.h"

#include <opencv2/photo.hpp>
#include <opencv2/xphoto.hpp>
#include <vector>

#include "logicnet/Lists.h"

namespace inet::photo {

namespace {
std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

/// The 8-bit version of a result in [0, 1]: times 255, rounded and saturated.
cv::Mat to8Bit(const cv::Mat& unit) {
  cv::Mat out;
  unit.convertTo(out, CV_8U, 255);
  return out;
}
}  // namespace

BlockInfo ExposureFusion::describe() {
  return BlockInfo("Photo/ExposureFusion",
                   "Fuses differently exposed photos of one scene into one well-exposed image "
                   "(cv::createMergeMertens()->process, the exposure fusion of Mertens, Kautz and Van "
                   "Reeth): each pixel of each exposure is weighted by its local contrast, its colour "
                   "saturation and how close it is to mid-gray (each measure raised to its weight "
                   "parameter), and the exposures are blended with these weights in a Laplacian pyramid. "
                   "Needs neither exposure times nor a camera response, and gives a displayable image "
                   "directly (no tone mapping needed). The exposures must be aligned (a tripod, or "
                   "registered first).")
      .in(kImages, listTypeOf(type::Image),
          "The exposures: a list of at least one 8-bit BGR image (CV_8UC3), all of the same size, in any "
          "order")
      .out(kResult, type::Image,
           "The fused image, 32-bit float BGR (CV_32FC3), same size; values about 0 to 1 (the pyramid "
           "blending may overshoot slightly below 0 and above 1)")
      .out(kResult8, type::Image, "The fused image as 8-bit BGR (CV_8UC3): 255 times 'image', rounded and "
                                  "saturated to 0..255")
      .param(ParamSpec::real("contrast-weight", 1, 0, 10, 0.1)
                 .withDoc("Exponent of the contrast measure (absolute Laplacian of the gray image); 0 ignores "
                          "contrast"))
      .param(ParamSpec::real("saturation-weight", 1, 0, 10, 0.1)
                 .withDoc("Exponent of the saturation measure (standard deviation of B, G and R); 0 ignores "
                          "saturation"))
      .param(ParamSpec::real("exposure-weight", 0, 0, 10, 0.1)
                 .withDoc("Exponent of the well-exposedness measure (a Gaussian of sigma 0.2 around 0.5 in "
                          "each channel); 0 ignores it, as OpenCV's default"));
}

void ExposureFusion::run(ProcessContext& ctx) {
  const std::vector<Value> items = elementsOf(ctx.value(kImages));
  const std::string port = inputName(ctx, kImages);
  if (items.empty()) throw Error("input '" + port + "' is an empty list: exposure fusion needs at least one image");
  std::vector<cv::Mat> images;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string name = port + "[" + std::to_string(k) + "]";
    if (!items[k].is<cv::Mat>()) throw Error("input '" + name + "' is not an image (" + items[k].describe() + ")");
    const cv::Mat& m = items[k].get<cv::Mat>();
    if (m.empty()) throw Error("input '" + name + "' is empty");
    if (m.type() != CV_8UC3)
      throw Error("input '" + name + "' must be an 8-bit BGR image (CV_8UC3), got " + describeMat(m));
    if (!images.empty() && m.size() != images.front().size())
      throw Error("input '" + name + "' is " + sizeText(m.size()) + " but '" + port + "[0]' is " +
                  sizeText(images.front().size()) + ": all exposures must have the same size");
    images.push_back(m);
  }
  cv::Ptr<cv::MergeMertens> merge = cv::createMergeMertens(static_cast<float>(param<double>("contrast-weight")),
                                                           static_cast<float>(param<double>("saturation-weight")),
                                                           static_cast<float>(param<double>("exposure-weight")));
  cv::Mat fused;
  merge->process(images, fused);
  cv::Mat fused8 = to8Bit(fused);
  ctx.out(kResult, std::move(fused));
  ctx.out(kResult8, std::move(fused8));
}

BlockInfo Tonemap::describe() {
  return BlockInfo("Photo/Tonemap",
                   "Maps a high-dynamic-range image (linear radiance, such as the result of an HDR merge, "
                   "or Photo/ExposureFusion's float output) to a displayable one with values in [0, 1] "
                   "(cv::createTonemap, cv::createTonemapDrago, cv::createTonemapReinhard, "
                   "cv::createTonemapMantiuk, then process()). Every method first scales the image "
                   "linearly by its minimum and maximum, and ends with the gamma correction out = in^(1 / "
                   "gamma). (OpenCV's linear scaling subtracts the minimum from the first channel only.) "
                   "'saturation' applies to drago and mantiuk, 'bias' to drago, 'intensity', "
                   "'light-adaptation' and 'color-adaptation' to reinhard, 'scale' to mantiuk.")
      .in(kImage, type::Image,
          "HDR image: 32-bit float BGR (CV_32FC3), finite values, not constant; convert 8-bit images with "
          "Arithmetic/ConvertDepth")
      .out(kResult, type::Image, "Tone-mapped image, 32-bit float BGR (CV_32FC3) in [0, 1], same size")
      .out(kResult8, type::Image, "Tone-mapped image as 8-bit BGR (CV_8UC3): 255 times 'image', rounded and "
                                  "saturated")
      .param(ParamSpec::choice("method", {"linear", "drago", "reinhard", "mantiuk"}, "drago")
                 .withDoc("Tone-mapping operator")
                 .withChoiceDocs({"linear scaling to [0, 1] and gamma only (cv::createTonemap)",
                                  "Drago's adaptive logarithmic mapping, a fast global operator controlled by "
                                  "'bias' (cv::createTonemapDrago)",
                                  "Reinhard's global operator modelled on the eye's adaptation to light "
                                  "(cv::createTonemapReinhard)",
                                  "Mantiuk's contrast mapping on a Gaussian pyramid: compresses contrast, "
                                  "keeps detail (cv::createTonemapMantiuk)"}))
      .param(ParamSpec::real("gamma", 1, 0.1, 10, 0.1)
                 .withDoc("Gamma of the final correction: 1 = none, 2.2 suits most displays; > 1 brightens, "
                          "< 1 darkens"))
      .param(ParamSpec::real("saturation", 1, 0, 10, 0.1)
                 .withDoc("drago, mantiuk: colour saturation factor; 1 keeps it, > 1 increases it, < 1 "
                          "decreases it"))
      .param(ParamSpec::real("bias", 0.85, 0.01, 1, 0.01)
                 .withDoc("drago: bias of the logarithm's base (0 to 1); 0.7 to 0.9 usually look best, smaller "
                          "values brighten dark areas more"))
      .param(ParamSpec::real("intensity", 0, -8, 8, 0.1)
                 .withDoc("reinhard: result intensity (-8 to 8); larger values give brighter results"))
      .param(ParamSpec::real("light-adaptation", 1, 0, 1, 0.05)
                 .withDoc("reinhard: light adaptation (0 to 1): 1 adapts to each pixel's own value, 0 to the "
                          "global mean, between them a mix"))
      .param(ParamSpec::real("color-adaptation", 0, 0, 1, 0.05)
                 .withDoc("reinhard: chromatic adaptation (0 to 1): 1 adapts each channel on its own, 0 all "
                          "channels alike"))
      .param(ParamSpec::real("scale", 0.7, 0.01, 10, 0.05)
                 .withDoc("mantiuk: contrast scale factor the eye's response is multiplied by; smaller values "
                          "compress the range more, 0.6 to 0.9 usually look best"));
}

void Tonemap::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireType(ctx, kImage, CV_32FC3,
              "a 32-bit float BGR image such as Photo/ExposureFusion's 'image'; convert with Arithmetic/ConvertDepth");
  cv::Point bad;
  if (!cv::checkRange(in, true, &bad))
    throw Error("input '" + inputName(ctx, kImage) + "' has a NaN or infinite value at pixel (" +
                std::to_string(bad.x) + ", " + std::to_string(bad.y) + ")");
  double lo = 0, hi = 0;
  cv::minMaxLoc(in.reshape(1), &lo, &hi);
  if (hi - lo <= 0)
    throw Error("input '" + inputName(ctx, kImage) + "' is constant (every value " + std::to_string(lo) +
                "): there is no range to map");
  const auto gamma = static_cast<float>(param<double>("gamma"));
  const auto saturation = static_cast<float>(param<double>("saturation"));
  const std::string method = param<std::string>("method");
  cv::Ptr<cv::Tonemap> op;
  if (method == "linear")
    op = cv::createTonemap(gamma);
  else if (method == "drago")
    op = cv::createTonemapDrago(gamma, saturation, static_cast<float>(param<double>("bias")));
  else if (method == "reinhard")
    op = cv::createTonemapReinhard(gamma, static_cast<float>(param<double>("intensity")),
                                   static_cast<float>(param<double>("light-adaptation")),
                                   static_cast<float>(param<double>("color-adaptation")));
  else
    op = cv::createTonemapMantiuk(gamma, static_cast<float>(param<double>("scale")), saturation);
  cv::Mat out;
  op->process(in, out);
  cv::Mat out8 = to8Bit(out);
  ctx.out(kResult, std::move(out));
  ctx.out(kResult8, std::move(out8));
}

BlockInfo WhiteBalance::describe() {
  return BlockInfo("Photo/WhiteBalance",
                   "Removes the colour cast of the illumination with one of OpenCV's automatic white "
                   "balance algorithms (cv::xphoto::createSimpleWB, createGrayworldWB, "
                   "createLearningBasedWB, then balanceWhite()). 'p' applies to simple, "
                   "'saturation-threshold' to grayworld, 'learning-saturation-threshold' and "
                   "'histogram-bins' to learning. (Color/WhiteBalance of the imgproc plug-in is a plain "
                   "gray-world balance without the saturation threshold.)")
      .in(kImage, type::Image, "Colour image, 8-bit BGR (CV_8UC3)")
      .out(kResult, type::Image, "Balanced image, same size and type")
      .param(ParamSpec::choice("method", {"simple", "grayworld", "learning"}, "grayworld")
                 .withDoc("White balance algorithm")
                 .withChoiceDocs(
                     {"stretches each channel on its own so that its p % darkest values become 0 and its p % "
                      "brightest 255 (SimpleWB)",
                      "gray world: scales the channels so that their means over the unsaturated pixels "
                      "become equal (GrayworldWB)",
                      "estimates the illuminant from colour features of the image with the regression model "
                      "OpenCV has built in (LearningBasedWB of Cheng et al.; no model file needed), then "
                      "scales the channels"}))
      .param(ParamSpec::real("p", 2, 0, 49, 0.5)
                 .withDoc("simple: percent of each channel's darkest and of its brightest values ignored when "
                          "finding the range to stretch"))
      .param(ParamSpec::real("saturation-threshold", 0.9, 0.01, 1, 0.01)
                 .withDoc("grayworld: only pixels whose saturation (max(B, G, R) - min(B, G, R)) / max(B, G, R) "
                          "is below this go into the means; 1 uses every pixel"))
      .param(ParamSpec::real("learning-saturation-threshold", 0.98, 0.01, 1, 0.01)
                 .withDoc("learning: pixels with a channel above this fraction of 255 count as saturated and are "
                          "ignored"))
      .param(ParamSpec::integer("histogram-bins", 64, 2, 256)
                 .withDoc("learning: bins per channel of the colour histogram the features are computed from"));
}

void WhiteBalance::run(ProcessContext& ctx) {
  const cv::Mat& in = requireBgr8(ctx, kImage);
  const std::string method = param<std::string>("method");
  cv::Ptr<cv::xphoto::WhiteBalancer> wb;
  if (method == "simple") {
    cv::Ptr<cv::xphoto::SimpleWB> simple = cv::xphoto::createSimpleWB();
    simple->setP(static_cast<float>(param<double>("p")));  // input and output range: 0..255
    wb = simple;
  } else if (method == "grayworld") {
    cv::Ptr<cv::xphoto::GrayworldWB> gray = cv::xphoto::createGrayworldWB();
    gray->setSaturationThreshold(static_cast<float>(param<double>("saturation-threshold")));
    wb = gray;
  } else {
    cv::Ptr<cv::xphoto::LearningBasedWB> learning = cv::xphoto::createLearningBasedWB();
    learning->setSaturationThreshold(static_cast<float>(param<double>("learning-saturation-threshold")));
    learning->setHistBinNum(param<int>("histogram-bins"));
    learning->setRangeMaxVal(255);
    wb = learning;
  }
  cv::Mat out;
  wb->balanceWhite(in, out);
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::photo
