// IO/GStreamerSource on GStreamer's test sources: frames, stamps, rate, the end of a finite
// pipeline, and the pipelines that must fail with a message instead of hanging the net.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <thread>
#include <vector>

#include "BlockHarness.h"
#include "TestUtil.h"

using namespace inet;
using namespace inet::test;
using Clock = std::chrono::steady_clock;

namespace {
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

TEST(GStreamerSource, FramesHaveTheSizePatternAndRateAskedForWithRisingStamps) {
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "videotestsrc is-live=true pattern=red ! video/x-raw,width=320,height=240,framerate=30/1");
  std::vector<Stamp> stamps;
  for (int i = 0; i < 31; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    const cv::Mat& m = h.out<cv::Mat>("image");
    ASSERT_EQ(m.size(), cv::Size(320, 240));
    ASSERT_EQ(m.type(), CV_8UC3);
    // Red, in BGR, after GStreamer's colour conversion (YUV rounding allowed).
    const cv::Scalar mean = cv::mean(m);
    EXPECT_LT(mean[0], 8) << "frame " << i;
    EXPECT_LT(mean[1], 8) << "frame " << i;
    EXPECT_GT(mean[2], 240) << "frame " << i;
    EXPECT_EQ(h.number("index"), i);
    stamps.push_back(h.output("image").stamp());
    EXPECT_EQ(stamps.back().seq, static_cast<std::uint64_t>(i));
    if (i > 0) {
      EXPECT_GT(stamps[i].ns, stamps[i - 1].ns) << "frame " << i;
    }
  }
  // A live source's stamps are capture times by the system clock: within the last minute.
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  EXPECT_LT(now - stamps.back().ns, 60'000'000'000LL);
  // 30 frames/s within 10 %, measured after the first frame.
  const double rate = 29.0 / (stamps[30].seconds() - stamps[1].seconds());
  EXPECT_NEAR(rate, 30.0, 3.0);
}

TEST(GStreamerSource, AMovingPatternChangesAndAFinitePipelineEndsTheStream) {
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "videotestsrc pattern=ball num-buffers=5 ! video/x-raw,width=64,height=48,framerate=100/1")
      .setText("frames", "every");
  cv::Mat first;
  int frames = 0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    if (h.result().endOfStream) {
      EXPECT_TRUE(h.output("image").empty()) << "the pass that finds the end has no frame";
      break;
    }
    if (i == 0) first = h.out<cv::Mat>("image").clone();
    if (i == 4) {
      EXPECT_GT(cv::norm(first, h.out<cv::Mat>("image"), cv::NORM_L1), 0) << "the ball did not move";
    }
    ++frames;
  }
  EXPECT_EQ(frames, 5);
  EXPECT_TRUE(h.output("camera").empty()) << "no 'calibration', no model";
  EXPECT_TRUE(h.result().endOfStream);
  // A run after the end plays the pipeline again from its start.
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("index"), 0);
}

TEST(GStreamerSource, AWrongPipelineIsAClearErrorAtOnce) {
  struct Case {
    const char* pipeline;
    const char* says;
  };
  const Case cases[] = {
      {"videotestsrc ! nosuchelement", "nosuchelement"},
      {"videotestsrc nosuchproperty=3", "nosuchproperty"},
      {"videotestsrc ! ! appsink", "pipeline"},
      {"", "'pipeline' is empty"},
  };
  for (const auto& c : cases) {
    Harness h("IO/GStreamerSource");
    h.setText("pipeline", c.pipeline).set("timeout", 2.0);
    const auto t0 = Clock::now();
    EXPECT_FALSE(h.run()) << c.pipeline;
    EXPECT_LT(secondsSince(t0), 2.0) << c.pipeline << ": the check waited for the timeout";
    EXPECT_TRUE(contains(h.error(), c.says)) << c.pipeline << ": " << h.error();
    if (*c.pipeline) {
      EXPECT_TRUE(contains(h.error(), "IO/GStreamerSource")) << h.error();
    }
  }
}

TEST(GStreamerSource, ASourceThatSendsNothingFailsAfterItsTimeout) {
  // A live source whose every buffer is dropped: OpenCV's open() alone would wait forever.
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "videotestsrc is-live=true ! identity drop-probability=1.0 ! videoconvert ! appsink")
      .set("timeout", 0.5);
  const auto t0 = Clock::now();
  EXPECT_FALSE(h.run());
  EXPECT_LT(secondsSince(t0), 5.0);
  EXPECT_TRUE(contains(h.error(), "sent no frame within 0.5 s")) << h.error();
  // The next pass waits once more, and says so again; nothing is left waiting in between.
  const auto t1 = Clock::now();
  EXPECT_FALSE(h.run());
  EXPECT_GE(secondsSince(t1), 0.45);
  EXPECT_LT(secondsSince(t1), 5.0);
  EXPECT_TRUE(contains(h.error(), "sent no frame")) << h.error();
}

TEST(GStreamerSource, AMissingDeviceIsNamed) {
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "v4l2src device=/dev/video97").set("timeout", 2.0);
  const auto t0 = Clock::now();
  EXPECT_FALSE(h.run());
  EXPECT_LT(secondsSince(t0), 2.0);
  EXPECT_TRUE(contains(h.error(), "cannot play")) << h.error();
  EXPECT_TRUE(contains(h.error(), "/dev/video97")) << h.error();
}

TEST(GStreamerSource, AFileIsStampedWithItsStreamTimeAndEveryFrameIsKept) {
  // A Motion JPEG file at 10 frames/s through GStreamer's demuxer and decoder: every frame, at
  // its time in the file, and the end of the file ends the stream.
  TempDir t;
  const std::string file = t.file("ramp.avi");
  {
    cv::VideoWriter w(file, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48), true);
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 12; ++i) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(i * 20)));
  }
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "filesrc location=" + file + " ! avidemux ! jpegdec").setText("frames", "every");
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.out<cv::Mat>("image").size(), cv::Size(64, 48));
    EXPECT_NEAR(cv::mean(h.out<cv::Mat>("image"))[0], i * 20, 6) << "frame " << i;
    EXPECT_NEAR(h.output("image").stamp().seconds(), i / 10.0, 1e-3) << "frame " << i;
    EXPECT_FALSE(h.result().endOfStream) << "frame " << i;
  }
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(h.result().endOfStream);
}

TEST(GStreamerSource, ASourceThatStopsSendingFailsAfterItsTimeout) {
  // Raw gray frames through a FIFO: three are written, then the writer falls silent.
  TempDir t;
  const std::string fifo = t.file("frames.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  struct Joined : std::thread {  // joined however the test ends
    using std::thread::thread;
    ~Joined() {
      if (joinable()) join();
    }
  };
  Joined writer([fifo] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    std::vector<unsigned char> frame(64 * 64, 128);  // one filesrc block (4096 bytes) a frame
    for (int i = 0; i < 3; ++i)
      if (::write(fd, frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) break;
    std::this_thread::sleep_for(std::chrono::seconds(3));  // silent, but still open
    ::close(fd);  // then the pipeline sees its end, and the capture thread left behind ends too
  });
  Harness h("IO/GStreamerSource");
  h.setText("pipeline", "filesrc location=" + fifo +
                            " ! rawvideoparse width=64 height=64 format=gray8 framerate=10/1 ! videoconvert ! appsink")
      .setText("frames", "every")
      .set("timeout", 0.5);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(h.run()) << "frame " << i << ": " << h.error();
    EXPECT_EQ(h.out<cv::Mat>("image").cols, 64);
  }
  const auto t0 = Clock::now();
  EXPECT_FALSE(h.run());
  EXPECT_LT(secondsSince(t0), 2.5);
  EXPECT_TRUE(contains(h.error(), "stopped sending frames")) << h.error();
}
