#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "TestUtil.h"
#include "logicnet/Session.h"

using namespace inet;
using namespace inet::test;

TEST(Session, LoadSetRunReadOutputs) {
  Session s(sourceDir() + "/nets/gray-threshold.inet");
  s.set("load.path", kData + "/baboon.jpg");
  s.set("threshold.value", "97");
  RunResult r = s.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
  cv::Mat got = s.output("threshold.image").get<cv::Mat>();
  cv::Mat gray, want;
  cv::cvtColor(cv::imread(kData + "/baboon.jpg"), gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, want, 97, 255, cv::THRESH_BINARY);
  EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0);
  EXPECT_THROW(s.output("nope.image"), Error);
  EXPECT_THROW(s.output("threshold"), Error);
  EXPECT_THROW(s.set("threshold.value", "999"), ParamError);
}

TEST(Session, FeedsNetInputs) {
  auto net = std::make_unique<Net>();
  int in = net->addBlock("Net/Input", "image");
  net->block(in)->setParam("name", std::string("image"));
  net->block(in)->setParam("type", std::string("image"));
  int thr = net->addBlock("Segmentation/Threshold", "threshold");
  link(*net, in, "out", thr, "image");
  Session s(std::move(net));
  cv::Mat frame(4, 4, CV_8UC1, cv::Scalar(200));
  s.setInput("image", Value::make<cv::Mat>(type::Image, frame));
  ASSERT_EQ(s.run().status, RunStatus::Done);
  EXPECT_EQ(s.output("threshold.image").get<cv::Mat>().at<uchar>(0, 0), 255);
  cv::Mat dark(4, 4, CV_8UC1, cv::Scalar(10));
  s.setInput("image", Value::make<cv::Mat>(type::Image, dark));
  ASSERT_EQ(s.run().status, RunStatus::Done);
  EXPECT_EQ(s.output("threshold.image").get<cv::Mat>().at<uchar>(0, 0), 0);
  EXPECT_THROW(s.setInput("depth", Value()), Error);
}

TEST(Session, CancelFromAnotherThread) {
  auto net = std::make_unique<Net>();
  net->addBlock("Test/Sleep", "sleep");
  Session s(std::move(net));
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    s.cancel();
  });
  EXPECT_EQ(s.run().status, RunStatus::Cancelled);
  t.join();
}

TEST(EventLog, IsThreadSafeAndNotifiesListeners) {
  EventLog log;
  std::atomic<int> heard{0};
  int id = log.subscribe([&](const Event&) { heard++; });
  std::vector<std::thread> ts;
  for (int t = 0; t < 4; ++t)
    ts.emplace_back([&, t] {
      for (int i = 0; i < 1000; ++i) log.add(LogLevel::Info, t, "b", "x");
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(log.size(), 4000u);
  EXPECT_EQ(heard.load(), 4000);
  log.unsubscribe(id);
  log.add(LogLevel::Warning, -1, "", "after");
  EXPECT_EQ(heard.load(), 4000);
  log.setCapacity(10);
  log.add(LogLevel::Info, -1, "", "last");
  EXPECT_EQ(log.size(), 10u);
  EXPECT_EQ(log.events().back().text, "last");
}

namespace {
/// Each pass the session reports, with whether it said the run ends there.
struct PassLog : SessionListener {
  std::mutex m;
  std::condition_variable cv;
  std::vector<bool> last;
  int runsEnded = 0;
  void passFinished(const Net&, const Executor&, const RunResult&, bool isLast) override {
    std::lock_guard l(m);
    last.push_back(isLast);
    cv.notify_all();
  }
  void runChanged(const Net&, const Executor&, bool running, const RunResult*) override {
    std::lock_guard l(m);
    runsEnded += !running;
    cv.notify_all();
  }
  bool waitForRunsEnded(int n) {
    std::unique_lock l(m);
    return cv.wait_for(l, std::chrono::seconds(20), [&] { return runsEnded >= n; });
  }
};
}  // namespace

TEST(Session, StartTakesAnEditUnderTheSameLockAndTellsTheLastPass) {
  Session s(sourceDir() + "/nets/gray-threshold.inet");
  PassLog log;
  s.addListener(&log);
  ASSERT_EQ(s.start(Passes::count(3), [](Net& n) {
    n.setParamText("threshold.value", "97");
    return std::string("threshold.value = 97");
  }), "");
  ASSERT_TRUE(log.waitForRunsEnded(1));
  {
    std::lock_guard l(log.m);
    EXPECT_EQ(log.last, (std::vector<bool>{false, false, true}));
  }
  cv::Mat gray, want;
  cv::cvtColor(cv::imread(kData + "/fruits.jpg"), gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, want, 97, 255, cv::THRESH_BINARY);
  EXPECT_EQ(cv::norm(s.output("threshold.image").get<cv::Mat>(), want, cv::NORM_INF), 0);

  // An edit that throws refuses the run with its message.
  const std::string why = s.start(Passes::once(), [](Net& n) -> std::string {
    n.setParamText("threshold.value", "300");
    return "never";
  });
  EXPECT_TRUE(why.find("threshold.value") != std::string::npos) << why;
  EXPECT_FALSE(s.isRunning());

  // While a run goes on, another start is refused and its edit is not made.
  ASSERT_EQ(s.start(Passes::untilCancelled()), "");
  bool edited = false;
  EXPECT_EQ(s.start(Passes::once(), [&](Net&) {
    edited = true;
    return std::string();
  }), "the net is already running");
  EXPECT_FALSE(edited);
  s.stop();
  EXPECT_FALSE(s.isRunning());
  // Run after run on the same runner, each started the moment the last one ended.
  for (int i = 0; i < 10; ++i) {
    int ended = 0;
    {
      std::lock_guard l(log.m);
      ended = log.runsEnded;
    }
    ASSERT_EQ(s.start(Passes::once()), "") << i;
    ASSERT_TRUE(log.waitForRunsEnded(ended + 1)) << i;
  }
  s.removeListener(&log);
}
