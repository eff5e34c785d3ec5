// IO/GenICamCamera against aravis' fake GigE Vision camera, opened by address on the loopback
// interface (never by discovery): frames, exposure and gain, a camera that goes away.

#include <arv.h>
#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/core.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"

using namespace inet;
using namespace inet::test;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// aravis' fake GigE Vision camera, serving on 127.0.0.1 while the object lives.
class FakeCamera {
 public:
  FakeCamera() : fake_(arv_gv_fake_camera_new("127.0.0.1", "INET-TEST")) {}
  ~FakeCamera() { stop(); }
  bool running() const { return fake_ && arv_gv_fake_camera_is_running(fake_); }
  void stop() {
    if (fake_) g_object_unref(fake_);
    fake_ = nullptr;
  }

 private:
  ArvGvFakeCamera* fake_;
};

}  // namespace

TEST(GenICamCamera, FramesHaveTheSizeExposureAndGainAskedForWithRisingStamps) {
  FakeCamera fake;
  ASSERT_TRUE(fake.running()) << "aravis' fake camera could not start on 127.0.0.1";
  Harness h("IO/GenICamCamera");
  h.setText("address", "127.0.0.1")
      .set("width", std::int64_t{320})
      .set("height", std::int64_t{240})
      .set("fps", 25.0)
      .set("exposure", 5000.0)
      .set("gain", 3.0)
      .setText("frames", "every");
  std::vector<Stamp> stamps;
  cv::Mat first;
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(h.run()) << "frame " << i << ": " << h.error();
    const cv::Mat& m = h.out<cv::Mat>("image");
    ASSERT_EQ(m.size(), cv::Size(320, 240));
    ASSERT_EQ(m.type(), CV_8UC1);
    EXPECT_EQ(h.number("index"), i);
    EXPECT_DOUBLE_EQ(h.number("exposure"), 5000);
    EXPECT_DOUBLE_EQ(h.number("gain"), 3);
    double lo = 0, hi = 0;
    cv::minMaxLoc(m, &lo, &hi);
    EXPECT_LT(lo, hi) << "frame " << i << " is flat: the fake camera draws a pattern";
    if (i == 0) first = m.clone();
    stamps.push_back(h.output("image").stamp());
    if (i > 0) {
      EXPECT_GT(stamps[i].ns, stamps[i - 1].ns) << "frame " << i;
    }
  }
  EXPECT_GT(cv::norm(first, h.out<cv::Mat>("image"), cv::NORM_L1), 0) << "the pattern did not move";
  // 25 frames/s within 10 %: every frame was taken, so the stamps are the camera's rhythm.
  const double rate = 10.0 / (stamps[11].seconds() - stamps[1].seconds());
  EXPECT_NEAR(rate, 25.0, 2.5);
}

TEST(GenICamCamera, ExposureAndGainChangeWhileTheCameraStreams) {
  FakeCamera fake;
  ASSERT_TRUE(fake.running());
  Harness h("IO/GenICamCamera");
  h.setText("address", "127.0.0.1").set("exposure", 8000.0);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_DOUBLE_EQ(h.number("exposure"), 8000);
  h.set("exposure", 2500.0).set("gain", 6.0);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_DOUBLE_EQ(h.number("exposure"), 2500);
  EXPECT_DOUBLE_EQ(h.number("gain"), 6);
  EXPECT_EQ(h.number("index"), 1) << "the camera was opened again instead of being set";
}

TEST(GenICamCamera, ACameraThatGoesAwayWhileStreamingIsAnErrorNotAHang) {
  auto fake = std::make_unique<FakeCamera>();
  ASSERT_TRUE(fake->running());
  Harness h("IO/GenICamCamera");
  h.setText("address", "127.0.0.1").set("timeout", 0.5);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(h.run()) << h.error();
  fake.reset();
  const auto t0 = Clock::now();
  bool failed = false;
  for (int i = 0; i < 4 && !failed; ++i) failed = !h.run();  // a frame or two may still be queued
  EXPECT_TRUE(failed);
  EXPECT_LT(secondsSince(t0), 10.0);
  EXPECT_TRUE(contains(h.error(), "camera 127.0.0.1")) << h.error();
  EXPECT_TRUE(contains(h.error(), "IO/GenICamCamera")) << h.error();
}

TEST(GenICamCamera, NoCameraAWrongAddressAndNoAddressAreClearErrors) {
  {
    Harness h("IO/GenICamCamera");
    h.setText("address", "127.0.0.1").set("timeout", 0.5);
    const auto t0 = Clock::now();
    EXPECT_FALSE(h.run());
    EXPECT_LT(secondsSince(t0), 10.0);
    EXPECT_TRUE(contains(h.error(), "127.0.0.1")) << h.error();
  }
  {
    Harness h("IO/GenICamCamera");
    h.setText("address", "camera-on-the-shelf");
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "'camera-on-the-shelf' is not an IP address")) << h.error();
  }
  {
    Harness h("IO/GenICamCamera");
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "'address' is empty")) << h.error();
  }
}
