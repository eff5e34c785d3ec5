#include "MotionBlocks.h"

#include <opencv2/imgproc.hpp>

namespace inet::video {

namespace {
std::string restartText(const cv::Mat& before, const cv::Mat& now) {
  return "frame changed from " + describeMat(before) + " to " + describeMat(now) + "; starting over";
}
}  // namespace

BlockInfo FrameDifference::describe() {
  return BlockInfo("Motion/FrameDifference",
                   "Absolute difference between each frame and the one before (cv::absdiff). The first pass, and "
                   "the first pass after a reset or a change of frame size or type, outputs zeros.")
      .in(kImage, type::Image, "Frame, any depth and channel count")
      .out(kResult, type::Image, "Absolute difference to the previous frame, same size and type");
}

void FrameDifference::process(ProcessContext& ctx) {
  const cv::Mat& frame = requireImage(ctx, kImage);
  cv::Mat out;
  if (previous_.empty()) {
    out = cv::Mat::zeros(frame.size(), frame.type());
  } else if (previous_.size() != frame.size() || previous_.type() != frame.type()) {
    ctx.log(LogLevel::Info, restartText(previous_, frame));
    out = cv::Mat::zeros(frame.size(), frame.type());
  } else {
    cv::absdiff(frame, previous_, out);
  }
  previous_ = frame;
  ctx.out(kResult, std::move(out));
}

BlockInfo RunningAverage::describe() {
  return BlockInfo("Motion/RunningAverage",
                   "Exponential running average of the frames (cv::accumulateWeighted): average = (1 - alpha) x "
                   "average + alpha x frame. The first frame, and the first after a reset or a change of frame size "
                   "or channel count, starts the average.")
      .in(kImage, type::Image, "Frame: 8-bit, 16-bit, 32-bit or 64-bit float, 1, 3 or 4 channels")
      .out(kAverage, type::Image, "Running average, 32-bit float (64-bit for 64-bit input), same channels")
      .param(ParamSpec::real("alpha", 0.05, 0.0001, 1.0, 0.01)
                 .withDoc("Weight of the new frame (0 < alpha <= 1); about 1 / the number of frames remembered"));
}

void RunningAverage::process(ProcessContext& ctx) {
  const cv::Mat& frame = requireImage(ctx, kImage);
  const std::string expected = "8-bit, 16-bit, 32-bit or 64-bit float with 1, 3 or 4 channels";
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F, CV_64F}, expected);
  requireChannels(ctx, kImage, {1, 3, 4}, expected);
  const int depth = frame.depth() == CV_64F ? CV_64F : CV_32F;
  const int type = CV_MAKETYPE(depth, frame.channels());
  if (!average_.empty() && (average_.size() != frame.size() || average_.type() != type)) {
    ctx.log(LogLevel::Info, restartText(average_, frame));
    average_ = cv::Mat();
  }
  cv::Mat next;
  if (average_.empty()) {
    frame.convertTo(next, depth);
  } else {
    // The last average was output and may still be held downstream: accumulate into a new matrix.
    average_.copyTo(next);
    cv::accumulateWeighted(frame, next, param<double>("alpha"));
  }
  average_ = next;
  ctx.out(kAverage, std::move(next));
}

namespace {
// The ports of the background subtractors: BackgroundBlock::process() and withCommonParams().
constexpr In kImage{0, "image"};
constexpr Out kMask{0, "mask"};
}  // namespace

void BackgroundBlock::paramChanged(std::string_view name) {
  // The learning rate is given to every apply(); the other parameters shape the model.
  if (name != "learningRate") model_.release();
}

void BackgroundBlock::process(ProcessContext& ctx) {
  const cv::Mat& frame = requireImage(ctx, kImage);
  if (acceptsFloat()) {
    const std::string expected = "8-bit or 32-bit float with 1 or 3 channels";
    requireDepth(ctx, kImage, {CV_8U, CV_32F}, expected);
    requireChannels(ctx, kImage, {1, 3}, expected);
  } else {
    requireDepth(ctx, kImage, {CV_8U}, "8-bit with 1 or 3 channels");
    requireChannels(ctx, kImage, {1, 3}, "8-bit with 1 or 3 channels");
  }
  if (!model_) {
    model_ = create();
    rngState_ = cv::RNG().state;
  }
  cv::Mat mask;
  cv::RNG& rng = cv::theRNG();
  const std::uint64_t callerState = rng.state;
  rng.state = rngState_;
  try {
    model_->apply(frame, mask, param<double>("learningRate"));
  } catch (const cv::Exception& e) {
    rng.state = callerState;
    throw Error("background subtraction failed on " + describeMat(frame) + ": " + e.err);
  }
  rngState_ = rng.state;
  rng.state = callerState;
  ctx.out(kMask, std::move(mask));
}

namespace {
constexpr const char* kFrameDoc = "Frame; the model restarts when its size or type changes";
constexpr const char* kMaskDoc =
    "Foreground mask, 8-bit: 255 foreground, 127 shadow (with detectShadows), 0 background";

BlockInfo withCommonParams(BlockInfo&& info, std::string frameDoc) {
  return std::move(info)
      .in(kImage, type::Image, std::move(frameDoc))
      .out(kMask, type::Image, kMaskDoc)
      .param(ParamSpec::integer("history", 500, 1, 100000).withDoc("Number of recent frames the model is built from"))
      .param(ParamSpec::boolean("detectShadows", true)
                 .withDoc("Mark shadows (gray 127) instead of foreground; a little slower"))
      .param(ParamSpec::real("shadowThreshold", 0.5, 0.01, 1.0, 0.05)
                 .withDoc("A darker pixel is a shadow when its brightness is at least this fraction of the "
                          "background's (0 to 1; 0.5 = up to twice as dark)"))
      .param(ParamSpec::real("learningRate", -1, -1, 1, 0.001)
                 .withDoc("How fast the model adapts (0 = frozen, 1 = rebuilt from the last frame); -1 = automatic "
                          "from the history"));
}
}  // namespace

BlockInfo BackgroundMog2::describe() {
  return withCommonParams(
             BlockInfo("Motion/BackgroundMOG2",
                       "Separates moving foreground from the background with an adaptive Gaussian mixture per pixel "
                       "(cv::BackgroundSubtractorMOG2). Stateful: the model learns from every frame until reset."),
             std::string(kFrameDoc) + "; 8-bit or 32-bit float, 1 or 3 channels")
      .param(ParamSpec::real("varThreshold", 16, 0.1, 10000, 1)
                 .withDoc("Squared Mahalanobis distance beyond which a pixel is foreground (squared sigmas)"));
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundMog2::create() const {
  auto m = cv::createBackgroundSubtractorMOG2(param<int>("history"), param<double>("varThreshold"),
                                              param<bool>("detectShadows"));
  m->setShadowThreshold(param<double>("shadowThreshold"));
  return m;
}

BlockInfo BackgroundKnn::describe() {
  return withCommonParams(
             BlockInfo("Motion/BackgroundKNN",
                       "Separates moving foreground from the background by comparing each pixel with its nearest "
                       "stored samples (cv::BackgroundSubtractorKNN); good when the foreground is small. Stateful: "
                       "the model learns from every frame until reset. Its random sample updates start from the "
                       "same seed after every reset, so a run is reproducible."),
             std::string(kFrameDoc) + "; 8-bit, 1 or 3 channels")
      .param(ParamSpec::real("dist2Threshold", 400, 1, 100000, 10)
                 .withDoc("Squared distance (gray levels squared) within which a sample counts as a neighbour"));
}

cv::Ptr<cv::BackgroundSubtractor> BackgroundKnn::create() const {
  auto m = cv::createBackgroundSubtractorKNN(param<int>("history"), param<double>("dist2Threshold"),
                                             param<bool>("detectShadows"));
  m->setShadowThreshold(param<double>("shadowThreshold"));
  return m;
}

}  // namespace inet::video
