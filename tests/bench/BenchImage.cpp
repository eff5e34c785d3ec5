// Image work: the framework must run as fast as the same OpenCV calls written by hand.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include "Compare.h"
#include "Scaling.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data";

cv::Mat image1080p() {
  cv::Mat src = cv::imread(kData + "/fruits.jpg"), big;
  cv::resize(src, big, cv::Size(1920, 1080), 0, 0, cv::INTER_CUBIC);
  return big;
}

std::string jpeg1080p() {
  static std::string path = [] {
    std::string p = (std::filesystem::temp_directory_path() / "inet-bench-1080p.jpg").string();
    cv::imwrite(p, image1080p(), {cv::IMWRITE_JPEG_QUALITY, 90});
    return p;
  }();
  return path;
}

// The Table 4 task on an image already in memory: gray, threshold.
void BM_Table4InMemory(benchmark::State& state) {
  cv::Mat img = image1080p();
  auto net = std::make_unique<Net>();
  int in = net->addBlock("Net/Input", "image");
  net->block(in)->setParam("name", std::string("image"));
  int gray = net->addBlock("Color/ConvertColor", "gray");
  int thr = net->addBlock("Segmentation/Threshold", "threshold");
  net->block(thr)->setParam("value", 97.0);
  net->connect({in, "out", gray, "image"});
  net->connect({gray, "image", thr, "image"});
  RunOptions o;
  o.incremental = false;
  Session s(std::move(net), o);
  s.setInput("image", Value::make<cv::Mat>(type::Image, img));
  bench::compare(
      state, [&] { s.run(); },
      [&] {
        cv::Mat g, t;
        cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
        cv::threshold(g, t, 97, 255, cv::THRESH_BINARY);
        benchmark::DoNotOptimize(t.data);
      });
}
BENCHMARK(BM_Table4InMemory)->UseManualTime()->Unit(benchmark::kMicrosecond);

// The Table 4 task from a 1080p JPEG on disk: imread, gray, threshold.
void BM_Table4FromDisk(benchmark::State& state) {
  std::string file = jpeg1080p();
  Net net;
  int load = net.addBlock("IO/LoadImage", "load");
  net.block(load)->setParam("path", file);
  int gray = net.addBlock("Color/ConvertColor", "gray");
  int thr = net.addBlock("Segmentation/Threshold", "threshold");
  net.block(thr)->setParam("value", 97.0);
  net.connect({load, "image", gray, "image"});
  net.connect({gray, "image", thr, "image"});
  RunOptions o;
  o.incremental = false;
  Executor ex(net, o);
  bench::compare(
      state, [&] { ex.run(); },
      [&] {
        cv::Mat g, t;
        cv::cvtColor(cv::imread(file, cv::IMREAD_COLOR), g, cv::COLOR_BGR2GRAY);
        cv::threshold(g, t, 97, 255, cv::THRESH_BINARY);
        benchmark::DoNotOptimize(t.data);
      });
}
BENCHMARK(BM_Table4FromDisk)->UseManualTime()->Unit(benchmark::kMillisecond);

// The Table 4 task on VGA frames from a GStreamer pipeline: from the frame the pipeline's sink
// holds to its thresholded image, through the net (IO/GStreamerSource pulling every frame, gray,
// threshold, the scheduler) and by hand (the same appsink pull, gray and threshold in a loop).
// Each pipeline's source runs ahead into a sink of four frames, so a frame is always waiting:
// the figure is the processing latency of a frame that has arrived.
struct HandPipeline {
  GstElement* pipeline = nullptr;
  GstAppSink* sink = nullptr;
  explicit HandPipeline(const std::string& description) {
    gst_init(nullptr, nullptr);
    pipeline = gst_parse_launch(description.c_str(), nullptr);
    if (!pipeline) return;
    sink = GST_APP_SINK(gst_bin_get_by_name(GST_BIN(pipeline), "hand_sink"));
    gst_element_set_state(pipeline, GST_STATE_PLAYING);
  }
  ~HandPipeline() {
    if (pipeline) gst_element_set_state(pipeline, GST_STATE_NULL);
    if (sink) gst_object_unref(sink);
    if (pipeline) gst_object_unref(pipeline);
  }
  // The next frame's capture time (ns, monotonic clock) and the thresholded image.
  std::int64_t process(cv::Mat& out) {
    GstSample* sample = gst_app_sink_try_pull_sample(sink, 5 * GST_SECOND);
    if (!sample) return 0;
    GstBuffer* b = gst_sample_get_buffer(sample);
    GstVideoInfo info;
    gst_video_info_from_caps(&info, gst_sample_get_caps(sample));
    GstMapInfo map;
    gst_buffer_map(b, &map, GST_MAP_READ);
    const auto captured = static_cast<std::int64_t>(gst_element_get_base_time(pipeline) + GST_BUFFER_PTS(b));
    cv::Mat frame = cv::Mat(GST_VIDEO_INFO_HEIGHT(&info), GST_VIDEO_INFO_WIDTH(&info), CV_8UC3, map.data,
                            static_cast<std::size_t>(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0)))
                        .clone();
    gst_buffer_unmap(b, &map);
    gst_sample_unref(sample);
    cv::Mat g;
    cv::cvtColor(frame, g, cv::COLOR_BGR2GRAY);
    cv::threshold(g, out, 97, 255, cv::THRESH_BINARY);
    return captured;
  }
};


void BM_GStreamerTable4Latency(benchmark::State& state) {
  // A uniform grey BGR frame costs the source almost nothing to make, so it never holds the sinks up.
  const std::string source =
      "videotestsrc pattern=solid-color foreground-color=0xff608040 ! video/x-raw,format=BGR,width=640,height=480,framerate=30/1";
  Net net;
  const int cam = net.addBlock("IO/GStreamerSource", "camera");
  net.block(cam)->setParamText("pipeline", source);
  net.block(cam)->setParamText("frames", "every");
  const int gray = net.addBlock("Color/ConvertColor", "gray");
  const int thr = net.addBlock("Segmentation/Threshold", "threshold");
  net.block(thr)->setParam("value", 97.0);
  net.connect({cam, "image", gray, "image"});
  net.connect({gray, "image", thr, "image"});
  RunOptions o;
  o.incremental = false;
  o.threads = static_cast<int>(state.range(0));
  Executor ex(net, o);
  HandPipeline hand(source + " ! videoconvert ! appsink name=hand_sink sync=false max-buffers=4 "
                             "caps=video/x-raw,format=BGR");
  if (!hand.sink || ex.run().status != RunStatus::Done) {
    state.SkipWithError("the GStreamer test pipeline cannot be played");
    return;
  }
  bench::compare(
      state, [&] { ex.run(); },
      [&] {
        cv::Mat t;
        hand.process(t);
        benchmark::DoNotOptimize(t.data);
      });
}
BENCHMARK(BM_GStreamerTable4Latency)->Arg(1)->Arg(2)->ArgName("threads")->UseManualTime()->Unit(benchmark::kMicrosecond);

// One 1080p image through 100 pass-through blocks: the pixel pointer never changes.
void BM_Passthrough100(benchmark::State& state) {
  Net net;
  int img = net.addBlock("Test/MakeImage", "img");
  int prev = img;
  for (int i = 0; i < 100; ++i) {
    int p = net.addBlock("Test/Pass");
    net.connect({prev, prev == img ? "image" : "out", p, "in"});
    prev = p;
  }
  Executor ex(net, {});
  ex.run();
  const uchar* pixels = net.block(img)->output("image").get<cv::Mat>().data;
  std::vector<cv::Mat> hand(100);
  cv::Mat source = net.block(img)->output("image").get<cv::Mat>();
  bench::compare(
      state,
      [&] {
        for (int id : net.blockIds())
          if (id != img) net.block(id)->markDirty();
        ex.run();
        if (net.block(prev)->output("out").get<cv::Mat>().data != pixels)
          state.SkipWithError("the pixels were copied");
      },
      [&] {
        hand[0] = source;
        for (std::size_t i = 1; i < hand.size(); ++i) hand[i] = hand[i - 1];
        benchmark::DoNotOptimize(hand.back().data);
      },
      100);
  state.counters["same_pointer"] = net.block(prev)->output("out").get<cv::Mat>().data == pixels ? 1 : 0;
}
BENCHMARK(BM_Passthrough100)->UseManualTime()->Unit(benchmark::kMicrosecond);

// A Net/Input "image" feeding two independent gray -> threshold -> blur (31 x 31) branches.
std::unique_ptr<Net> twoBranchNet() {
  auto net = std::make_unique<Net>();
  int in = net->addBlock("Net/Input", "image");
  net->block(in)->setParam("name", std::string("image"));
  for (int br = 0; br < 2; ++br) {
    int g = net->addBlock("Color/ConvertColor");
    int t = net->addBlock("Segmentation/Threshold");
    int b = net->addBlock("Filter/GaussianBlur");
    net->block(b)->setParam("ksize", std::int64_t{31});
    net->connect({in, "out", g, "image"});
    net->connect({g, "image", t, "image"});
    net->connect({t, "image", b, "image"});
  }
  return net;
}

// Two independent gray -> threshold -> blur branches: 2 threads against 1. With argument 0
// OpenCV runs each call on one thread, so the speed-up is the executor's own; with 1 OpenCV's
// parallel_for (oneTBB) runs inside the calls too and shares the same two cores.
void BM_TwoBranches(benchmark::State& state) {
  int cvThreads = cv::getNumThreads();
  if (state.range(0) == 0) cv::setNumThreads(1);
  cv::Mat img = image1080p();
  auto build = [&](int threads) {
    auto net = twoBranchNet();
    RunOptions o;
    o.incremental = false;
    o.threads = threads;
    auto s = std::make_unique<Session>(std::move(net), o);
    s->setInput("image", Value::make<cv::Mat>(type::Image, img));
    return s;
  };
  auto one = build(1), two = build(2);
  bench::compare(state, [&] { two->run(); }, [&] { one->run(); });
  state.counters["speedup_2_threads"] =
      state.counters["framework_us"] > 0 ? state.counters["baseline_us"] / state.counters["framework_us"] : 0;
  cv::setNumThreads(cvThreads);
}
BENCHMARK(BM_TwoBranches)->Arg(0)->Arg(1)->ArgName("opencv_threads")->UseManualTime()->Unit(benchmark::kMillisecond);

// The bound of BM_TwoBranches on this machine: the same two branches written by hand, both at
// once (tbb::parallel_invoke in an arena of two threads) against one after the other, OpenCV
// single-threaded. What the cores give two independent branches, hand-over included.
void BM_TwoBranchesByHand(benchmark::State& state) {
  int cvThreads = cv::getNumThreads();
  cv::setNumThreads(1);
  cv::Mat img = image1080p();
  struct Branch {
    cv::Mat gray, bin, blur;
    void run(const cv::Mat& in) {
      cv::cvtColor(in, gray, cv::COLOR_BGR2GRAY);
      cv::threshold(gray, bin, 128, 255, cv::THRESH_BINARY);
      cv::GaussianBlur(bin, blur, cv::Size(31, 31), 0);
    }
  } a, b;
  tbb::task_arena two(2);
  bench::compare(
      state, [&] { two.execute([&] { tbb::parallel_invoke([&] { a.run(img); }, [&] { b.run(img); }); }); },
      [&] {
        a.run(img);
        b.run(img);
      });
  state.counters["speedup_2_threads"] =
      state.counters["framework_us"] > 0 ? state.counters["baseline_us"] / state.counters["framework_us"] : 0;
  cv::setNumThreads(cvThreads);
}
BENCHMARK(BM_TwoBranchesByHand)->UseManualTime()->Unit(benchmark::kMillisecond);

// Scaling of BM_TwoBranches' net (a 1080p colour image in, two branches) on 1..N
// threads, OpenCV single-threaded so that the executor's threads are the only parallelism, with
// the bound its work and span allow (Scaling.h).
void BM_TwoBranchesScaling(benchmark::State& state) {
  int cvThreads = cv::getNumThreads();
  cv::setNumThreads(1);
  const cv::Mat img = image1080p();
  bench::scaling(
      state, twoBranchNet,
      [&](Session& s) { s.setInput("image", Value::make<cv::Mat>(type::Image, img)); });
  cv::setNumThreads(cvThreads);
}
BENCHMARK(BM_TwoBranchesScaling)->Apply(bench::threadCounts)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
