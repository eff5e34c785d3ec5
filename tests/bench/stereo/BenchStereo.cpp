// The stereo point-cloud net of the paper's Fig. 3 at VGA (the Aloe pair resized to 640x480)
// against the same steps written by hand with OpenCV, interleaved in one run (target: <= 1.03x).
//  - StereoNet/files: nets/stereo-pointcloud.inet itself: imread both, gray, StereoBM, cloud sub-net.
//  - StereoNet/memory: the same blocks fed from memory through Net/Input (no JPEG decoding).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "Compare.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Memory.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";
// VGA halves the disparities of the 1282-pixel-wide pair: search 16..111 px; f halves too.
constexpr int kMinDisparity = 16, kNumDisparities = 96, kBlockSize = 21, kSpeckleWindow = 100, kSpeckleRange = 2;
constexpr double kFocal = 1870, kBaseline = 0.16;

struct Vga {
  cv::Mat left, right;
  std::string leftPath, rightPath;
};

const Vga& vga() {
  static Vga v = [] {
    Vga x;
    cv::resize(cv::imread(kData + "aloeL.jpg"), x.left, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
    cv::resize(cv::imread(kData + "aloeR.jpg"), x.right, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
    auto dir = std::filesystem::temp_directory_path() / ("inet-bench-stereo-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    x.leftPath = (dir / "aloeL-vga.jpg").string();
    x.rightPath = (dir / "aloeR-vga.jpg").string();
    cv::imwrite(x.leftPath, x.left, {cv::IMWRITE_JPEG_QUALITY, 95});
    cv::imwrite(x.rightPath, x.right, {cv::IMWRITE_JPEG_QUALITY, 95});
    return x;
  }();
  return v;
}

/// The hand-written pipeline: what the net computes, in plain OpenCV calls.
struct Baseline {
  cv::Ptr<cv::StereoBM> bm;
  cv::Mat grayL, grayR, raw, disp, xyz;
  PointCloud cloud;

  Baseline() {
    bm = cv::StereoBM::create(kNumDisparities, kBlockSize);
    bm->setMinDisparity(kMinDisparity);
    bm->setSpeckleWindowSize(kSpeckleWindow);
    bm->setSpeckleRange(kSpeckleRange * 16);
  }
  void run(const cv::Mat& left, const cv::Mat& right) {
    grayL.release();
    grayR.release();
    raw.release();
    disp.release();
    xyz.release();
    cv::cvtColor(left, grayL, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right, grayR, cv::COLOR_BGR2GRAY);
    bm->compute(grayL, grayR, raw);
    disp.create(raw.size(), CV_32FC1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < raw.rows; ++y) {
      const short* s = raw.ptr<short>(y);
      float* d = disp.ptr<float>(y);
      for (int x = 0; x < raw.cols; ++x) d[x] = s[x] < kMinDisparity * 16 ? nan : s[x] / 16.0f;
    }
    const double cx = (left.cols - 1) / 2.0, cy = (left.rows - 1) / 2.0;
    cv::Matx44d Q(1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, kFocal, 0, 0, 1 / kBaseline, 0);
    cv::reprojectImageTo3D(disp, xyz, Q, false, CV_32F);
    std::size_t n = 0;
    for (int y = 0; y < disp.rows; ++y) {
      const float* d = disp.ptr<float>(y);
      const cv::Vec3f* p = xyz.ptr<cv::Vec3f>(y);
      for (int x = 0; x < disp.cols; ++x) n += !std::isnan(d[x]) && p[x][2] > 0 && std::isfinite(p[x][2]);
    }
    PointCloud c;
    c.resize(n);
    std::size_t i = 0;
    for (int y = 0; y < disp.rows; ++y) {
      const float* d = disp.ptr<float>(y);
      const cv::Vec3f* p = xyz.ptr<cv::Vec3f>(y);
      const cv::Vec3b* col = left.ptr<cv::Vec3b>(y);
      for (int x = 0; x < disp.cols; ++x) {
        if (std::isnan(d[x]) || !(p[x][2] > 0) || !std::isfinite(p[x][2])) continue;
        pcl::PointXYZRGB& pt = c[i++];
        pt.x = p[x][0];
        pt.y = p[x][1];
        pt.z = p[x][2];
        pt.b = col[x][0];
        pt.g = col[x][1];
        pt.r = col[x][2];
      }
    }
    c.width = static_cast<std::uint32_t>(c.size());
    c.height = 1;
    cloud = std::move(c);
  }
};

void configure(Net& net) {
  Block* bm = net.blockByName("disparity");
  bm->setParam("minDisparity", std::int64_t{kMinDisparity});
  bm->setParam("numDisparities", std::int64_t{kNumDisparities});
  net.blockByName("cloud")->setParam("focalLength", kFocal);
}

bool sameCloud(const PointCloud& a, const PointCloud& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z || a[i].rgba != b[i].rgba) return false;
  return true;
}

void StereoNetFiles(benchmark::State& state) {
  const Vga& v = vga();
  auto net = loadNet(std::string(INET_SOURCE_DIR) + "/nets/stereo-pointcloud.inet");
  net->blockByName("left")->setParam("path", v.leftPath);
  net->blockByName("right")->setParam("path", v.rightPath);
  configure(*net);
  RunOptions o;
  o.incremental = false;  // every pass recomputes everything, files included, as the baseline does
  Session s(std::move(net), o);
  RunResult r = s.run();
  if (r.status != RunStatus::Done) {
    state.SkipWithError(("the net failed: " + (r.failures.empty() ? std::string("invalid") : r.failures[0].text)).c_str());
    return;
  }
  Baseline b;
  auto baseline = [&] { b.run(cv::imread(v.leftPath), cv::imread(v.rightPath)); };
  baseline();
  if (!sameCloud(s.output("cloud.cloud").get<PointCloud>(), b.cloud)) {
    state.SkipWithError("the net's cloud differs from the hand-written one");
    return;
  }
  bench::compare(state, [&] { s.run(); }, baseline);
  state.counters["points"] = static_cast<double>(b.cloud.size());
}

void StereoNetMemory(benchmark::State& state) {
  const Vga& v = vga();
  // The net's processing blocks, with Net/Input in place of the two loaders.
  auto net = std::make_unique<Net>();
  int inL = net->addBlock("Net/Input", "inL"), inR = net->addBlock("Net/Input", "inR");
  net->block(inL)->setParam("name", std::string("left"));
  net->block(inR)->setParam("name", std::string("right"));
  int gl = net->addBlock("Color/ConvertColor", "grayL"), gr = net->addBlock("Color/ConvertColor", "grayR");
  int bm = net->addBlock("Stereo/BlockMatching", "disparity");
  int cl = net->addBlock("Net/SubNet", "cloud");
  net->block(cl)->setBaseDir(std::string(INET_SOURCE_DIR) + "/nets");
  net->block(cl)->setParam("net", std::string("subnets/color-to-3d.inet"));
  net->block(bm)->setParam("blockSize", std::int64_t{kBlockSize});
  net->block(bm)->setParam("speckleWindowSize", std::int64_t{kSpeckleWindow});
  net->block(bm)->setParam("speckleRange", std::int64_t{kSpeckleRange});
  net->block(cl)->setParam("baseline", kBaseline);
  configure(*net);
  std::string why;
  for (Link l : {Link{inL, "out", gl, "image"}, Link{inR, "out", gr, "image"}, Link{gl, "image", bm, "left"},
                 Link{gr, "image", bm, "right"}, Link{bm, "disparity", cl, "disparity"}, Link{inL, "out", cl, "color"}})
    if (!(why = net->connect(l)).empty()) {
      state.SkipWithError(("cannot link: " + why).c_str());
      return;
    }
  RunOptions o;
  o.incremental = false;
  Session s(std::move(net), o);
  s.setInput("left", Value::make<cv::Mat>(type::Image, v.left));
  s.setInput("right", Value::make<cv::Mat>(type::Image, v.right));
  RunResult r = s.run();
  if (r.status != RunStatus::Done) {
    state.SkipWithError(("the net failed: " + (r.failures.empty() ? std::string("invalid") : r.failures[0].text)).c_str());
    return;
  }
  Baseline b;
  b.run(v.left, v.right);
  if (!sameCloud(s.output("cloud.cloud").get<PointCloud>(), b.cloud)) {
    state.SkipWithError("the net's cloud differs from the hand-written one");
    return;
  }
  bench::compare(state, [&] { s.run(); }, [&] { b.run(v.left, v.right); });
  state.counters["points"] = static_cast<double>(b.cloud.size());
}

}  // namespace

BENCHMARK(StereoNetFiles)->Name("StereoNet/files")->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(StereoNetMemory)->Name("StereoNet/memory")->UseManualTime()->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  // As inet-run and the Designer do (both sides of every comparison run in this process);
  // --default-malloc keeps glibc's defaults, to see what they cost.
  bool defaultMalloc = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--default-malloc") {
      defaultMalloc = true;
      for (int k = i; k + 1 < argc; ++k) argv[k] = argv[k + 1];
      --argc;
      break;
    }
  if (!defaultMalloc) inet::keepFreedMemory();
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  std::cout << "allocator: " << (defaultMalloc ? "glibc defaults" : "keepFreedMemory()") << "\n";
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::PluginManager::loadGlobalOnce();
  if (!inet::BlockRegistry::global().find("Stereo/BlockMatching")) {
    std::cerr << "the stereo plug-in did not load\n";
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(std::filesystem::path(vga().leftPath).parent_path(), ec);
  return 0;
}
