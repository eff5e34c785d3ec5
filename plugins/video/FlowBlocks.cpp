#include "FlowBlocks.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "logicnet/Payloads.h"

namespace inet::video {

namespace {

// Throws unless `current` (input `ci`) has the size and type of `previous` (input `pi`).
void requireSameSizeAndType(const ProcessContext& ctx, int pi, const cv::Mat& previous, int ci,
                            const cv::Mat& current) {
  if (previous.size() != current.size() || previous.type() != current.type())
    throw Error("inputs '" + inputName(ctx, pi) + "' and '" + inputName(ctx, ci) +
                "' must have the same size and type, got " + describeMat(previous) + " and " + describeMat(current));
}

double meanFlowMagnitude(const cv::Mat& flow) {
  cv::Mat xy[2], magnitude;
  cv::split(flow, xy);
  cv::magnitude(xy[0], xy[1], magnitude);
  return cv::mean(magnitude)[0];
}

}  // namespace

BlockInfo OpticalFlowFarneback::describe() {
  return BlockInfo("Motion/OpticalFlowFarneback",
                   "Dense optical flow by Farneback's polynomial expansion (cv::calcOpticalFlowFarneback): the "
                   "motion of every pixel from the previous to the current frame. With 'previous' linked it "
                   "compares the two inputs; without, it compares each frame with the one of the pass before "
                   "(the first pass, and the first after a reset or a size change, outputs zero flow).")
      .in(kPrevious, type::Image, "Optional earlier frame, 8-bit single-channel, the size of 'image'", true)
      .in(kImage, type::Image, "Current frame, 8-bit single-channel (gray)")
      .out(kFlow, type::Image, "Flow, 32-bit float, 2 channels: dx, dy in pixels per pixel of the current frame")
      .out(kMagnitude, type::Double, "Mean length of the flow vectors (pixels)")
      .param(ParamSpec::real("pyrScale", 0.5, 0.1, 0.9, 0.05).withDoc("Scale between pyramid levels (< 1)"))
      .param(ParamSpec::integer("levels", 3, 1, 20).withDoc("Number of pyramid levels, the original image included"))
      .param(ParamSpec::integer("winsize", 15, 3, 255)
                 .withDoc("Averaging window (pixels); larger is more robust to noise and blurs the flow"))
      .param(ParamSpec::integer("iterations", 3, 1, 100).withDoc("Iterations at each pyramid level"))
      .param(ParamSpec::choice("polyN", {"5", "7"}, "5")
                 .withDoc("Neighbourhood of the polynomial expansion (pixels); 7 gives smoother, more robust flow"))
      .param(ParamSpec::real("polySigma", 1.1, 0.1, 10, 0.1)
                 .withDoc("Gaussian sigma of the polynomial expansion (pixels); about 1.1 for polyN 5, 1.5 for 7"))
      .param(ParamSpec::boolean("gaussian", false)
                 .withDoc("Gaussian instead of box averaging window (slower, more accurate)"));
}

void OpticalFlowFarneback::process(ProcessContext& ctx) {
  const cv::Mat& current = requireImage(ctx, kImage);
  if (current.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(current.type()) +
                " (convert to gray first)");
  cv::Mat previous;
  if (ctx.has(kPrevious)) {
    previous = requireImage(ctx, kPrevious);
    requireSameSizeAndType(ctx, kPrevious, previous, kImage, current);
  } else {
    if (!previous_.empty() && previous_.size() != current.size())
      ctx.log(LogLevel::Info,
              "frame size changed from " + describeMat(previous_) + " to " + describeMat(current) + "; starting over");
    else
      previous = previous_;
    previous_ = current;
  }
  cv::Mat flow;
  if (previous.empty()) {
    flow = cv::Mat::zeros(current.size(), CV_32FC2);
  } else {
    const int polyN = param<int>("polyN") == 0 ? 5 : 7;
    cv::calcOpticalFlowFarneback(previous, current, flow, param<double>("pyrScale"), param<int>("levels"),
                                 param<int>("winsize"), param<int>("iterations"), polyN, param<double>("polySigma"),
                                 param<bool>("gaussian") ? cv::OPTFLOW_FARNEBACK_GAUSSIAN : 0);
  }
  const double magnitude = meanFlowMagnitude(flow);
  ctx.out(kFlow, std::move(flow));
  ctx.out(kMagnitude, magnitude);
}

BlockInfo FlowToColor::describe() {
  return BlockInfo("Motion/FlowToColor",
                   "Shows a dense flow field as a colour image: the direction of motion is the hue (right red, down "
                   "green-yellow, left cyan, up violet), the speed the brightness (black = still).")
      .in(kFlow, type::Image, "Flow, 32-bit float, 2 channels (dx, dy in pixels), e.g. from OpticalFlowFarneback")
      .out(kImage, type::Image, "BGR image, 8-bit, the size of the flow")
      .param(ParamSpec::real("maxMagnitude", 0, 0, 1000, 0.5)
                 .withDoc("Speed shown at full brightness (pixels); faster is clipped. 0 = the frame's largest speed"));
}

void FlowToColor::process(ProcessContext& ctx) {
  const cv::Mat& flow = requireImage(ctx, kFlow);
  if (flow.type() != CV_32FC2)
    throw Error("input 'flow' must be 32-bit float with 2 channels (dx, dy), got " + cv::typeToString(flow.type()));
  cv::Mat xy[2], magnitude, angle;
  cv::split(flow, xy);
  cv::cartToPolar(xy[0], xy[1], magnitude, angle, true);
  double top = param<double>("maxMagnitude");
  if (top <= 0) cv::minMaxLoc(magnitude, nullptr, &top);
  cv::Mat hsv[3];
  angle.convertTo(hsv[0], CV_8U, 0.5);  // 8-bit hue runs 0..180 for 0..360 degrees
  hsv[1] = cv::Mat(flow.size(), CV_8U, cv::Scalar(255));
  magnitude.convertTo(hsv[2], CV_8U, top > 0 ? 255.0 / top : 0.0);  // saturates above 'top'
  cv::Mat merged, out;
  cv::merge(hsv, 3, merged);
  cv::cvtColor(merged, out, cv::COLOR_HSV2BGR);
  ctx.out(kImage, std::move(out));
}

BlockInfo OpticalFlowLK::describe() {
  return BlockInfo("Motion/OpticalFlowLK",
                   "Tracks points from the previous to the current frame with pyramidal Lucas-Kanade "
                   "(cv::calcOpticalFlowPyrLK). Outputs the new positions of the points that were found, their "
                   "old positions in the same order, and a status per input point.")
      .in(kPrevious, type::Image, "Previous frame, 8-bit, 1 or 3 channels")
      .in(kImage, type::Image, "Current frame, same size and type as 'previous'")
      .in(kPointsIn, type::Points2D, "Points to track, in the previous frame (pixels), e.g. from ShiTomasiCorners")
      .out(kPointsOut, type::Points2D, "New positions of the tracked points (pixels)")
      .out(kFrom, type::Points2D, "Previous positions of the tracked points, in the same order (pixels)")
      .out(kStatus, type::Numbers, "Per input point: 1 when it was tracked, 0 when it was lost")
      .out(kCount, type::Int, "Number of tracked points")
      .param(ParamSpec::integer("winSize", 21, 3, 255).withDoc("Search window at each pyramid level (pixels)"))
      .param(ParamSpec::integer("maxLevel", 3, 0, 10).withDoc("Highest pyramid level; 0 = no pyramid"))
      .param(ParamSpec::integer("iterations", 30, 1, 1000).withDoc("Largest number of iterations per level"))
      .param(ParamSpec::real("epsilon", 0.01, 0.00001, 10, 0.01)
                 .withDoc("The iteration stops when the window moves less than this (pixels)"))
      .param(ParamSpec::real("minEigThreshold", 0.0001, 0.0, 1.0, 0.0001)
                 .withDoc("Points whose gradient matrix has a smaller minimum eigenvalue (normalised by the window "
                          "area) are lost"));
}

void OpticalFlowLK::process(ProcessContext& ctx) {
  const cv::Mat& previous = requireImage(ctx, kPrevious);
  const cv::Mat& current = requireImage(ctx, kImage);
  const auto& points = ctx.in<Points2D>(kPointsIn);
  requireDepth(ctx, kPrevious, {CV_8U}, "8-bit with 1 or 3 channels");
  requireChannels(ctx, kPrevious, {1, 3}, "8-bit with 1 or 3 channels");
  requireSameSizeAndType(ctx, kPrevious, previous, kImage, current);
  Points2D tracked, from;
  Numbers status(points.size(), 0.0);
  if (!points.empty()) {
    Points2D next;
    std::vector<unsigned char> found;
    std::vector<float> error;
    const int w = param<int>("winSize");
    cv::calcOpticalFlowPyrLK(previous, current, points, next, found, error, cv::Size(w, w), param<int>("maxLevel"),
                             cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, param<int>("iterations"),
                                              param<double>("epsilon")),
                             0, param<double>("minEigThreshold"));
    for (std::size_t i = 0; i < points.size(); ++i)
      if (found[i]) {
        status[i] = 1.0;
        tracked.push_back(next[i]);
        from.push_back(points[i]);
      }
  }
  const auto count = static_cast<std::int64_t>(tracked.size());
  ctx.out(kPointsOut, std::move(tracked));
  ctx.out(kFrom, std::move(from));
  ctx.out(kStatus, std::move(status));
  ctx.out(kCount, count);
}

}  // namespace inet::video
