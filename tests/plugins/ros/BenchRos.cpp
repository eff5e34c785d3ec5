// The cost of ROS hops, in network and process namespaces of the benchmark's own with a master
// of its own (RosNamespace.h):
//  - BM_RosHop/vga, /1080p: a frame published to the Table 4 net running as a node in another
//    process (inet-ros nets/ros/threshold-node.inet) until its mask is back here (two hops on
//    loopback and the net), against the same net run in this process (a Session);
//    "hop_ms" is half the difference: what one hop adds to a frame.
//  - BM_InProcessHop/vga, /1080p: two nets in this process joined by a topic (what nodes sharing
//    a process do): the first publishes the frame, the second subscribes and runs gray and
//    threshold, against one net with the same blocks. The pixels are not copied (Convert.h,
//    ImageValue), and the message is taken on the subscriber's thread (RosNode.cpp).
//  - BM_NodeletHop/vga, /1080p: the Table 4 net as a nodelet (imagenets/NetNodelet) loaded into
//    this process, as a nodelet manager loads it: a frame published here, its mask taken here
//    (two hops between threads of one process), against the same net in a Session; "hop_us"
//    is half the difference, "one_hop_ratio" what one hop adds to the net (a nodelet fed by
//    another).
//  - BM_TwoNodeChain: 100 frames of a video through a camera node and the Table 4 node into
//    this process, against the same frames decoded and thresholded by a net in this process:
//    "frames_per_s" of the chain and of the one process.

#include <benchmark/benchmark.h>


#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include "BenchNodelet.h"
#include "ChildProcess.h"
#include "Compare.h"
#include "MessageValues.h"
#include "RosNamespace.h"
#include "RosNode.h"
#include "logicnet/Net.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Session.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace std::chrono_literals;

namespace {

const std::string kNets = std::string(INET_SOURCE_DIR) + "/nets/ros/";

cv::Mat photo(cv::Size size) {
  cv::Mat p = cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg", cv::IMREAD_COLOR), out;
  if (p.empty()) return {};
  cv::resize(p, out, size);
  return out;
}

/// The Table 4 net as a node of its own, and this process's ends of its topics.
struct RemoteNet {
  std::unique_ptr<test::ChildProcess> node;
  std::unique_ptr<ros1::Publication> images;
  std::unique_ptr<ros1::Subscription> masks;

  RemoteNet(const std::string& in, const std::string& out) {
    masks = std::make_unique<ros1::Subscription>(out, ros1::Kind::Image, 10, ros1::Subscription::Policy::Queue);
    node = std::make_unique<test::ChildProcess>(
        INET_ROS, std::vector<std::string>{kNets + "threshold-node.inet", "image:=" + in, "mask:=" + out,
                                            "--wait-subscribers", "1"});
    images = std::make_unique<ros1::Publication>(in, ros1::Kind::Image, false, 10);
    images->waitForSubscribers(1, 30, nullptr);
  }
  ~RemoteNet() {
    node->signal(SIGINT);
    node->wait(10s);
  }
  cv::Mat roundTrip(const cv::Mat& frame, std::uint64_t seq) {
    ros1::Message m;
    m.kind = ros1::Kind::Image;
    m.image = frame;
    m.stamp = ros1::StampInfo{true, static_cast<std::int64_t>(seq + 1), seq};
    images->publish(m);
    ros1::Message back;
    if (!masks->take(back, 30, nullptr)) return {};
    return back.image;
  }
};

void BM_RosHop(benchmark::State& state, cv::Size size, const char* topic) {
  const cv::Mat frame = photo(size);
  if (frame.empty()) return state.SkipWithError("the OpenCV sample data (opencv-doc) is missing");
  RemoteNet remote(std::string("/") + topic + "/image", std::string("/") + topic + "/mask");
  Session local(kNets + "threshold-node.inet");
  // (The first frames open the connections: not timed.)
  if (remote.roundTrip(frame, 0).empty()) return state.SkipWithError("the node sent no mask back");
  std::uint64_t seq = 1;
  cv::Mat a, b;
  bench::compare(
      state, [&] { a = remote.roundTrip(frame, seq++); },
      [&] {
        Value v = Value::make<cv::Mat>(type::Image, frame);
        v.setStamp(Stamp{static_cast<std::int64_t>(seq), seq});
        local.setInput("image", v);
        local.run();
        b = local.output("mask.out").get<cv::Mat>();
      });
  if (a.empty() || cv::norm(a, b, cv::NORM_INF) != 0) state.SkipWithError("the node's mask differs from the net's");
  state.counters["hop_ms"] = (state.counters["framework_median_us"] - state.counters["baseline_median_us"]) / 2 / 1000;
}
BENCHMARK_CAPTURE(BM_RosHop, vga, cv::Size(640, 480), "vga")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RosHop, 1080p, cv::Size(1920, 1080), "hd")->UseManualTime()->Unit(benchmark::kMillisecond);

std::unique_ptr<Net> table4(bool fromTopic, const std::string& topic) {
  auto net = std::make_unique<Net>();
  int src = 0;
  if (fromTopic) {
    src = net->addBlock("Ros/Subscribe", "image");
    net->block(src)->setParam("topic", topic);
    net->block(src)->setParam("messages", std::string("every"));
  } else {
    src = net->addBlock("Net/Input", "image");
    net->block(src)->setParam("name", std::string("image"));
    net->block(src)->setParam("type", std::string("image"));
  }
  const int gray = net->addBlock("Color/ConvertColor", "gray");
  net->block(gray)->setParam("conversion", std::string("bgr2gray"));
  const int threshold = net->addBlock("Segmentation/Threshold", "threshold");
  net->connect({src, fromTopic ? "value" : "out", gray, "image"});
  net->connect({gray, "image", threshold, "image"});
  return net;
}

void BM_InProcessHop(benchmark::State& state, cv::Size size, const char* name) {
  const cv::Mat frame = photo(size);
  if (frame.empty()) return state.SkipWithError("the OpenCV sample data (opencv-doc) is missing");
  auto camera = std::make_unique<Net>();
  const int in = camera->addBlock("Net/Input", "frame");
  camera->block(in)->setParam("name", std::string("frame"));
  camera->block(in)->setParam("type", std::string("image"));
  const int pub = camera->addBlock("Ros/Publish", "publish");
  const std::string topic = std::string("/inprocess/") + name;
  camera->block(pub)->setParam("topic", topic);
  camera->connect({in, "out", pub, "value"});
  Session publisher(std::move(camera));
  Session subscriber(table4(true, topic));
  Session local(table4(false, ""));
  std::uint64_t seq = 0;
  auto feed = [&](Session& s, const char* input) {
    Value v = Value::make<cv::Mat>(type::Image, frame);
    v.setStamp(Stamp{static_cast<std::int64_t>(++seq), seq});
    s.setInput(input, v);
  };
  // The subscriber's first pass subscribes; the publisher's first message waits for it.
  std::thread first([&] { subscriber.run(); });
  std::this_thread::sleep_for(200ms);
  for (int i = 0; i < 50 && ros1::Node::ok(); ++i) {
    feed(publisher, "frame");
    publisher.run();
    std::this_thread::sleep_for(20ms);
    if (!subscriber.output("threshold.image").empty()) break;
  }
  first.join();
  cv::Mat a, b;
  double pubS = 0, subS = 0;
  int hops = 0;
  bench::compare(
      state,
      [&] {
        auto t0 = std::chrono::steady_clock::now();
        feed(publisher, "frame");
        publisher.run();
        auto t1 = std::chrono::steady_clock::now();
        subscriber.run();
        auto t2 = std::chrono::steady_clock::now();
        pubS += std::chrono::duration<double>(t1 - t0).count();
        subS += std::chrono::duration<double>(t2 - t1).count();
        ++hops;
        a = subscriber.output("threshold.image").get<cv::Mat>();
      },
      [&] {
        feed(local, "image");
        local.run();
        b = local.output("threshold.image").get<cv::Mat>();
      });
  if (a.empty() || cv::norm(a, b, cv::NORM_INF) != 0) state.SkipWithError("the two nets' mask differs from the one net's");
  state.counters["publish_us"] = pubS / hops * 1e6;
  state.counters["subscribe_us"] = subS / hops * 1e6;
}
BENCHMARK_CAPTURE(BM_InProcessHop, vga, cv::Size(640, 480), "vga")->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_InProcessHop, 1080p, cv::Size(1920, 1080), "hd")->UseManualTime()->Unit(benchmark::kMicrosecond);

std::unique_ptr<bench::InProcessNodelets> gNodelets;  ///< (made and ended by main)

void BM_NodeletHop(benchmark::State& state, cv::Size size, const char* name) {
  const cv::Mat frame = photo(size);
  if (frame.empty()) return state.SkipWithError("the OpenCV sample data (opencv-doc) is missing");
  // Loaded once (the benchmark runs this function more than once), unloaded by main() before
  // the node ends, as a manager's nodelets are.
  bench::InProcessNodelets& nodelets = *gNodelets;
  static std::set<std::string> loaded;
  const std::string in = std::string("/nodelet/") + name + "/image", out = std::string("/nodelet/") + name + "/mask";
  ros1::Subscription masks(out, ros1::Kind::Image, 10, ros1::Subscription::Policy::Queue);
  if (loaded.insert(name).second &&
      !nodelets.load(std::string("table4_") + name, "imagenets/NetNodelet", {{"net", kNets + "threshold-node.inet"}},
                     {{"/image", in}, {"/mask", out}}))
    return state.SkipWithError("the nodelet imagenets/NetNodelet cannot be loaded (ROS_PACKAGE_PATH?)");
  ros1::Publication images(in, ros1::Kind::Image, false, 10);
  if (!images.waitForSubscribers(1, 30, nullptr)) return state.SkipWithError("the nodelet did not subscribe");
  std::uint64_t seq = 0;
  auto roundTrip = [&]() -> cv::Mat {
    ros1::Message m;
    m.kind = ros1::Kind::Image;
    m.image = frame;
    ++seq;
    m.stamp = ros1::StampInfo{true, static_cast<std::int64_t>(seq), seq};
    images.publish(m);
    ros1::Message back;
    return masks.take(back, 30, nullptr) ? back.image : cv::Mat();
  };
  if (roundTrip().empty()) return state.SkipWithError("the nodelet sent no mask");
  Session local(kNets + "threshold-node.inet");
  cv::Mat a, b;
  bench::compare(
      state, [&] { a = roundTrip(); },
      [&] {
        Value v = Value::make<cv::Mat>(type::Image, frame);
        v.setStamp(Stamp{static_cast<std::int64_t>(++seq), seq});
        local.setInput("image", v);
        local.run();
        b = local.output("mask.out").get<cv::Mat>();
      });
  if (a.empty() || cv::norm(a, b, cv::NORM_INF) != 0) state.SkipWithError("the nodelet's mask differs from the net's");
  const double hop = (state.counters["framework_median_us"] - state.counters["baseline_median_us"]) / 2;
  state.counters["hop_us"] = hop;
  // What one hop adds to the net: a nodelet fed by another.
  state.counters["one_hop_ratio"] = (state.counters["baseline_median_us"] + hop) / state.counters["baseline_median_us"];
}
BENCHMARK_CAPTURE(BM_NodeletHop, vga, cv::Size(640, 480), "vga")->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NodeletHop, 1080p, cv::Size(1920, 1080), "hd")->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_TwoNodeChain(benchmark::State& state) {
  constexpr int kFrames = 100;
  double chainS = 0, localS = 0;
  int runs = 0;
  for (auto _ : state) {
    const std::string t = "/chain" + std::to_string(runs);
    ros1::Subscription masks(t + "/mask", ros1::Kind::Image, 1000, ros1::Subscription::Policy::Queue);
    // (Queues for every frame: the camera runs ahead of the consumer, and ROS drops what a
    // full queue cannot take.)
    test::ChildProcess consumer(INET_ROS, {kNets + "threshold-node.inet", "image:=" + t + "/image", "mask:=" + t + "/mask",
                                           "--wait-subscribers", "1", "--queue", "1000"});
    test::ChildProcess camera(INET_ROS, {kNets + "camera-node.inet", "image:=" + t + "/image", "--frames",
                                         std::to_string(kFrames), "--wait-subscribers", "1", "--queue", "1000"});
    ros1::Message m;
    if (!masks.take(m, 60, nullptr)) return state.SkipWithError("no mask from the chain");
    const auto t0 = std::chrono::steady_clock::now();  // from the first mask to the last
    for (int k = 1; k < kFrames; ++k)
      if (!masks.take(m, 30, nullptr)) return state.SkipWithError("the chain lost a frame");
    const double chain = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    camera.wait(10s);
    consumer.signal(SIGINT);
    consumer.wait(10s);
    // The same frames through the same blocks in this process.
    Session video(std::string(INET_SOURCE_DIR) + "/nets/ros/camera-node.inet");
    Session threshold(kNets + "threshold-node.inet");
    struct Feed : PassObserver {
      Session& video;
      Session& threshold;
      Feed(Session& v, Session& t) : video(v), threshold(t) {}
      bool afterPass(std::uint64_t, const RunResult&) override {
        threshold.setInput("image", video.output("image.out"));
        threshold.run();
        return true;
      }
    } feed(video, threshold);
    const auto t1 = std::chrono::steady_clock::now();
    video.run(Passes::count(kFrames), &feed);
    const double local = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() *
                         (kFrames - 1) / kFrames;
    chainS += chain;
    localS += local;
    ++runs;
    state.SetIterationTime(chain);
  }
  state.counters["chain_frames_per_s"] = (kFrames - 1) * runs / chainS;
  state.counters["local_frames_per_s"] = (kFrames - 1) * runs / localS;
  state.counters["ratio_median"] = chainS / localS;
  state.counters["framework_median_us"] = chainS / runs / (kFrames - 1) * 1e6;
  state.counters["baseline_median_us"] = localS / runs / (kFrames - 1) * 1e6;
}
BENCHMARK(BM_TwoNodeChain)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  std::string home;
  const std::string why = test::enterRosNamespaces(home);
  if (!why.empty()) {
    std::cerr << "inet_ros_bench: " << why << "\n";
    return 1;
  }
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  setenv("ROS_PACKAGE_PATH", (std::string(INET_BINARY_DIR) + "/share").c_str(), 1);  // (the nodelet)
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  PluginManager::loadGlobalOnce();
  benchmark::Initialize(&argc, argv);
  int rc = 0;
  {
    auto master = test::startRosMaster();
    try {
      if (!master) throw std::runtime_error("rosmaster (package ros-core) did not start and answer within 20 s");
      ros1::Node::ensure(10);
      gNodelets = std::make_unique<bench::InProcessNodelets>();
      benchmark::RunSpecifiedBenchmarks();
      gNodelets.reset();
    } catch (const std::exception& e) {
      std::cerr << "inet_ros_bench: " << e.what() << "\n";
      rc = 1;
    }
    ros1::Node::shutdown();
    if (master) {
      master->signal(SIGINT);
      master->wait(10s);
    }
  }
  benchmark::Shutdown();
  std::system(("rm -rf '" + home + "'").c_str());
  return rc;
}
