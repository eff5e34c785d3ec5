#include "BackgroundBlocks.h"

#include <opencv2/bgsegm.hpp>
#include <opencv2/imgproc.hpp>

namespace inet::analysis {

void BgsegmBlock::paramChanged(std::string_view name) {
  // The learning rate is given to every apply(); the other parameters shape the model.
  if (name != "learning-rate") model_.release();
}

void BgsegmBlock::run(ProcessContext& ctx) {
  cv::Mat frame = prepare(ctx);
  if (model_ && (frame.size() != size_ || frame.type() != type_)) {
    ctx.log(LogLevel::Info, "frame changed from " + sizeText(size_) + " " + cv::typeToString(type_) + " to " +
                                describeMat(frame) + "; the background model starts over");
    model_.release();
  }
  if (!model_) {
    model_ = create();
    size_ = frame.size();
    type_ = frame.type();
  }
  cv::Mat mask, background;
  try {
    model_->apply(frame, mask, learningRate());
    if (hasBackground()) model_->getBackgroundImage(background);
  } catch (const cv::Exception&) {
    model_.release();  // a model an apply() failed in is not trusted on the next pass
    throw;
  }
  ctx.out(kMask, std::move(mask));
  if (hasBackground()) ctx.out(kBackground, std::move(background));
}

namespace {

constexpr const char* kStateDoc =
    " Stateful: the model learns from every frame until the block is reset, a parameter other "
    "than 'learning-rate' changes, or the frame's size or type changes (each starts a new model).";

constexpr const char* kMaskDoc = "Foreground mask, 8-bit single channel (CV_8UC1), the frame's size: 255 "
                                 "foreground, 0 background";

/// The frame at kImage, 8-bit or 32-bit float (values 0 to 1) with 1 or 3 channels (GSOC, LSBP).
cv::Mat frame8Or32(const ProcessContext& ctx, int i) {
  const cv::Mat& m = requireImage(ctx, i);
  const std::string expected = "8-bit or 32-bit float (0 to 1) with 1 or 3 channels";
  requireDepth(ctx, i, {CV_8U, CV_32F}, expected);
  requireChannels(ctx, i, {1, 3}, expected);
  return m;
}

ParamSpec motionCompensationParam() {
  return ParamSpec::choice("motion-compensation", {"none", "lk"}, "none")
      .withDoc("Compensation of camera motion before the frame is compared with the model")
      .withChoiceDocs({"none: a fixed camera (LSBP_CAMERA_MOTION_COMPENSATION_NONE)",
                       "lk: the frame-to-frame homography is estimated from Lucas-Kanade tracks of corners "
                       "(LMedS) and the model is warped along; for a slowly panning camera, much slower "
                       "(LSBP_CAMERA_MOTION_COMPENSATION_LK)"});
}

int motionCompensation(const Block& b) {
  return b.param<std::string>("motion-compensation") == "lk" ? cv::bgsegm::LSBP_CAMERA_MOTION_COMPENSATION_LK
                                                             : cv::bgsegm::LSBP_CAMERA_MOTION_COMPENSATION_NONE;
}

ParamSpec samplesParam() {
  return ParamSpec::integer("samples", 20, 2, 1023)
      .withDoc("Number of background samples kept for each pixel (2 to 1023); more are more robust to "
               "dynamic backgrounds, and slower");
}

ParamSpec noiseParam(const char* name, double def, const char* what) {
  return ParamSpec::real(name, def, 0, 0.499, 0.0001)
      .withDoc(std::string("Noise removal: ") + what +
               " smaller than this fraction of the frame's area are removed (0 to 0.499; 0 keeps all)");
}

ParamSpec rateParam() {
  return ParamSpec::real("learning-rate", 0.1, 0, 1, 0.01)
      .withDoc("Weight of the new frame in the samples' running averages and thresholds (0 to 1; 0 freezes "
               "the model; OpenCV uses 0.1 for its default -1)");
}

constexpr const char* kSampleRngDoc =
    " OpenCV's implementation draws the random sample replacements from one generator shared by the "
    "threads of its parallel loop, so with more than one OpenCV thread (cv::setNumThreads) two runs on "
    "the same video may differ in a few pixels; with one thread a run is reproducible.";

}  // namespace

// --- MOG --------------------------------------------------------------------------------------

BlockInfo BackgroundMog::describe() {
  return BlockInfo("Motion/BackgroundMOG",
                   std::string("Separates moving foreground from the background with a mixture of Gaussians per "
                               "pixel (cv::bgsegm::createBackgroundSubtractorMOG, then apply(); the algorithm of "
                               "KaewTraKulPong and Bowden, 2001, the predecessor of Motion/BackgroundMOG2): the "
                               "Gaussians that have been matched most often and have the smallest variance, up to "
                               "'background-ratio' of the total weight, model the background; a pixel matching "
                               "none of them within 2.5 standard deviations is foreground. Gives no background "
                               "image.") +
                       kStateDoc)
      .in(kImage, type::Image, "Frame, 8-bit gray or BGR (CV_8UC1 or CV_8UC3)")
      .out(kMask, type::Image, kMaskDoc)
      .param(ParamSpec::integer("history", 200, 1, 100000)
                 .withDoc("Length of the history in frames: while fewer frames have been seen the learning rate "
                          "is 1 / frames seen, then 1 / history (with 'learning-rate' -1)"))
      .param(ParamSpec::integer("mixtures", 5, 1, 8).withDoc("Number of Gaussians per pixel (1 to 8)"))
      .param(ParamSpec::real("background-ratio", 0.7, 0.01, 1, 0.05)
                 .withDoc("Share of the mixture's weight (0.01 to 1) that is background: the most probable "
                          "Gaussians up to this sum of weights"))
      .param(ParamSpec::real("noise-sigma", 0, 0, 255, 1)
                 .withDoc("Initial standard deviation of a new Gaussian, in gray levels (0 to 255); 0 = "
                          "OpenCV's automatic 15"))
      .param(ParamSpec::real("learning-rate", -1, -1, 1, 0.001)
                 .withDoc("How fast the model adapts (0 = frozen, 1 = rebuilt from the last frame); a negative "
                          "value = automatic from 'history'"));
}

cv::Mat BackgroundMog::prepare(const ProcessContext& ctx) const {
  return require8Bit(ctx, kImage, {1, 3}, "8-bit gray or BGR (CV_8UC1 or CV_8UC3)");
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundMog::create() const {
  return cv::bgsegm::createBackgroundSubtractorMOG(param<int>("history"), param<int>("mixtures"),
                                                   param<double>("background-ratio"), param<double>("noise-sigma"));
}

// --- GMG --------------------------------------------------------------------------------------

BlockInfo BackgroundGmg::describe() {
  return BlockInfo("Motion/BackgroundGMG",
                   std::string("Separates moving foreground from the background by per-pixel Bayesian "
                               "segmentation (cv::bgsegm::createBackgroundSubtractorGMG, then apply(); Godbehere, "
                               "Matsukawa and Goldberg, 2012): each pixel keeps a histogram of its quantized "
                               "colours, learnt from the first 'initialization-frames' frames (the mask is all 0 "
                               "until then); afterwards a pixel whose posterior probability of being foreground "
                               "exceeds 'decision-threshold' is foreground, and the mask is smoothed by a median "
                               "filter. Gives no background image.") +
                       kStateDoc)
      .in(kImage, type::Image,
          "Frame: 8-bit, 16-bit or 32-bit float (0 to 1), 1, 3 or 4 channels; the value range is the depth's "
          "full range")
      .out(kMask, type::Image, kMaskDoc)
      .param(ParamSpec::integer("initialization-frames", 120, 1, 100000)
                 .withDoc("Number of frames the model is initialized from; the mask is empty during them"))
      .param(ParamSpec::real("decision-threshold", 0.8, 0, 1, 0.05)
                 .withDoc("Posterior probability of foreground (0 to 1) above which a pixel is foreground"))
      .param(ParamSpec::integer("max-features", 64, 1, 1000)
                 .withDoc("Largest number of quantized colours kept in a pixel's histogram"))
      .param(ParamSpec::integer("quantization-levels", 16, 1, 255)
                 .withDoc("Number of quantization levels per channel of the colour space"))
      .param(ParamSpec::integer("smoothing-radius", 7, 1, 31, 2)
                 .withDoc("Kernel size of the median filter on the mask, in pixels (odd, 1 to 31; 1 = none)"))
      .param(ParamSpec::real("background-prior", 0.8, 0, 1, 0.05)
                 .withDoc("Prior probability (0 to 1) that a pixel is background"))
      .param(ParamSpec::boolean("update-model", true)
                 .withDoc("Keep updating the histograms after the initialization; off freezes the model"))
      .param(ParamSpec::real("learning-rate", 0.025, 0, 1, 0.005)
                 .withDoc("Weight of the new frame in the histograms after the initialization (0 to 1; OpenCV's "
                          "default 0.025)"));
}

cv::Mat BackgroundGmg::prepare(const ProcessContext& ctx) const {
  const std::string expected = "8-bit, 16-bit or 32-bit float with 1, 3 or 4 channels";
  const cv::Mat& m = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F}, expected);
  requireChannels(ctx, kImage, {1, 3, 4}, expected);
  return m;
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundGmg::create() const {
  auto m = cv::bgsegm::createBackgroundSubtractorGMG(param<int>("initialization-frames"),
                                                     param<double>("decision-threshold"));
  m->setMaxFeatures(param<int>("max-features"));
  m->setQuantizationLevels(param<int>("quantization-levels"));
  m->setSmoothingRadius(param<int>("smoothing-radius"));
  m->setBackgroundPrior(param<double>("background-prior"));
  m->setUpdateBackgroundModel(param<bool>("update-model"));
  return m;
}

// --- CNT --------------------------------------------------------------------------------------

BlockInfo BackgroundCnt::describe() {
  return BlockInfo("Motion/BackgroundCNT",
                   std::string("Separates moving foreground from the background by counting how long each pixel "
                               "has kept its gray value (cv::bgsegm::createBackgroundSubtractorCNT, then apply() "
                               "and getBackgroundImage(); Sagi Zeevi's algorithm): a pixel stable for "
                               "'min-pixel-stability' frames becomes background, and with 'use-history' a pixel "
                               "stable for long earns credit up to 'max-pixel-stability' frames before a change "
                               "replaces it. Very fast; works on gray values (a BGR frame is converted with "
                               "cv::cvtColor(COLOR_BGR2GRAY) first).") +
                       kStateDoc)
      .in(kImage, type::Image, "Frame, 8-bit gray or BGR (CV_8UC1 or CV_8UC3)")
      .out(kMask, type::Image, kMaskDoc)
      .out(kBackground, type::Image, "The background the model holds, 8-bit gray (CV_8UC1), the frame's size")
      .param(ParamSpec::integer("min-pixel-stability", 15, 1, 100000)
                 .withDoc("Number of frames a pixel must keep about the same gray value to count as stable "
                          "background"))
      .param(ParamSpec::integer("max-pixel-stability", 900, 1, 1000000)
                 .withDoc("With 'use-history': the most frames of credit a long-stable pixel can earn (at least "
                          "'min-pixel-stability'; 900 = 1 min at 15 fps)"))
      .param(ParamSpec::boolean("use-history", true)
                 .withDoc("Give long-stable pixels credit, so that a passing object does not replace the "
                          "background at once"));
}

cv::Mat BackgroundCnt::prepare(const ProcessContext& ctx) const {
  const cv::Mat& m = require8Bit(ctx, kImage, {1, 3}, "8-bit gray or BGR (CV_8UC1 or CV_8UC3)");
  if (m.channels() == 1) return m;
  cv::Mat gray;
  cv::cvtColor(m, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundCnt::create() const {
  const int minStable = param<int>("min-pixel-stability"), maxStable = param<int>("max-pixel-stability");
  if (param<bool>("use-history") && maxStable < minStable)
    throw Error("parameter 'max-pixel-stability' (" + std::to_string(maxStable) +
                ") must be at least 'min-pixel-stability' (" + std::to_string(minStable) + ")");
  return cv::bgsegm::createBackgroundSubtractorCNT(minStable, param<bool>("use-history"), maxStable, true);
}

// --- GSOC -------------------------------------------------------------------------------------

BlockInfo BackgroundGsoc::describe() {
  return BlockInfo("Motion/BackgroundGSOC",
                   std::string("Separates moving foreground from the background with a sample-based model "
                               "(cv::bgsegm::createBackgroundSubtractorGSOC, then apply() and "
                               "getBackgroundImage(); written during Google Summer of Code 2017, the best of "
                               "OpenCV's subtractors on the CDNET 2014 data set): each pixel keeps 'samples' "
                               "colours; a pixel farther from all of them than its adaptive threshold (alpha x "
                               "its running mean distance + beta) is foreground; matched samples are averaged "
                               "towards the frame and spread to the neighbours, blinking pixels are suppressed, "
                               "and small blobs are removed from the mask, which is then smoothed.") +
                       kSampleRngDoc + kStateDoc)
      .in(kImage, type::Image, "Frame, 8-bit or 32-bit float (0 to 1), gray or BGR")
      .out(kMask, type::Image, kMaskDoc)
      .out(kBackground, type::Image,
           "The background the model holds (mean of the samples hit more than 'hits-threshold' times), 8-bit "
           "BGR (CV_8UC3), the frame's size")
      .param(motionCompensationParam())
      .param(samplesParam())
      .param(ParamSpec::real("replace-rate", 0.003, 0, 1, 0.001)
                 .withDoc("Probability (0 to 1) that a foreground pixel's oldest sample is replaced by it: how fast "
                          "new objects that stay become background"))
      .param(ParamSpec::real("propagation-rate", 0.01, 0, 1, 0.001)
                 .withDoc("Probability (0 to 1) that a well-confirmed sample is copied to the four neighbours"))
      .param(ParamSpec::integer("hits-threshold", 32, 0, 100000)
                 .withDoc("Number of matches after which a sample is confirmed (may propagate, counts in the "
                          "background image)"))
      .param(ParamSpec::real("alpha", 0.01, 0, 10, 0.001)
                 .withDoc("Scale of the threshold: times the pixel's running mean distance to its closest "
                          "sample (colour distance, values 0 to 1 per channel)"))
      .param(ParamSpec::real("beta", 0.0022, 0, 10, 0.0001)
                 .withDoc("Bias of the threshold, in the same squared-colour units"))
      .param(ParamSpec::real("blinking-suppression-decay", 0.1, 0.001, 0.999, 0.01)
                 .withDoc("Decay factor (0.001 to 0.999) of the count of a pixel's foreground/background changes"))
      .param(ParamSpec::real("blinking-suppression-multiplier", 0.1, 0, 10, 0.01)
                 .withDoc("Gain (0 to 10) from that count to the probability that a blinking pixel is taken into "
                          "the background"))
      .param(noiseParam("noise-removal-background", 0.0004, "foreground blobs"))
      .param(noiseParam("noise-removal-foreground", 0.0008, "background holes in the foreground"))
      .param(rateParam());
}

cv::Mat BackgroundGsoc::prepare(const ProcessContext& ctx) const { return frame8Or32(ctx, kImage); }

cv::Ptr<cv::BackgroundSubtractor> BackgroundGsoc::create() const {
  return cv::bgsegm::createBackgroundSubtractorGSOC(
      motionCompensation(*this), param<int>("samples"), static_cast<float>(param<double>("replace-rate")),
      static_cast<float>(param<double>("propagation-rate")), param<int>("hits-threshold"),
      static_cast<float>(param<double>("alpha")), static_cast<float>(param<double>("beta")),
      static_cast<float>(param<double>("blinking-suppression-decay")),
      static_cast<float>(param<double>("blinking-suppression-multiplier")),
      static_cast<float>(param<double>("noise-removal-background")),
      static_cast<float>(param<double>("noise-removal-foreground")));
}

// --- LSBP -------------------------------------------------------------------------------------

BlockInfo BackgroundLsbp::describe() {
  return BlockInfo("Motion/BackgroundLSBP",
                   std::string("Separates moving foreground from the background with samples of colour and "
                               "texture (cv::bgsegm::createBackgroundSubtractorLSBP, then apply() and "
                               "getBackgroundImage(); Guo et al., 2016, local SVD binary patterns): each pixel "
                               "keeps 'samples' pairs of a colour and a 32-bit binary pattern comparing the local "
                               "SVD value with 32 points on a circle of 'lsbp-radius'; a pixel matching fewer "
                               "than 'min-count' samples (colour within its adaptive threshold R and pattern "
                               "within 'lsbp-threshold' bits) is foreground; background pixels replace random "
                               "samples with probability 1 / T, T adapting between 't-lower' and 't-upper'. "
                               "Small blobs are removed from the mask, which is then smoothed. Several times "
                               "slower than Motion/BackgroundGSOC.") +
                       kSampleRngDoc + kStateDoc)
      .in(kImage, type::Image, "Frame, 8-bit or 32-bit float (0 to 1), gray or BGR, at least 3x3 pixels")
      .out(kMask, type::Image, kMaskDoc)
      .out(kBackground, type::Image, "The background the model holds (mean of the samples), 8-bit BGR (CV_8UC3), "
                                     "the frame's size")
      .param(motionCompensationParam())
      .param(samplesParam())
      .param(ParamSpec::integer("lsbp-radius", 16, 1, 100)
                 .withDoc("Radius in pixels of the circle of 32 points the binary pattern compares"))
      .param(ParamSpec::real("t-lower", 2, 0.01, 1000, 0.5)
                 .withDoc("Lower bound of T, the inverse update probability (below 't-upper')"))
      .param(ParamSpec::real("t-upper", 32, 0.01, 1000, 1)
                 .withDoc("Upper bound of T (above 't-lower'); larger values let busy pixels update more rarely"))
      .param(ParamSpec::real("t-inc", 1, 0, 100, 0.1)
                 .withDoc("Increase of T per foreground frame, divided by the pixel's mean sample distance"))
      .param(ParamSpec::real("t-dec", 0.05, 0, 100, 0.01)
                 .withDoc("Decrease of T per background frame, divided by the pixel's mean sample distance"))
      .param(ParamSpec::real("r-scale", 10, 0, 1000, 0.5)
                 .withDoc("Scale of the colour threshold R relative to the pixel's mean sample distance"))
      .param(ParamSpec::real("r-incdec", 0.005, 0, 1, 0.001)
                 .withDoc("Relative step (0 to 1) by which R grows or shrinks per frame"))
      .param(noiseParam("noise-removal-background", 0.0004, "foreground blobs"))
      .param(noiseParam("noise-removal-foreground", 0.0008, "background holes in the foreground"))
      .param(ParamSpec::integer("lsbp-threshold", 8, 0, 32)
                 .withDoc("Largest Hamming distance, in bits (0 to 32), at which two binary patterns match"))
      .param(ParamSpec::integer("min-count", 2, 1, 1023)
                 .withDoc("Number of matching samples (at most 'samples') a pixel needs to be background"))
      .param(rateParam());
}

cv::Mat BackgroundLsbp::prepare(const ProcessContext& ctx) const {
  cv::Mat frame = frame8Or32(ctx, kImage);
  // OpenCV's local SVD values read the rows and columns next to the border ones.
  requireMinSize(ctx, kImage, 3, "the LSBP descriptor");
  return frame;
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundLsbp::create() const {
  const double lower = param<double>("t-lower"), upper = param<double>("t-upper");
  if (lower >= upper)
    throw Error("parameter 't-lower' (" + std::to_string(lower) + ") must be below 't-upper' (" +
                std::to_string(upper) + ")");
  const int samples = param<int>("samples"), minCount = param<int>("min-count");
  if (minCount > samples)
    throw Error("parameter 'min-count' (" + std::to_string(minCount) + ") must not exceed 'samples' (" +
                std::to_string(samples) + "): every pixel would be foreground");
  return cv::bgsegm::createBackgroundSubtractorLSBP(
      motionCompensation(*this), samples, param<int>("lsbp-radius"), static_cast<float>(lower),
      static_cast<float>(upper), static_cast<float>(param<double>("t-inc")),
      static_cast<float>(param<double>("t-dec")), static_cast<float>(param<double>("r-scale")),
      static_cast<float>(param<double>("r-incdec")), static_cast<float>(param<double>("noise-removal-background")),
      static_cast<float>(param<double>("noise-removal-foreground")), param<int>("lsbp-threshold"), minCount);
}

}  // namespace inet::analysis
