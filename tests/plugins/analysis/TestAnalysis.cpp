// The analysis blocks against the same calls to plain OpenCV (bgsegm, saliency and img_hash
// modules), their refusals of bad input, and the demo net nets/moving-people.inet.
//
// Every comparison is exact (NORM_INF == 0, equal bytes, equal doubles): the blocks make the
// very call the test makes, on the same input with the same parameters. Two cases need care:
// - GSOC and LSBP draw random sample updates from one cv::RNG member shared by the threads of
//   their parallel_for_, so two OpenCV instances fed the same frames disagree when OpenCV runs
//   on several threads (BackgroundGsocAndLsbpAreRandomOnSeveralThreads shows it). Their exact
//   comparisons run with cv::setNumThreads(1), where a fresh model is reproducible.
// - computeBinaryMap (saliency) runs a k-means from random centres drawn from cv::theRNG(); the
//   block seeds it with cv::RNG()'s state, and so does the test.
// The background models run on the first frames of vtest.avi at half size (384x288) to keep
// the binary well under a minute.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <opencv2/bgsegm.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/img_hash.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/saliency.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/VisionTypes.h"

using namespace inet;
using namespace inet::test;

namespace {

/// The first `n` frames of vtest.avi (768x576 BGR), read once.
const std::vector<cv::Mat>& vtestFull(std::size_t n) {
  static std::vector<cv::Mat> frames;
  if (frames.size() >= n) return frames;
  const std::string file = kData + "/vtest.avi";
  cv::VideoCapture cap(file, cv::CAP_FFMPEG);
  EXPECT_TRUE(cap.isOpened()) << "cannot open " << file;
  frames.clear();
  cv::Mat f;
  while (frames.size() < n && cap.read(f)) frames.push_back(f.clone());
  EXPECT_EQ(frames.size(), n);
  return frames;
}

/// The first 30 frames of vtest.avi at half size (384x288 BGR, INTER_AREA).
const std::vector<cv::Mat>& vtest() {
  static std::vector<cv::Mat> small;
  if (small.empty()) {
    const auto& full = vtestFull(30);
    for (std::size_t i = 0; i < 30 && i < full.size(); ++i) {
      cv::Mat s;
      cv::resize(full[i], s, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      small.push_back(s);
    }
  }
  return small;
}

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

/// An image of the OpenCV sample data; fails the test when it is missing.
cv::Mat sample(const std::string& name, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, flags);
  EXPECT_FALSE(m.empty()) << "missing test image " << kData << "/" << name;
  return m;
}

/// Same size, same type and every element equal.
::testing::AssertionResult sameMat(const cv::Mat& got, const cv::Mat& want) {
  if (got.size() != want.size()) return ::testing::AssertionFailure() << "size " << got.size() << " vs " << want.size();
  if (got.type() != want.type())
    return ::testing::AssertionFailure() << "type " << cv::typeToString(got.type()) << " vs "
                                         << cv::typeToString(want.type());
  if (got.empty()) return ::testing::AssertionSuccess();
  const double d = cv::norm(got, want, cv::NORM_INF);
  if (d != 0) return ::testing::AssertionFailure() << "largest difference " << d;
  return ::testing::AssertionSuccess();
}

/// Runs the harness and returns output `port` (failing the test on error).
cv::Mat runFor(Harness& h, const char* port) {
  EXPECT_TRUE(h.run()) << h.error();
  if (h.output(port).empty()) return {};
  return h.out<cv::Mat>(port);
}

/// Runs `h` expecting a refusal whose message contains `part`.
void expectRefusal(Harness& h, const std::string& part) {
  ASSERT_FALSE(h.run()) << "ran although it should refuse (" << part << ")";
  EXPECT_TRUE(contains(h.error(), part)) << h.error();
}

/// Feeds `frames` into the block of `h` pass by pass and into `model`, comparing every mask (and,
/// when `background` is set, the background image) exactly. Returns the last mask.
cv::Mat feedAndCompare(Harness& h, cv::BackgroundSubtractor& model, const std::vector<cv::Mat>& frames,
                       double rate, bool background, bool toGray = false, const char* what = "") {
  cv::Mat want;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    h.input("image", frames[i]);
    EXPECT_TRUE(h.run()) << h.error();
    model.apply(toGray ? gray(frames[i]) : frames[i], want, rate);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("mask"), want)) << what << " mask, frame " << i;
    if (background) {
      cv::Mat bg;
      model.getBackgroundImage(bg);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("background"), bg)) << what << " background, frame " << i;
    }
  }
  return want;
}

double share(const cv::Mat& mask) { return cv::countNonZero(mask) / static_cast<double>(mask.total()); }

/// Sets OpenCV's thread count for the scope and restores it after.
class OpenCvThreads {
 public:
  explicit OpenCvThreads(int n) : before_(cv::getNumThreads()) { cv::setNumThreads(n); }
  ~OpenCvThreads() { cv::setNumThreads(before_); }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;

 private:
  int before_;
};

}  // namespace

// --- Background models ------------------------------------------------------------------------

TEST(Analysis, BackgroundMogMatchesOpenCvAndRestartsOnReset) {
  const auto& frames = vtest();
  Harness h("Motion/BackgroundMOG");
  h.set("history", std::int64_t{50}).set("mixtures", std::int64_t{3}).set("background-ratio", 0.6);
  h.set("noise-sigma", 10.0);
  auto mog = cv::bgsegm::createBackgroundSubtractorMOG(50, 3, 0.6, 10);
  const cv::Mat last = feedAndCompare(h, *mog, frames, -1, false, false, "MOG");
  EXPECT_GT(share(last), 0.002) << "the people are foreground";
  EXPECT_LT(share(last), 0.3);
  EXPECT_LT(h.block().outputIndex("background"), 0) << "MOG gives no background image";

  // After a reset the block learns from scratch, like a new subtractor.
  h.block().reset();
  auto fresh = cv::bgsegm::createBackgroundSubtractorMOG(50, 3, 0.6, 10);
  feedAndCompare(h, *fresh, {frames.begin(), frames.begin() + 5}, -1, false, false, "MOG after reset");

  // A fixed learning rate is passed on each apply() and keeps the model; another parameter starts over.
  h.set("learning-rate", 0.05);
  feedAndCompare(h, *fresh, {frames.begin() + 5, frames.begin() + 10}, 0.05, false, false, "MOG rate 0.05");
  h.set("mixtures", std::int64_t{4});
  auto four = cv::bgsegm::createBackgroundSubtractorMOG(50, 4, 0.6, 10);
  feedAndCompare(h, *four, {frames.begin() + 10, frames.begin() + 15}, 0.05, false, false, "MOG 4 mixtures");
}

TEST(Analysis, BackgroundMogRestartsWhenTheFrameSizeChanges) {
  const auto& frames = vtest();
  Harness h("Motion/BackgroundMOG");
  auto mog = cv::bgsegm::createBackgroundSubtractorMOG();
  feedAndCompare(h, *mog, {frames.begin(), frames.begin() + 5}, -1, false);
  std::vector<cv::Mat> quarter;
  for (std::size_t i = 5; i < 10; ++i) {
    cv::Mat q;
    cv::resize(frames[i], q, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    quarter.push_back(gray(q));
  }
  auto fresh = cv::bgsegm::createBackgroundSubtractorMOG();
  feedAndCompare(h, *fresh, quarter, -1, false, false, "MOG on smaller gray frames");
}

TEST(Analysis, BackgroundGmgMatchesOpenCv) {
  const auto& frames = vtest();
  Harness h("Motion/BackgroundGMG");
  h.set("initialization-frames", std::int64_t{10}).set("decision-threshold", 0.7);
  h.set("max-features", std::int64_t{32}).set("quantization-levels", std::int64_t{12});
  h.set("smoothing-radius", std::int64_t{5}).set("background-prior", 0.7).set("learning-rate", 0.05);
  auto make = [] {
    auto g = cv::bgsegm::createBackgroundSubtractorGMG(10, 0.7);
    g->setMaxFeatures(32);
    g->setQuantizationLevels(12);
    g->setSmoothingRadius(5);
    g->setBackgroundPrior(0.7);
    g->setUpdateBackgroundModel(true);
    return g;
  };
  auto gmg = make();
  std::vector<cv::Mat> first(frames.begin(), frames.begin() + 10), rest(frames.begin() + 10, frames.end());
  const cv::Mat init = feedAndCompare(h, *gmg, first, 0.05, false, false, "GMG initialization");
  EXPECT_EQ(cv::countNonZero(init), 0) << "the mask stays empty while the model initializes";
  const cv::Mat last = feedAndCompare(h, *gmg, rest, 0.05, false, false, "GMG");
  EXPECT_GT(share(last), 0.002);
  EXPECT_LT(share(last), 0.3);

  h.block().reset();
  auto fresh = make();
  feedAndCompare(h, *fresh, first, 0.05, false, false, "GMG after reset");
}

TEST(Analysis, BackgroundCntMatchesOpenCvOnGrayFrames) {
  const auto& frames = vtest();
  Harness h("Motion/BackgroundCNT");
  h.set("min-pixel-stability", std::int64_t{5}).set("max-pixel-stability", std::int64_t{60});
  auto cnt = cv::bgsegm::createBackgroundSubtractorCNT(5, true, 60, true);
  // BGR frames into the block, their gray versions (COLOR_BGR2GRAY) into OpenCV.
  const cv::Mat last = feedAndCompare(h, *cnt, frames, -1, true, true, "CNT");
  EXPECT_GT(share(last), 0.002);
  EXPECT_LT(share(last), 0.3);
  EXPECT_EQ(h.out<cv::Mat>("background").type(), CV_8UC1);

  h.block().reset();
  h.set("use-history", false);
  auto plain = cv::bgsegm::createBackgroundSubtractorCNT(5, false, 60, true);
  std::vector<cv::Mat> grays;
  for (std::size_t i = 0; i < 8; ++i) grays.push_back(gray(frames[i]));
  feedAndCompare(h, *plain, grays, -1, true, false, "CNT without history on gray input");
}

TEST(Analysis, BackgroundGsocAndLsbpAreRandomOnSeveralThreads) {
  // Not an assertion on the blocks: what OpenCV does, which decides how they can be tested. Two
  // instances, same frames, several threads: the shared RNG makes them drift apart (reported);
  // on one thread they agree exactly (asserted).
  const auto& frames = vtest();
  auto run = [&](int threads) {
    OpenCvThreads t(threads);
    auto a = cv::bgsegm::createBackgroundSubtractorGSOC(), b = cv::bgsegm::createBackgroundSubtractorGSOC();
    double worst = 0;
    for (std::size_t i = 0; i < 12; ++i) {
      cv::Mat ma, mb;
      a->apply(frames[i], ma);
      b->apply(frames[i], mb);
      worst = std::max(worst, cv::norm(ma, mb, cv::NORM_L1) / 255);
    }
    return worst;
  };
  EXPECT_EQ(run(1), 0) << "GSOC on one thread is reproducible";
  std::cout << "GSOC on " << std::max(2, cv::getNumThreads()) << " threads: two instances differ in up to "
            << run(std::max(2, cv::getNumThreads())) << " mask pixels of a frame\n";
}

TEST(Analysis, BackgroundGsocMatchesOpenCvOnOneThread) {
  OpenCvThreads one(1);
  const auto& frames = vtest();
  Harness h("Motion/BackgroundGSOC");
  h.set("samples", std::int64_t{10}).set("replace-rate", 0.01).set("propagation-rate", 0.02);
  h.set("hits-threshold", std::int64_t{16}).set("alpha", 0.02).set("beta", 0.003);
  h.set("blinking-suppression-decay", 0.2).set("blinking-suppression-multiplier", 0.2);
  h.set("noise-removal-background", 0.001).set("noise-removal-foreground", 0.001).set("learning-rate", 0.2);
  auto make = [] {
    return cv::bgsegm::createBackgroundSubtractorGSOC(cv::bgsegm::LSBP_CAMERA_MOTION_COMPENSATION_NONE, 10, 0.01f,
                                                      0.02f, 16, 0.02f, 0.003f, 0.2f, 0.2f, 0.001f, 0.001f);
  };
  auto gsoc = make();
  const cv::Mat last = feedAndCompare(h, *gsoc, frames, 0.2, true, false, "GSOC");
  EXPECT_GT(share(last), 0.002);
  EXPECT_LT(share(last), 0.3);
  EXPECT_EQ(h.out<cv::Mat>("background").type(), CV_8UC3);

  h.block().reset();
  auto fresh = make();
  feedAndCompare(h, *fresh, {frames.begin(), frames.begin() + 4}, 0.2, true, false, "GSOC after reset");
}

TEST(Analysis, BackgroundLsbpMatchesOpenCvOnOneThread) {
  OpenCvThreads one(1);
  const auto& frames = vtest();
  const std::vector<cv::Mat> some(frames.begin(), frames.begin() + 15);
  Harness h("Motion/BackgroundLSBP");
  h.set("samples", std::int64_t{12}).set("lsbp-radius", std::int64_t{8}).set("t-lower", 3.0).set("t-upper", 20.0);
  h.set("t-inc", 2.0).set("t-dec", 0.1).set("r-scale", 8.0).set("r-incdec", 0.01);
  h.set("lsbp-threshold", std::int64_t{6}).set("min-count", std::int64_t{3}).set("learning-rate", 0.1);
  auto make = [] {
    return cv::bgsegm::createBackgroundSubtractorLSBP(cv::bgsegm::LSBP_CAMERA_MOTION_COMPENSATION_NONE, 12, 8, 3.f,
                                                      20.f, 2.f, 0.1f, 8.f, 0.01f, 0.0004f, 0.0008f, 6, 3);
  };
  auto lsbp = make();
  const cv::Mat last = feedAndCompare(h, *lsbp, some, 0.1, true, false, "LSBP");
  EXPECT_GT(share(last), 0.002);
  EXPECT_LT(share(last), 0.5);

  h.block().reset();
  auto fresh = make();
  feedAndCompare(h, *fresh, {frames.begin(), frames.begin() + 3}, 0.1, true, false, "LSBP after reset");
}

TEST(Analysis, BackgroundModelsRefuseBadFramesNamingThePort) {
  const cv::Mat s16(32, 32, CV_16UC3, cv::Scalar::all(1000)), c2(32, 32, CV_8UC2), f32(32, 32, CV_32FC3);
  struct Case {
    const char* type;
    cv::Mat frame;
    const char* part;
  };
  const Case cases[] = {
      {"Motion/BackgroundMOG", cv::Mat(), "input 'image' is empty"},
      {"Motion/BackgroundMOG", f32, "input 'image' must be 8-bit gray or BGR (CV_8UC1 or CV_8UC3)"},
      {"Motion/BackgroundMOG", c2, "input 'image' must be 8-bit gray or BGR"},
      {"Motion/BackgroundGMG", cv::Mat(), "input 'image' is empty"},
      {"Motion/BackgroundGMG", c2, "input 'image' must be 8-bit, 16-bit or 32-bit float with 1, 3 or 4 channels"},
      {"Motion/BackgroundGMG", cv::Mat(32, 32, CV_64FC1), "input 'image' must be 8-bit, 16-bit or 32-bit float"},
      {"Motion/BackgroundCNT", s16, "input 'image' must be 8-bit gray or BGR"},
      {"Motion/BackgroundCNT", cv::Mat(32, 32, CV_8UC4), "input 'image' must be 8-bit gray or BGR"},
      {"Motion/BackgroundGSOC", s16, "input 'image' must be 8-bit or 32-bit float (0 to 1) with 1 or 3 channels"},
      {"Motion/BackgroundGSOC", c2, "input 'image' must be 8-bit or 32-bit float (0 to 1) with 1 or 3 channels"},
      {"Motion/BackgroundLSBP", cv::Mat(), "input 'image' is empty"},
      {"Motion/BackgroundLSBP", cv::Mat(32, 32, CV_8UC4), "input 'image' must be 8-bit or 32-bit float"},
      {"Motion/BackgroundLSBP", cv::Mat(2, 7, CV_8UC3), "input 'image' is 7x2: the LSBP descriptor needs at least 3x3"},
  };
  for (const Case& c : cases) {
    Harness h(c.type);
    h.input("image", c.frame);
    SCOPED_TRACE(c.type);
    expectRefusal(h, c.part);
  }
  {
    Harness h("Motion/BackgroundLSBP");
    h.set("t-lower", 40.0).input("image", vtest()[0]);
    expectRefusal(h, "parameter 't-lower' (40.000000) must be below 't-upper' (32.000000)");
  }
  {
    Harness h("Motion/BackgroundLSBP");
    h.set("samples", std::int64_t{4}).set("min-count", std::int64_t{5}).input("image", vtest()[0]);
    expectRefusal(h, "parameter 'min-count' (5) must not exceed 'samples' (4)");
  }
  {
    Harness h("Motion/BackgroundCNT");
    h.set("min-pixel-stability", std::int64_t{30}).set("max-pixel-stability", std::int64_t{20});
    h.input("image", vtest()[0]);
    expectRefusal(h, "parameter 'max-pixel-stability' (20) must be at least 'min-pixel-stability' (30)");
  }
}

// --- Saliency ---------------------------------------------------------------------------------

TEST(Analysis, SpectralResidualMatchesOpenCv) {
  for (const char* file : {"baboon.jpg", "fruits.jpg"}) {
    const cv::Mat img = sample(file);
    for (auto [w, hgt] : {std::pair{64, 64}, {96, 80}}) {
      for (const cv::Mat& in : {img, gray(img)}) {
        Harness h("Saliency/SpectralResidual");
        h.set("width", std::int64_t{w}).set("height", std::int64_t{hgt}).input("image", in);
        ASSERT_TRUE(h.run()) << h.error();
        auto sr = cv::saliency::StaticSaliencySpectralResidual::create();
        sr->setImageWidth(w);
        sr->setImageHeight(hgt);
        cv::Mat map, binary;
        ASSERT_TRUE(sr->computeSaliency(in, map));
        cv::theRNG().state = cv::RNG().state;
        sr->computeBinaryMap(map, binary);
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("saliency"), map)) << file << " " << w << "x" << hgt;
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("binary"), binary)) << file << " " << w << "x" << hgt;
        EXPECT_GT(share(binary), 0.01);
        EXPECT_LT(share(binary), 0.9);
      }
    }
  }
}

TEST(Analysis, FineGrainedMatchesOpenCv) {
  const cv::Mat img = sample("fruits.jpg");
  const cv::Mat crop = img(cv::Rect(100, 80, 240, 200)).clone();
  for (const cv::Mat& in : {crop, gray(crop)}) {
    Harness h("Saliency/FineGrained");
    h.input("image", in);
    ASSERT_TRUE(h.run()) << h.error();
    auto fg = cv::saliency::StaticSaliencyFineGrained::create();
    cv::Mat map, binary;
    ASSERT_TRUE(fg->computeSaliency(in, map));
    cv::theRNG().state = cv::RNG().state;
    fg->computeBinaryMap(map, binary);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("saliency"), map));
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("binary"), binary));
    double lo = 0, hi = 0;
    cv::minMaxLoc(map, &lo, &hi);
    EXPECT_GE(lo, 0);
    EXPECT_LE(hi, 1);
  }
}

// The saliency of a gray square on a plain background is on the square.
TEST(Analysis, SaliencyFindsASquareOnAPlainBackground) {
  cv::Mat img(200, 240, CV_8UC1, cv::Scalar(60));
  cv::rectangle(img, cv::Rect(150, 50, 40, 40), cv::Scalar(220), cv::FILLED);
  const cv::Rect around(140, 40, 60, 60);
  for (const char* type : {"Saliency/SpectralResidual", "Saliency/FineGrained"}) {
    Harness h(type);
    h.input("image", img);
    ASSERT_TRUE(h.run()) << type << ": " << h.error();
    const cv::Mat& map = h.out<cv::Mat>("saliency");
    cv::Point peak;
    cv::minMaxLoc(map, nullptr, nullptr, nullptr, &peak);
    EXPECT_TRUE(around.contains(peak)) << type << " peak at " << peak;
    const cv::Mat& bin = h.out<cv::Mat>("binary");
    EXPECT_GT(cv::countNonZero(bin(around)), 0.6 * cv::countNonZero(bin)) << type;
  }
}

TEST(Analysis, SaliencyRefusesBadImagesNamingThePort) {
  for (const char* type : {"Saliency/SpectralResidual", "Saliency/FineGrained"}) {
    SCOPED_TRACE(type);
    {
      Harness h(type);
      h.input("image", cv::Mat());
      expectRefusal(h, "input 'image' is empty");
    }
    {
      Harness h(type);
      h.input("image", cv::Mat(32, 32, CV_32FC1, cv::Scalar(0.5)));
      expectRefusal(h, "input 'image' must be 8-bit gray or BGR (CV_8UC1 or CV_8UC3)");
    }
    {
      Harness h(type);
      h.input("image", cv::Mat(32, 32, CV_8UC4));
      expectRefusal(h, "input 'image' must be 8-bit gray or BGR");
    }
    {
      Harness h(type);
      h.input("image", cv::Mat(2, 50, CV_8UC1, cv::Scalar(3)));
      expectRefusal(h, "input 'image' is 50x2: a saliency map needs at least 3x3 pixels");
    }
  }
  Harness h("Saliency/FineGrained");
  h.input("image", cv::Mat(32, 32, CV_8UC3, cv::Scalar::all(90)));
  expectRefusal(h, "input 'image' is constant");
}

// --- Hashes -----------------------------------------------------------------------------------

namespace {
struct HashCase {
  const char* type;       // block type
  const char* algorithm;  // CompareHashes' choice
  std::vector<std::pair<const char*, double>> params;
  cv::Ptr<cv::img_hash::ImgHashBase> (*make)();
};

const std::vector<HashCase>& hashCases() {
  static const std::vector<HashCase> cases = {
      {"Hash/AverageHash", "average", {}, [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::AverageHash::create()); }},
      {"Hash/PHash", "phash", {}, [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::PHash::create()); }},
      {"Hash/BlockMeanHash", "block-mean", {},
       [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::BlockMeanHash::create()); }},
      {"Hash/ColorMomentHash", "color-moment", {},
       [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::ColorMomentHash::create()); }},
      {"Hash/MarrHildrethHash", "marr-hildreth", {{"alpha", 3.0}, {"scale", 1.5}},
       [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::MarrHildrethHash::create(3.f, 1.5f)); }},
      {"Hash/RadialVarianceHash", "radial-variance", {{"sigma", 1.5}},
       [] { return cv::Ptr<cv::img_hash::ImgHashBase>(cv::img_hash::RadialVarianceHash::create(1.5, 120)); }},
  };
  return cases;
}

cv::Mat blockHash(const HashCase& c, const cv::Mat& img) {
  Harness h(c.type);
  for (const auto& [name, value] : c.params) h.set(name, value);
  if (std::string(c.type) == "Hash/RadialVarianceHash") h.set("angles", std::int64_t{120});
  h.input("image", img);
  EXPECT_TRUE(h.run()) << c.type << ": " << h.error();
  return h.output("hash").empty() ? cv::Mat() : h.out<cv::Mat>("hash");
}

double blockCompare(const char* algorithm, const cv::Mat& a, const cv::Mat& b) {
  Harness h("Hash/CompareHashes");
  h.setText("algorithm", algorithm).input("hash-a", a).input("hash-b", b);
  EXPECT_TRUE(h.run()) << algorithm << ": " << h.error();
  return h.output("distance").empty() ? -1 : h.number("distance");
}
}  // namespace

TEST(Analysis, HashesEqualOpenCvAndTellNearDuplicatesFromOtherPhotos) {
  const cv::Mat photo = sample("baboon.jpg"), other = sample("fruits.jpg");
  cv::Mat near;
  cv::resize(photo, near, cv::Size(), 0.6, 0.6, cv::INTER_AREA);
  cv::GaussianBlur(near, near, cv::Size(5, 5), 1.2);
  for (const HashCase& c : hashCases()) {
    SCOPED_TRACE(c.type);
    auto algo = c.make();
    cv::Mat hashes[3];
    const cv::Mat* images[3] = {&photo, &near, &other};
    for (int k = 0; k < 3; ++k) {
      for (const cv::Mat& in : {*images[k], gray(*images[k])}) {
        const cv::Mat got = blockHash(c, in);
        cv::Mat want;
        algo->compute(in, want);
        ASSERT_TRUE(sameMat(got, want)) << "image " << k << ", " << in.channels() << " channels";
      }
      hashes[k] = blockHash(c, *images[k]);
    }
    const double dNear = blockCompare(c.algorithm, hashes[0], hashes[1]);
    const double dOther = blockCompare(c.algorithm, hashes[0], hashes[2]);
    EXPECT_EQ(dNear, algo->compare(hashes[0], hashes[1]));
    EXPECT_EQ(dOther, algo->compare(hashes[0], hashes[2]));
    EXPECT_EQ(blockCompare(c.algorithm, hashes[2], hashes[0]), algo->compare(hashes[2], hashes[0]));
    if (std::string(c.algorithm) == "radial-variance") {  // a similarity: 1 = the same
      EXPECT_GT(dNear, dOther) << "near-duplicate " << dNear << ", other photo " << dOther;
      EXPECT_DOUBLE_EQ(blockCompare(c.algorithm, hashes[0], hashes[0]), algo->compare(hashes[0], hashes[0]));
    } else {
      EXPECT_LT(dNear, dOther) << "near-duplicate " << dNear << ", other photo " << dOther;
      EXPECT_EQ(blockCompare(c.algorithm, hashes[0], hashes[0]), 0);
    }
    std::cout << c.algorithm << ": near-duplicate " << dNear << ", other photo " << dOther << "\n";
  }
}

TEST(Analysis, BlockMeanHashModesAndBgraInput) {
  const cv::Mat photo = sample("fruits.jpg");
  cv::Mat bgra;
  cv::cvtColor(photo, bgra, cv::COLOR_BGR2BGRA);
  for (const auto& [mode, id, bytes] : {std::tuple{"0", cv::img_hash::BLOCK_MEAN_HASH_MODE_0, 32},
                                        {"1", cv::img_hash::BLOCK_MEAN_HASH_MODE_1, 121}}) {
    Harness h("Hash/BlockMeanHash");
    h.setText("mode", mode).input("image", bgra);
    const cv::Mat got = runFor(h, "hash");
    cv::Mat want;
    cv::img_hash::BlockMeanHash::create(id)->compute(bgra, want);
    EXPECT_TRUE(sameMat(got, want)) << "mode " << mode;
    EXPECT_EQ(got.cols, bytes);
  }
}

TEST(Analysis, CompareHashesRefusesHashesOfAnotherAlgorithm) {
  const cv::Mat img = sample("baboon.jpg");
  cv::Mat ph, cm, bm0, bm1;
  cv::img_hash::PHash::create()->compute(img, ph);
  cv::img_hash::ColorMomentHash::create()->compute(img, cm);
  cv::img_hash::BlockMeanHash::create(cv::img_hash::BLOCK_MEAN_HASH_MODE_0)->compute(img, bm0);
  cv::img_hash::BlockMeanHash::create(cv::img_hash::BLOCK_MEAN_HASH_MODE_1)->compute(img, bm1);
  {
    Harness h("Hash/CompareHashes");
    h.setText("algorithm", "phash").input("hash-a", ph).input("hash-b", cm);
    expectRefusal(h, "input 'hash-b' must be a perceptual hash: a row of 8 bytes, 8x1 CV_8UC1 (64 bits), for "
                     "algorithm 'phash', got 42x1 CV_64FC1");
  }
  {
    Harness h("Hash/CompareHashes");
    h.setText("algorithm", "color-moment").input("hash-a", ph).input("hash-b", cm);
    expectRefusal(h, "input 'hash-a' must be a colour moment hash: a row of 42 doubles, 42x1 CV_64FC1, for algorithm "
                     "'color-moment', got 8x1 CV_8UC1");
  }
  {
    Harness h("Hash/CompareHashes");
    h.setText("algorithm", "block-mean").input("hash-a", bm0).input("hash-b", bm1);
    expectRefusal(h, "inputs 'hash-a' (32x1 CV_8UC1) and 'hash-b' (121x1 CV_8UC1) have different lengths");
  }
  {
    Harness h("Hash/CompareHashes");
    h.setText("algorithm", "average").input("hash-a", cv::Mat()).input("hash-b", ph);
    expectRefusal(h, "input 'hash-a'");
  }
  {
    Harness h("Hash/CompareHashes");
    h.input("hash-a", ph);
    expectRefusal(h, "'hash-b'");
  }
}

TEST(Analysis, HashesRefuseBadImagesNamingThePort) {
  for (const HashCase& c : hashCases()) {
    SCOPED_TRACE(c.type);
    {
      Harness h(c.type);
      h.input("image", cv::Mat());
      expectRefusal(h, "input 'image' is empty");
    }
    {
      Harness h(c.type);
      h.input("image", cv::Mat(32, 32, CV_16UC1, cv::Scalar(7)));
      expectRefusal(h, "input 'image' must be 8-bit gray, BGR or BGRA (CV_8UC1, CV_8UC3 or CV_8UC4)");
    }
    {
      Harness h(c.type);
      h.input("image", cv::Mat(32, 32, CV_8UC2, cv::Scalar::all(7)));
      expectRefusal(h, "input 'image' must be 8-bit gray, BGR or BGRA");
    }
  }
}

TEST(Analysis, ParametersAreRangeChecked) {
  EXPECT_THROW(Harness("Motion/BackgroundMOG").set("history", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundMOG").set("mixtures", std::int64_t{9}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundMOG").set("learning-rate", 1.5), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGMG").set("decision-threshold", 1.1), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGMG").set("smoothing-radius", std::int64_t{4}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundCNT").set("min-pixel-stability", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGSOC").set("samples", std::int64_t{1}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGSOC").set("blinking-suppression-decay", 1.0), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGSOC").set("noise-removal-background", 0.5), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundGSOC").setText("motion-compensation", "orb"), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundLSBP").set("lsbp-threshold", std::int64_t{33}), ParamError);
  EXPECT_THROW(Harness("Motion/BackgroundLSBP").set("samples", std::int64_t{1024}), ParamError);
  EXPECT_THROW(Harness("Saliency/SpectralResidual").set("width", std::int64_t{4}), ParamError);
  EXPECT_THROW(Harness("Hash/BlockMeanHash").setText("mode", "2"), ParamError);
  EXPECT_THROW(Harness("Hash/MarrHildrethHash").set("alpha", 0.0), ParamError);
  EXPECT_THROW(Harness("Hash/RadialVarianceHash").set("angles", std::int64_t{39}), ParamError);
  EXPECT_THROW(Harness("Hash/CompareHashes").setText("algorithm", "sha1"), ParamError);
}

// --- The demo net -----------------------------------------------------------------------------

// nets/moving-people.inet: vtest.avi through Motion/BackgroundMOG (history 100, 3 mixtures), the
// masks written to a video, and Motion/BackgroundCNT's learnt scene saved as an image. After 80
// frames the result is what one expects: the foreground a small share of the frame once the model
// has learnt, lying on the people a HOG people detector finds in the last frame, and the learnt
// background close to the frame where nothing moves but different from it where people are.
TEST(Analysis, MovingPeopleNetFindsThePeopleOfVtest) {
  TempDir tmp;
  auto net = loadNet(sourceDir() + "/nets/moving-people.inet");
  ASSERT_TRUE(net);
  net->setParamText("masks.path", tmp.file("masks.avi"));
  net->setParamText("background.path", tmp.file("background.png"));
  Executor ex(*net);
  constexpr int kPasses = 80;
  const auto& frames = vtestFull(kPasses);
  auto mog = cv::bgsegm::createBackgroundSubtractorMOG(100, 3, 0.7, 0);
  cv::Mat mask;
  for (int i = 0; i < kPasses; ++i) {
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << "pass " << i << ": " << allProblems(r.problems) << allProblems(r.failures);
    mask = net->blockByName("people")->output("mask").get<cv::Mat>();
    cv::Mat want;
    mog->apply(frames[static_cast<std::size_t>(i)], want);
    ASSERT_TRUE(sameMat(mask, want)) << "pass " << i;
    if (i >= 20) {
      EXPECT_GT(share(mask), 0.005) << "pass " << i;
      EXPECT_LT(share(mask), 0.30) << "pass " << i;
    }
  }
  EXPECT_EQ(number(*net->blockByName("masks"), "frames"), kPasses);

  // The mask lies on the people: most of it inside the boxes of HOG's people detector (grown by a
  // quarter), and each box holds foreground.
  const cv::Mat& frame = frames.back();
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  std::vector<cv::Rect> people;
  hog.detectMultiScale(frame, people, 0, cv::Size(8, 8), cv::Size(), 1.05, 2);
  ASSERT_GE(people.size(), 2u) << "HOG finds people in frame " << kPasses - 1;
  cv::Mat boxes = cv::Mat::zeros(frame.size(), CV_8UC1);
  for (const cv::Rect& p : people) {
    const cv::Rect grown = (p + cv::Size(p.width / 4, p.height / 4)) - cv::Point(p.width / 8, p.height / 8);
    cv::rectangle(boxes, grown & cv::Rect(0, 0, frame.cols, frame.rows), cv::Scalar(255), cv::FILLED);
    EXPECT_GT(cv::countNonZero(mask(p & cv::Rect(0, 0, frame.cols, frame.rows))), p.area() / 20)
        << "little foreground on the person at " << p;
  }
  cv::Mat inside;
  cv::bitwise_and(mask, boxes, inside);
  const double onPeople = cv::countNonZero(inside) / static_cast<double>(cv::countNonZero(mask));
  EXPECT_GT(onPeople, 0.5) << "most of the foreground lies on the people HOG finds";

  // The learnt scene: close to the frame where nothing moves, different where people are.
  const cv::Mat background = cv::imread(tmp.file("background.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(background.empty()) << "the net wrote no " << tmp.file("background.png");
  EXPECT_TRUE(sameMat(background, net->blockByName("scene")->output("background").get<cv::Mat>()));
  cv::Mat diff, moving, still;
  cv::absdiff(gray(frame), background, diff);
  cv::dilate(mask, moving, cv::Mat(), cv::Point(-1, -1), 3);
  cv::bitwise_not(moving, still);
  cv::erode(mask, moving, cv::Mat());
  const double dStill = cv::mean(diff, still)[0], dMoving = cv::mean(diff, moving)[0];
  EXPECT_LT(dStill, 8) << "the background differs from the still scene";
  EXPECT_GT(dMoving, 3 * dStill) << "the people are in the learnt background";

  net->blockByName("masks")->reset();  // closes the video file
  cv::VideoCapture written(tmp.file("masks.avi"));
  ASSERT_TRUE(written.isOpened());
  EXPECT_EQ(static_cast<int>(written.get(cv::CAP_PROP_FRAME_COUNT)), kPasses);
  std::cout << "moving-people.inet: foreground " << 100 * share(mask) << " % of the last frame, "
            << 100 * onPeople << " % of it on " << people.size() << " people found by HOG; |frame - background| "
            << dStill << " where still, " << dMoving << " on the people\n";
}

// Tiny and odd-sized inputs: every block either gives a result of the input's size or refuses
// naming the port; none crashes.
TEST(Analysis, TinyInputsNeverCrash) {
  for (cv::Size s : {cv::Size(1, 1), cv::Size(2, 2), cv::Size(3, 3), cv::Size(7, 1), cv::Size(5, 4)}) {
    cv::Mat img(s, CV_8UC3);
    cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
    for (const char* type : {"Motion/BackgroundMOG", "Motion/BackgroundGMG", "Motion/BackgroundCNT",
                             "Motion/BackgroundGSOC", "Motion/BackgroundLSBP"}) {
      Harness h(type);
      if (std::string(type) == "Motion/BackgroundGMG") h.set("initialization-frames", std::int64_t{2});
      for (int pass = 0; pass < 4; ++pass) {
        h.input("image", img);
        if (h.run()) {
          EXPECT_EQ(h.out<cv::Mat>("mask").size(), s) << type;
        } else {
          EXPECT_TRUE(contains(h.error(), "input 'image'")) << type << " " << s << ": " << h.error();
          break;
        }
      }
    }
    for (const char* type : {"Saliency/SpectralResidual", "Saliency/FineGrained"}) {
      Harness h(type);
      h.input("image", img);
      if (h.run())
        EXPECT_EQ(h.out<cv::Mat>("saliency").size(), s) << type;
      else
        EXPECT_TRUE(contains(h.error(), "input 'image'")) << type << " " << s << ": " << h.error();
    }
    for (const HashCase& c : hashCases()) {
      Harness h(c.type);
      h.input("image", img);
      if (h.run())
        EXPECT_FALSE(h.out<cv::Mat>("hash").empty()) << c.type;
      else
        EXPECT_TRUE(contains(h.error(), "input 'image'")) << c.type << " " << s << ": " << h.error();
    }
  }
}
