// The motion blocks, each checked against the same calls to plain OpenCV, frame by frame.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video.hpp>
#include <opencv2/videoio.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {

// The first `n` frames of vtest.avi (768x576 BGR), read once.
const std::vector<cv::Mat>& vtestFrames(std::size_t n = 25) {
  static std::vector<cv::Mat> frames;
  if (frames.size() >= n) return frames;
  const std::string file = kData + "/vtest.avi";
  cv::VideoCapture cap(file, cv::CAP_FFMPEG);
  if (!cap.isOpened()) cap.open(file);
  EXPECT_TRUE(cap.isOpened()) << "cannot open " << file;
  frames.clear();
  cv::Mat f;
  while (frames.size() < n && cap.read(f)) frames.push_back(f.clone());
  EXPECT_EQ(frames.size(), n);
  return frames;
}

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && (a.empty() || cv::norm(a, b, cv::NORM_INF) == 0);
}

}  // namespace

TEST(Video, FrameDifferenceStartsWithZerosAndForgetsOnReset) {
  const auto& frames = vtestFrames();
  ASSERT_GE(frames.size(), 4u);
  Harness h("Motion/FrameDifference");
  for (std::size_t i = 0; i < 4; ++i) {
    h.input("image", frames[i]);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = i == 0 ? cv::Mat::zeros(frames[0].size(), frames[0].type()) : cv::Mat();
    if (i > 0) cv::absdiff(frames[i], frames[i - 1], want);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << i;
    EXPECT_TRUE(i == 0 || cv::norm(want, cv::NORM_INF) > 0);
  }
  h.block().reset();
  h.input("image", frames[5]);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::countNonZero(gray(h.out<cv::Mat>("image"))), 0);
  // A new frame size starts over instead of failing.
  h.input("image", gray(frames[6]));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::countNonZero(h.out<cv::Mat>("image")), 0);
}

TEST(Video, RunningAverageMatchesAccumulateWeighted) {
  const auto& frames = vtestFrames();
  Harness h("Motion/RunningAverage");
  h.set("alpha", 0.2);
  cv::Mat want;
  std::vector<cv::Mat> outputs;
  for (std::size_t i = 0; i < 6; ++i) {
    h.input("image", frames[i]);
    ASSERT_TRUE(h.run()) << h.error();
    if (i == 0)
      frames[0].convertTo(want, CV_32F);
    else
      cv::accumulateWeighted(frames[i], want, 0.2);
    outputs.push_back(h.out<cv::Mat>("average"));
    EXPECT_TRUE(sameMat(outputs.back(), want)) << i;
  }
  // Outputs already handed out are never changed by later passes.
  cv::Mat first;
  frames[0].convertTo(first, CV_32F);
  EXPECT_TRUE(sameMat(outputs[0], first));
  h.block().reset();
  h.input("image", frames[7]);
  ASSERT_TRUE(h.run()) << h.error();
  frames[7].convertTo(first, CV_32F);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("average"), first));
}

TEST(Video, BackgroundMog2MatchesOpenCvOnVtest) {
  const auto& frames = vtestFrames();
  for (bool shadows : {true, false}) {
    Harness h("Motion/BackgroundMOG2");
    h.set("history", std::int64_t{200}).set("varThreshold", 25.0).set("detectShadows", shadows);
    auto mog = cv::createBackgroundSubtractorMOG2(200, 25.0, shadows);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      h.input("image", frames[i]);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      mog->apply(frames[i], want);
      ASSERT_TRUE(sameMat(h.out<cv::Mat>("mask"), want)) << "frame " << i;
    }
    EXPECT_GT(cv::countNonZero(h.out<cv::Mat>("mask")), 100);  // people walk in vtest.avi
    // After a reset the block learns from scratch, like a new subtractor.
    h.block().reset();
    auto fresh = cv::createBackgroundSubtractorMOG2(200, 25.0, shadows);
    for (std::size_t i = 10; i < 13; ++i) {
      h.input("image", frames[i]);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      fresh->apply(frames[i], want);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("mask"), want)) << "after reset, frame " << i;
    }
  }
}

TEST(Video, BackgroundMog2FixedLearningRate) {
  const auto& frames = vtestFrames();
  Harness h("Motion/BackgroundMOG2");
  h.set("learningRate", 0.05).set("shadowThreshold", 0.7);
  auto mog = cv::createBackgroundSubtractorMOG2(500, 16, true);
  mog->setShadowThreshold(0.7);
  for (std::size_t i = 0; i < 10; ++i) {
    h.input("image", gray(frames[i]));
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want;
    mog->apply(gray(frames[i]), want, 0.05);
    ASSERT_TRUE(sameMat(h.out<cv::Mat>("mask"), want)) << "frame " << i;
  }
}

TEST(Video, BackgroundKnnMatchesOpenCvOnVtest) {
  const auto& frames = vtestFrames();
  Harness h("Motion/BackgroundKNN");
  h.set("history", std::int64_t{100}).set("dist2Threshold", 300.0).set("learningRate", -1.0);
  // KNN updates its samples at random with cv::theRNG(); the block runs it from a generator of its own that
  // starts at the default seed of cv::RNG, which the reference reproduces here.
  auto knn = cv::createBackgroundSubtractorKNN(100, 300.0, true);
  std::uint64_t state = cv::RNG().state;
  auto apply = [&](const cv::Mat& frame) {
    const std::uint64_t saved = cv::theRNG().state;
    cv::theRNG().state = state;
    cv::Mat mask;
    knn->apply(frame, mask);
    state = cv::theRNG().state;
    cv::theRNG().state = saved;
    return mask;
  };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    h.input("image", frames[i]);
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_TRUE(sameMat(h.out<cv::Mat>("mask"), apply(frames[i]))) << "frame " << i;
  }
  EXPECT_GT(cv::countNonZero(h.out<cv::Mat>("mask")), 100);
  // After a reset: a new model from the same seed.
  h.block().reset();
  knn = cv::createBackgroundSubtractorKNN(100, 300.0, true);
  state = cv::RNG().state;
  for (std::size_t i = 0; i < 15; ++i) {
    h.input("image", frames[i]);
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_TRUE(sameMat(h.out<cv::Mat>("mask"), apply(frames[i]))) << "after reset, frame " << i;
  }
}

namespace {
double meanMagnitude(const cv::Mat& flow) {
  cv::Mat xy[2], mag;
  cv::split(flow, xy);
  cv::magnitude(xy[0], xy[1], mag);
  return cv::mean(mag)[0];
}
}  // namespace

TEST(Video, FarnebackMatchesOpenCvWithTwoInputsAndStatefully) {
  cv::Mat a = cv::imread(kData + "/rubberwhale1.png", cv::IMREAD_GRAYSCALE);
  cv::Mat b = cv::imread(kData + "/rubberwhale2.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  cv::Mat want;
  cv::calcOpticalFlowFarneback(a, b, want, 0.5, 4, 13, 5, 7, 1.5, cv::OPTFLOW_FARNEBACK_GAUSSIAN);
  ASSERT_EQ(want.type(), CV_32FC2);
  {
    Harness h("Motion/OpticalFlowFarneback");
    h.set("levels", std::int64_t{4}).set("winsize", std::int64_t{13}).set("iterations", std::int64_t{5});
    h.setText("polyN", "7").set("polySigma", 1.5).set("gaussian", true);
    h.input("previous", a).input("image", b);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("flow"), want));
    EXPECT_EQ(h.number("magnitude"), meanMagnitude(want));
    EXPECT_GT(h.number("magnitude"), 0.1);
  }
  {  // one input: the previous frame is the one of the pass before
    Harness h("Motion/OpticalFlowFarneback");
    h.set("levels", std::int64_t{4}).set("winsize", std::int64_t{13}).set("iterations", std::int64_t{5});
    h.setText("polyN", "7").set("polySigma", 1.5).set("gaussian", true);
    h.input("image", a);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("flow"), cv::Mat::zeros(a.size(), CV_32FC2)));
    EXPECT_EQ(h.number("magnitude"), 0);
    h.input("image", b);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("flow"), want));
    h.block().reset();
    h.input("image", a);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("magnitude"), 0);
  }
}

TEST(Video, LucasKanadeMatchesOpenCv) {
  cv::Mat a = cv::imread(kData + "/rubberwhale1.png", cv::IMREAD_GRAYSCALE);
  cv::Mat b = cv::imread(kData + "/rubberwhale2.png", cv::IMREAD_GRAYSCALE);
  Points2D points;
  cv::goodFeaturesToTrack(a, points, 300, 0.01, 8);
  points.emplace_back(-500.f, -500.f);  // far outside: lost
  Harness h("Motion/OpticalFlowLK");
  h.set("winSize", std::int64_t{15}).set("maxLevel", std::int64_t{2});
  h.input("previous", a).input("image", b).input("points", points);
  ASSERT_TRUE(h.run()) << h.error();
  Points2D next;
  std::vector<unsigned char> status;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(a, b, points, next, status, err, cv::Size(15, 15), 2,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01), 0, 1e-4);
  Points2D tracked, from;
  Numbers st;
  for (std::size_t i = 0; i < points.size(); ++i) {
    st.push_back(status[i] ? 1.0 : 0.0);
    if (status[i]) {
      tracked.push_back(next[i]);
      from.push_back(points[i]);
    }
  }
  EXPECT_EQ(h.out<Points2D>("points"), tracked);
  EXPECT_EQ(h.out<Points2D>("from"), from);
  EXPECT_EQ(h.out<Numbers>("status"), st);
  EXPECT_EQ(h.number("count"), static_cast<double>(tracked.size()));
  EXPECT_EQ(st.back(), 0.0);
  EXPECT_GT(tracked.size(), 200u);

  h.input("points", Points2D{});
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("count"), 0);
}

TEST(Video, FlowToColorMatchesHsvCoding) {
  cv::Mat a = cv::imread(kData + "/rubberwhale1.png", cv::IMREAD_GRAYSCALE);
  cv::Mat b = cv::imread(kData + "/rubberwhale2.png", cv::IMREAD_GRAYSCALE);
  cv::Mat flow;
  cv::calcOpticalFlowFarneback(a, b, flow, 0.5, 3, 15, 3, 5, 1.1, 0);
  for (double top : {0.0, 2.0}) {
    Harness h("Motion/FlowToColor");
    h.set("maxMagnitude", top).input("flow", flow);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat xy[2], mag, ang, hsv[3], merged, want;
    cv::split(flow, xy);
    cv::cartToPolar(xy[0], xy[1], mag, ang, true);
    double m = top;
    if (m <= 0) cv::minMaxLoc(mag, nullptr, &m);
    ang.convertTo(hsv[0], CV_8U, 0.5);
    hsv[1] = cv::Mat(flow.size(), CV_8U, cv::Scalar(255));
    mag.convertTo(hsv[2], CV_8U, 255.0 / m);
    cv::merge(hsv, 3, merged);
    cv::cvtColor(merged, want, cv::COLOR_HSV2BGR);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << top;
  }
  // Rightward motion is red, still is black.
  cv::Mat right(4, 4, CV_32FC2, cv::Scalar(3, 0));
  right.at<cv::Vec2f>(0, 0) = cv::Vec2f(0, 0);
  Harness h("Motion/FlowToColor");
  h.input("flow", right);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<cv::Mat>("image").at<cv::Vec3b>(1, 1), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(h.out<cv::Mat>("image").at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
}

// Every block refuses bad images with a message that names the port and says what it expected.
TEST(Video, BadImagesAreRefusedWithClearMessages) {
  cv::Mat g(48, 64, CV_8UC1, cv::Scalar(3));
  cv::Mat g2(40, 64, CV_8UC1, cv::Scalar(3));
  cv::Mat c(48, 64, CV_8UC3, cv::Scalar(3));
  cv::Mat c2(48, 64, CV_8UC2, cv::Scalar(3));
  cv::Mat f(48, 64, CV_32FC1, cv::Scalar(3));
  cv::Mat s16(48, 64, CV_16SC1, cv::Scalar(3));
  struct Case {
    const char* type;
    std::vector<std::pair<std::string, cv::Mat>> inputs;
    const char* message;
  } cases[] = {
      {"Motion/FrameDifference", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Motion/RunningAverage", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Motion/RunningAverage", {{"image", s16}}, "input 'image' must be 8-bit, 16-bit, 32-bit or 64-bit float"},
      {"Motion/RunningAverage", {{"image", c2}}, "with 1, 3 or 4 channels"},
      {"Motion/BackgroundMOG2", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Motion/BackgroundMOG2", {{"image", s16}}, "input 'image' must be 8-bit or 32-bit float with 1 or 3"},
      {"Motion/BackgroundMOG2", {{"image", c2}}, "input 'image' must be 8-bit or 32-bit float with 1 or 3"},
      {"Motion/BackgroundKNN", {{"image", f}}, "input 'image' must be 8-bit with 1 or 3 channels"},
      {"Motion/OpticalFlowFarneback", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Motion/OpticalFlowFarneback", {{"image", c}}, "input 'image' must be 8-bit single-channel"},
      {"Motion/OpticalFlowFarneback", {{"previous", g2}, {"image", g}}, "must have the same size and type"},
      {"Motion/OpticalFlowFarneback", {{"previous", cv::Mat()}, {"image", g}}, "input 'previous' is empty"},
      {"Motion/OpticalFlowLK", {{"previous", cv::Mat()}, {"image", g}}, "input 'previous' is empty"},
      {"Motion/OpticalFlowLK", {{"previous", f}, {"image", f}}, "input 'previous' must be 8-bit with 1 or 3"},
      {"Motion/OpticalFlowLK", {{"previous", g}, {"image", c}}, "inputs 'previous' and 'image' must have the same"},
      {"Motion/FlowToColor", {{"flow", cv::Mat()}}, "input 'flow' is empty"},
      {"Motion/FlowToColor", {{"flow", f}}, "input 'flow' must be 32-bit float with 2 channels"},
  };
  for (const auto& k : cases) {
    Harness h(k.type);
    for (const auto& [port, m] : k.inputs) h.input(port, m);
    if (std::string(k.type) == "Motion/OpticalFlowLK") h.input("points", Points2D{{1.f, 1.f}});
    ASSERT_FALSE(h.run()) << k.type << ": " << k.message;
    EXPECT_TRUE(contains(h.error(), k.message)) << k.type << ": " << h.error();
  }
}

// Tiny frames (smaller than any window or pyramid) give a result or a clear error, never a crash.
TEST(Video, TinyFramesNeverCrash) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(2, 3), cv::Size(7, 5), cv::Size(16, 16)}) {
    cv::Mat a(size, CV_8UC1), b(size, CV_8UC1);
    cv::randu(a, 0, 255);
    cv::randu(b, 0, 255);
    for (const char* type : {"Motion/FrameDifference", "Motion/RunningAverage", "Motion/BackgroundMOG2",
                             "Motion/BackgroundKNN", "Motion/OpticalFlowFarneback"}) {
      Harness h(type);
      for (const cv::Mat& m : {a, b, a}) {
        h.input("image", m);
        EXPECT_TRUE(h.run()) << type << " " << size << ": " << h.error();
      }
    }
    Harness lk("Motion/OpticalFlowLK");
    lk.input("previous", a).input("image", b).input("points", Points2D{{0, 0}, {0.5f, 0.5f}});
    EXPECT_TRUE(lk.run()) << size << ": " << lk.error();
  }
}
