// A representative dozen blocks on a 1080p image: each through the engine against the same
// OpenCV call, interleaved in one run (target: at most 1.05x).

#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto.hpp>
#include <opencv2/ximgproc.hpp>
#include <opencv2/img_hash.hpp>

#include "Compare.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

struct Case {
  const char* name;
  const char* type;
  std::vector<std::pair<const char*, const char*>> params;
  bool gray;    // feed the gray image instead of the colour one
  bool second;  // the block has a second image input 'b' (fed with a blurred copy)
  std::function<cv::Mat(const cv::Mat& in, const cv::Mat& other)> baseline;
  bool small = false;  // a call that takes seconds at 1080p: on the image at 640 x 360
};

const cv::Mat& colour1080p() {
  static cv::Mat img = [] {
    cv::Mat src = cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg"), big;
    cv::resize(src, big, cv::Size(1920, 1080), 0, 0, cv::INTER_CUBIC);
    return big;
  }();
  return img;
}

const cv::Mat& gray1080p() {
  static cv::Mat g = [] {
    cv::Mat out;
    cv::cvtColor(colour1080p(), out, cv::COLOR_BGR2GRAY);
    return out;
  }();
  return g;
}

// The 1080p images at a third of their size.
const cv::Mat& smallOf(const cv::Mat& big) {
  static cv::Mat colour, gray;
  cv::Mat& out = big.channels() == 1 ? gray : colour;
  if (out.empty()) cv::resize(big, out, cv::Size(640, 360), 0, 0, cv::INTER_AREA);
  return out;
}

void runCase(benchmark::State& state, const Case& c) {
  if (!BlockRegistry::global().find(c.type)) {
    state.SkipWithError((std::string(c.type) + " is not loaded").c_str());
    return;
  }
  const cv::Mat& full = c.gray ? gray1080p() : colour1080p();
  const cv::Mat& in = c.small ? smallOf(full) : full;
  cv::Mat other;
  cv::GaussianBlur(in, other, cv::Size(9, 9), 0);
  auto net = std::make_unique<Net>();
  int a = net->addBlock("Net/Input", "a");
  net->block(a)->setParam("name", std::string("a"));
  int b = net->addBlock(c.type, "block");
  for (auto [k, v] : c.params) net->block(b)->setParamText(k, v);
  const std::string firstIn = net->block(b)->inputs().front().name;
  net->connect({a, "out", b, firstIn});
  if (c.second) {
    int s = net->addBlock("Net/Input", "b");
    net->block(s)->setParam("name", std::string("b"));
    net->connect({s, "out", b, net->block(b)->inputs()[1].name});
  }
  RunOptions o;
  o.incremental = false;
  Session session(std::move(net), o);
  session.setInput("a", Value::make<cv::Mat>(type::Image, in));
  if (c.second) session.setInput("b", Value::make<cv::Mat>(type::Image, other));
  RunResult r = session.run();
  if (r.status != RunStatus::Done) {
    state.SkipWithError((std::string(c.type) + " failed: " + (r.failures.empty() ? "invalid" : r.failures[0].text)).c_str());
    return;
  }
  // The block must compute what OpenCV computes, or the timing means nothing.
  const cv::Mat& got = session.output("block." + session.net().blockByName("block")->outputs().front().name).get<cv::Mat>();
  if (cv::norm(got, c.baseline(in, other), cv::NORM_INF) != 0) {
    state.SkipWithError((std::string(c.type) + " differs from the OpenCV call").c_str());
    return;
  }
  // The hand-written loop keeps its result until the next frame, as the block keeps its output,
  // so that both leave the allocator in the same state.
  cv::Mat kept;
  bench::compare(
      state, [&] { session.run(); },
      [&] {
        kept.release();
        kept = c.baseline(in, other);
        benchmark::DoNotOptimize(kept.data);
      });
}

const std::vector<Case>& cases() {
  static const std::vector<Case> list = {
      {"ConvertColor", "Color/ConvertColor", {{"conversion", "bgr2gray"}}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::cvtColor(in, o, cv::COLOR_BGR2GRAY); return o; }},
      {"GaussianBlur", "Filter/GaussianBlur", {{"ksize", "5"}}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::GaussianBlur(in, o, cv::Size(5, 5), 0); return o; }},
      {"MedianBlur", "Filter/MedianBlur", {{"ksize", "5"}}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::medianBlur(in, o, 5); return o; }},
      {"BoxFilter", "Filter/BoxFilter", {{"ksize_x", "5"}, {"ksize_y", "5"}}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::boxFilter(in, o, -1, cv::Size(5, 5)); return o; }},
      {"Threshold", "Segmentation/Threshold", {{"value", "97"}}, true, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::threshold(in, o, 97, 255, cv::THRESH_BINARY); return o; }},
      {"Canny", "Edges/Canny", {{"threshold1", "100"}, {"threshold2", "200"}}, true, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::Canny(in, o, 100, 200); return o; }},
      {"Erode", "Morphology/Erode", {{"ksize", "3"}}, true, false,
       [](const cv::Mat& in, const cv::Mat&) {
         cv::Mat o;
         cv::erode(in, o, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
         return o;
       }},
      {"Open", "Morphology/Open", {{"ksize", "5"}}, true, false,
       [](const cv::Mat& in, const cv::Mat&) {
         cv::Mat o;
         cv::morphologyEx(in, o, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
         return o;
       }},
      {"Resize", "Geometry/Resize", {{"mode", "scale"}, {"fx", "0.5"}, {"fy", "0.5"}}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::resize(in, o, cv::Size(), 0.5, 0.5, cv::INTER_LINEAR); return o; }},
      {"EqualizeHist", "Color/EqualizeHist", {}, true, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::equalizeHist(in, o); return o; }},
      {"CLAHE", "Color/CLAHE", {{"clip", "2"}}, true, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::createCLAHE(2.0, cv::Size(8, 8))->apply(in, o); return o; }},
      {"AbsDiff", "Arithmetic/AbsDiff", {}, false, true,
       [](const cv::Mat& in, const cv::Mat& other) { cv::Mat o; cv::absdiff(in, other, o); return o; }},
      // The photo plug-in (OpenCV's photo and xphoto modules), with the blocks' defaults.
      {"WhiteBalance", "Photo/WhiteBalance", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) {
         cv::Mat o;
         auto wb = cv::xphoto::createGrayworldWB();
         wb->setSaturationThreshold(0.9f);
         wb->balanceWhite(in, o);
         return o;
       }},
      {"EdgePreservingFilter", "Photo/EdgePreservingFilter", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::edgePreservingFilter(in, o, cv::RECURS_FILTER, 60, 0.4f); return o; },
       true},
      {"Stylization", "Photo/Stylization", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::stylization(in, o, 60, 0.45f); return o; }, true},
      {"Denoise", "Photo/Denoise", {}, true, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::fastNlMeansDenoising(in, o, 3, 7, 21); return o; }, true},
      {"OilPainting", "Photo/OilPainting", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::xphoto::oilPainting(in, o, 10, 1); return o; }, true},
      // The ximgproc plug-in (edge-aware filters, local thresholds), with the blocks' defaults.
      {"GuidedFilter", "Filter/GuidedFilter", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::ximgproc::guidedFilter(in, in, o, 8, 100); return o; }, true},
      {"DomainTransform", "Filter/DomainTransform", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::ximgproc::dtFilter(in, in, o, 10, 25, cv::ximgproc::DTF_NC, 3); return o; },
       true},
      {"RollingGuidance", "Filter/RollingGuidance", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::ximgproc::rollingGuidanceFilter(in, o, -1, 25, 3, 4); return o; },
       true},
      {"FastGlobalSmoother", "Filter/FastGlobalSmoother", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) {
         cv::Mat o;
         cv::ximgproc::fastGlobalSmootherFilter(in, in, o, 100, 5, 0.25, 3);
         return o;
       },
       true},
      {"JointBilateral", "Filter/JointBilateral", {}, false, true,
       [](const cv::Mat& in, const cv::Mat& other) { cv::Mat o; cv::ximgproc::jointBilateralFilter(other, in, o, -1, 25, 5); return o; },
       true},
      {"NiblackThreshold", "Segmentation/NiblackThreshold", {}, true, false,
       [](const cv::Mat& in, const cv::Mat&) {
         cv::Mat o;
         cv::ximgproc::niBlackThreshold(in, o, 255, cv::THRESH_BINARY, 31, 0.2, cv::ximgproc::BINARIZATION_SAUVOLA, 128);
         return o;
       }},
      // The analysis plug-in: a perceptual hash of the 1080p photo.
      {"PHash", "Hash/PHash", {}, false, false,
       [](const cv::Mat& in, const cv::Mat&) { cv::Mat o; cv::img_hash::PHash::create()->compute(in, o); return o; }},
  };
  return list;
}

}  // namespace

void registerBlockBenchmarks() {
  for (const Case& c : cases())
    benchmark::RegisterBenchmark((std::string("BM_Block/") + c.name).c_str(), [&c](benchmark::State& s) { runCase(s, c); })
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
}
