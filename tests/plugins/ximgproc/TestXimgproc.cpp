// The ximgproc blocks against the same calls to plain OpenCV (ximgproc module), their refusals
// of bad input, and the demo net nets/superpixels.inet.
//
// Every comparison is exact (cv::norm(..., NORM_INF) == 0, or equal segments and labels): the
// blocks make the very call the test makes, on the same input with the same parameters. One
// OpenCV call is randomised: cv::ximgproc::weightedMedianFilter quantises a 3-channel joint
// image with cv::kmeans, which draws from cv::theRNG() (two calls in a row differ in about 40 %
// of the pixels); the block seeds that generator with its 'seed' parameter, and the test seeds
// it the same way before its own call, so that comparison is exact too. The slow calls
// (weighted median, MSLIC, rolling guidance) run on crops.

#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"
#include "logicnet/VisionTypes.h"

using namespace inet;
using namespace inet::test;

namespace {

/// An image of the OpenCV sample data; fails the test when it is missing.
cv::Mat sample(const std::string& name, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, flags);
  EXPECT_FALSE(m.empty()) << "missing test image " << kData << "/" << name;
  return m;
}

/// A `side` x `side` crop of a sample, copied.
cv::Mat crop(const std::string& name, int x, int y, int side = 128, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = sample(name, flags);
  return m(cv::Rect(x, y, side, side)).clone();
}

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

cv::Mat toFloat(const cv::Mat& m) {
  cv::Mat f;
  m.convertTo(f, CV_32F, 1 / 255.0);
  return f;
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
cv::Mat runFor(Harness& h, const char* port = "image") {
  EXPECT_TRUE(h.run()) << h.error();
  if (h.output(port).empty()) return {};
  return h.out<cv::Mat>(port);
}

/// Runs `h` expecting a refusal whose message contains `part`.
void expectRefusal(Harness& h, const std::string& part) {
  ASSERT_FALSE(h.run()) << "ran although it should refuse (" << part << ")";
  EXPECT_TRUE(contains(h.error(), part)) << h.error();
}

/// The result changed the input (a filter that returns its input unchanged tests nothing).
::testing::AssertionResult changed(const cv::Mat& got, const cv::Mat& in) {
  if (got.size() != in.size() || got.type() != in.type() || cv::norm(got, in, cv::NORM_INF) > 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the output equals the input";
}

}  // namespace

// --- Edge-preserving filters -------------------------------------------------------------------

TEST(Ximgproc, GuidedFilterMatchesWithAndWithoutGuide) {
  const cv::Mat bgr = sample("fruits.jpg");
  const cv::Mat g = gray(bgr);
  const cv::Mat f = toFloat(bgr);
  // (image, guide or empty, radius, eps)
  for (auto [img, guide, r, eps] : {std::tuple{bgr, cv::Mat(), 8, 100.0}, {g, cv::Mat(), 4, 400.0},
                                    {g, bgr, 8, 50.0}, {f, cv::Mat(), 6, 0.01}, {f, gray(f), 3, 0.001}}) {
    Harness h("Filter/GuidedFilter");
    h.set("radius", std::int64_t{r}).set("eps", eps).input("image", img);
    if (!guide.empty()) h.input("guide", guide);
    cv::Mat want;
    cv::ximgproc::guidedFilter(guide.empty() ? img : guide, img, want, r, eps);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << cv::typeToString(img.type()) << " guide " << !guide.empty() << " r " << r;
    EXPECT_TRUE(changed(got, img));
  }
  // An empty guide counts as none.
  Harness h("Filter/GuidedFilter");
  h.input("image", g).input("guide", cv::Mat());
  cv::Mat want;
  cv::ximgproc::guidedFilter(g, g, want, 8, 100);
  EXPECT_TRUE(sameMat(runFor(h), want));
}

TEST(Ximgproc, DomainTransformMatchesEachMode) {
  const cv::Mat bgr = sample("baboon.jpg");
  const cv::Mat g = gray(bgr);
  for (auto [mode, flag] : {std::pair{"nc", int{cv::ximgproc::DTF_NC}}, {"ic", int{cv::ximgproc::DTF_IC}},
                            {"rf", int{cv::ximgproc::DTF_RF}}})
    for (auto [img, guide, ss, sc, it] : {std::tuple{bgr, cv::Mat(), 10.0, 25.0, 3}, {g, bgr, 30.0, 60.0, 2},
                                          {toFloat(bgr), cv::Mat(), 15.0, 0.2, 4}}) {
      Harness h("Filter/DomainTransform");
      h.setText("mode", mode).set("sigma-spatial", ss).set("sigma-color", sc).set("iterations", std::int64_t{it});
      h.input("image", img);
      if (!guide.empty()) h.input("guide", guide);
      cv::Mat want;
      cv::ximgproc::dtFilter(guide.empty() ? img : guide, img, want, ss, sc, flag, it);
      const cv::Mat got = runFor(h);
      EXPECT_TRUE(sameMat(got, want)) << mode << " " << cv::typeToString(img.type());
      EXPECT_TRUE(changed(got, img)) << mode;
    }
}

TEST(Ximgproc, RollingGuidanceMatches) {
  const cv::Mat bgr = crop("baboon.jpg", 150, 150, 200);
  for (auto [img, d, sc, ss, it] : {std::tuple{bgr, -1, 25.0, 3.0, 4}, {gray(bgr), 7, 40.0, 2.0, 2},
                                    {toFloat(bgr), -1, 0.1, 2.0, 3}}) {
    Harness h("Filter/RollingGuidance");
    h.set("diameter", std::int64_t{d}).set("sigma-color", sc).set("sigma-space", ss).set("iterations", std::int64_t{it});
    h.input("image", img);
    cv::Mat want;
    cv::ximgproc::rollingGuidanceFilter(img, want, d, sc, ss, it);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << cv::typeToString(img.type()) << " d " << d;
    EXPECT_TRUE(changed(got, img));
  }
}

TEST(Ximgproc, FastGlobalSmootherMatchesWithAndWithoutGuide) {
  const cv::Mat bgr = sample("building.jpg");
  const cv::Mat g = gray(bgr);
  cv::Mat s16;
  g.convertTo(s16, CV_16S, 10, -1000);
  for (auto [img, guide, lambda, sc, att, it] :
       {std::tuple{bgr, cv::Mat(), 100.0, 5.0, 0.25, 3}, {g, cv::Mat(), 1000.0, 10.0, 0.5, 2},
        {toFloat(bgr), bgr, 300.0, 8.0, 0.25, 3}, {s16, g, 50.0, 3.0, 0.1, 4}}) {
    Harness h("Filter/FastGlobalSmoother");
    h.set("lambda", lambda).set("sigma-color", sc).set("lambda-attenuation", att).set("iterations", std::int64_t{it});
    h.input("image", img);
    if (!guide.empty()) h.input("guide", guide);
    cv::Mat want;
    cv::ximgproc::fastGlobalSmootherFilter(guide.empty() ? img : guide, img, want, lambda, sc, att, it);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << cv::typeToString(img.type()) << " lambda " << lambda;
    EXPECT_TRUE(changed(got, img));
  }
}

TEST(Ximgproc, JointBilateralMatches) {
  const cv::Mat bgr = sample("fruits.jpg");
  const cv::Mat g = gray(bgr);
  // A noisy image smoothed along the edges of the clean one.
  cv::Mat noise(bgr.size(), CV_16SC3), noisy16, noisy;
  cv::RNG(3).fill(noise, cv::RNG::NORMAL, 0, 20);
  bgr.convertTo(noisy16, CV_16SC3);
  noisy16 += noise;
  noisy16.convertTo(noisy, CV_8UC3);
  for (auto [img, joint, d, sc, ss] : {std::tuple{noisy, bgr, -1, 25.0, 5.0}, {noisy, g, 9, 40.0, 3.0},
                                       {g, bgr, 5, 15.0, 10.0}, {toFloat(noisy), toFloat(bgr), -1, 0.1, 3.0}}) {
    Harness h("Filter/JointBilateral");
    h.set("diameter", std::int64_t{d}).set("sigma-color", sc).set("sigma-space", ss).input("image", img).input("joint", joint);
    cv::Mat want;
    cv::ximgproc::jointBilateralFilter(joint, img, want, d, sc, ss);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << cv::typeToString(img.type()) << " joint " << cv::typeToString(joint.type());
    EXPECT_TRUE(changed(got, img));
  }
}

TEST(Ximgproc, WeightedMedianMatchesEachWeightAndTheSeededColourCase) {
  const cv::Mat bgr = crop("baboon.jpg", 200, 200, 128);
  const cv::Mat g = gray(bgr);
  cv::Mat mask = cv::Mat::ones(g.size(), CV_8UC1);
  mask(cv::Rect(30, 30, 40, 40)).setTo(0);
  struct Case {
    cv::Mat img, joint, mask;
    int r;
    double sigma;
    const char* weight;
    int flag;
    std::int64_t seed;
  };
  const Case cases[] = {
      {g, {}, {}, 7, 25.5, "exp", cv::ximgproc::WMF_EXP, 1},
      {g, {}, mask, 4, 10.0, "iv1", cv::ximgproc::WMF_IV1, 1},
      {toFloat(g), g, {}, 5, 25.5, "iv2", cv::ximgproc::WMF_IV2, 1},
      {g, {}, {}, 3, 25.5, "off", cv::ximgproc::WMF_OFF, 1},
      {bgr, {}, {}, 5, 25.5, "exp", cv::ximgproc::WMF_EXP, 1},   // colour joint: k-means, seeded
      {bgr, {}, {}, 5, 25.5, "cos", cv::ximgproc::WMF_COS, 77},
      {g, bgr, {}, 4, 25.5, "jac", cv::ximgproc::WMF_JAC, 5},
  };
  for (const Case& c : cases) {
    Harness h("Filter/WeightedMedian");
    h.set("radius", std::int64_t{c.r}).set("sigma", c.sigma).setText("weight", c.weight).set("seed", c.seed);
    h.input("image", c.img);
    if (!c.joint.empty()) h.input("joint", c.joint);
    if (!c.mask.empty()) h.input("mask", c.mask);
    const cv::Mat got = runFor(h);
    cv::theRNG() = cv::RNG(static_cast<std::uint64_t>(c.seed));
    cv::Mat want;
    cv::ximgproc::weightedMedianFilter(c.joint.empty() ? c.img : c.joint, c.img, want, c.r, c.sigma, c.flag, c.mask);
    EXPECT_TRUE(sameMat(got, want)) << c.weight << " " << cv::typeToString(c.img.type()) << " seed " << c.seed;
    EXPECT_TRUE(changed(got, c.img)) << c.weight;
  }
  // The same seed gives the same colour result, run after run.
  Harness a("Filter/WeightedMedian"), b("Filter/WeightedMedian");
  a.set("radius", std::int64_t{5}).input("image", bgr);
  b.set("radius", std::int64_t{5}).input("image", bgr);
  EXPECT_TRUE(sameMat(runFor(a), runFor(b)));
}

// --- Thresholds, superpixels and regions -------------------------------------------------------

TEST(Ximgproc, NiblackThresholdMatchesEachMethod) {
  const cv::Mat in = sample("sudoku.png", cv::IMREAD_GRAYSCALE);
  for (auto [method, flag, block, k, r, invert, maxValue] :
       {std::tuple{"niblack", int{cv::ximgproc::BINARIZATION_NIBLACK}, 31, -0.2, 128.0, false, 255.0},
        {"sauvola", int{cv::ximgproc::BINARIZATION_SAUVOLA}, 25, 0.3, 100.0, true, 255.0},
        {"wolf", int{cv::ximgproc::BINARIZATION_WOLF}, 41, 0.5, 128.0, false, 200.0},
        {"nick", int{cv::ximgproc::BINARIZATION_NICK}, 19, -0.1, 128.0, true, 1.0}}) {
    Harness h("Segmentation/NiblackThreshold");
    h.setText("method", method).set("block-size", std::int64_t{block}).set("k", k).set("r", r);
    h.set("invert", invert).set("max-value", maxValue).input("image", in);
    cv::Mat want;
    cv::ximgproc::niBlackThreshold(in, want, maxValue, invert ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY, block, k,
                                   flag, r);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << method;
    // A binary result with both values present.
    const int high = cv::countNonZero(got);
    EXPECT_GT(high, 0) << method;
    EXPECT_LT(high, static_cast<int>(got.total())) << method;
    EXPECT_EQ(cv::countNonZero((got != 0) & (got != maxValue)), 0) << method;
  }
}

TEST(Ximgproc, SuperpixelsMatchesSlicSlicoAndMslic) {
  const cv::Mat full = sample("fruits.jpg");
  const cv::Mat small = crop("fruits.jpg", 150, 150, 160);
  cv::Mat lab;
  cv::cvtColor(full, lab, cv::COLOR_BGR2Lab);
  struct Case {
    cv::Mat img;
    const char* algorithm;
    int size;
    double ruler;
    int iterations, minSize;
    bool thick;
  };
  const Case cases[] = {
      {full, "slic", 20, 10, 10, 25, true}, {lab, "slico", 25, 10, 5, 40, false},
      {small, "mslic", 16, 20, 5, 25, true}, {full, "slic", 30, 40, 8, 20, true},
      {gray(full), "slic", 15, 5, 4, 0, false}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.algorithm) + " " + cv::typeToString(c.img.type()));
    Harness h("Segmentation/Superpixels");
    h.setText("algorithm", c.algorithm).set("region-size", std::int64_t{c.size}).set("ruler", c.ruler);
    h.set("iterations", std::int64_t{c.iterations}).set("min-element-size", std::int64_t{c.minSize});
    h.set("thick-contours", c.thick).input("image", c.img);
    ASSERT_TRUE(h.run()) << h.error();
    const int kind = std::string(c.algorithm) == "slic"    ? cv::ximgproc::SLIC
                     : std::string(c.algorithm) == "slico" ? cv::ximgproc::SLICO
                                                           : cv::ximgproc::MSLIC;
    auto s = cv::ximgproc::createSuperpixelSLIC(c.img, kind, c.size, static_cast<float>(c.ruler));
    s->iterate(c.iterations);
    if (c.minSize > 0) s->enforceLabelConnectivity(c.minSize);
    cv::Mat labels, contours;
    s->getLabels(labels);
    s->getLabelContourMask(contours, c.thick);
    const int count = s->getNumberOfSuperpixels();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("labels"), labels));
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("contours"), contours));
    EXPECT_EQ(h.number("count"), count);
    EXPECT_EQ(h.out<cv::Mat>("labels").type(), CV_32SC1);
    EXPECT_GT(count, 1);
  }
}

TEST(Ximgproc, GraphSegmentationMatchesAndCountsTheRegions) {
  const cv::Mat bgr = sample("fruits.jpg");
  for (auto [img, sigma, k, minSize] : {std::tuple{bgr, 0.5, 300.0, 100}, {bgr, 0.8, 1000.0, 500},
                                        {gray(bgr), 0.0, 200.0, 50}, {toFloat(bgr), 0.5, 1.0, 100}}) {
    Harness h("Segmentation/GraphSegmentation");
    h.set("sigma", sigma).set("k", k).set("min-size", std::int64_t{minSize}).input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    auto gs = cv::ximgproc::segmentation::createGraphSegmentation(sigma, static_cast<float>(k), minSize);
    cv::Mat want;
    gs->processImage(img, want);
    const cv::Mat& got = h.out<cv::Mat>("labels");
    EXPECT_TRUE(sameMat(got, want)) << cv::typeToString(img.type()) << " k " << k;
    // count is the number of distinct labels, which run from 0 to count - 1.
    const auto count = static_cast<int>(h.number("count"));
    EXPECT_GT(count, 1);
    std::vector<int> seen(static_cast<std::size_t>(count), 0);
    bool inRange = true;
    got.forEach<int>([&](int v, const int*) {
      if (v < 0 || v >= count) inRange = false;
    });
    ASSERT_TRUE(inRange);
    for (int i = 0; i < static_cast<int>(got.total()); ++i) seen[static_cast<std::size_t>(got.at<int>(i))] = 1;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), count);
  }
}

// --- Thin structures and lines -----------------------------------------------------------------

TEST(Ximgproc, ThinningMatchesBothMethodsAndTakesAnyNonZeroAsForeground) {
  const cv::Mat g = sample("sudoku.png", cv::IMREAD_GRAYSCALE);
  cv::Mat binary;
  cv::adaptiveThreshold(g, binary, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY_INV, 15, 5);
  for (auto [method, flag] : {std::pair{"zhang-suen", int{cv::ximgproc::THINNING_ZHANGSUEN}},
                              {"guo-hall", int{cv::ximgproc::THINNING_GUOHALL}}}) {
    Harness h("Morphology/Thinning");
    h.setText("method", method).input("image", binary);
    cv::Mat want;
    cv::ximgproc::thinning(binary, want, flag);
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << method;
    EXPECT_LT(cv::countNonZero(got), cv::countNonZero(binary) / 2) << method << " thinned little";
    EXPECT_EQ(cv::countNonZero(got & (binary == 0)), 0) << method << " added pixels";
    // A mask of 1s (as Segmentation/Threshold with max 1 gives) is thinned like one of 255s.
    cv::Mat ones = binary / 255;
    Harness o("Morphology/Thinning");
    o.setText("method", method).input("image", ones);
    EXPECT_TRUE(sameMat(runFor(o), want)) << method << " on a 0/1 mask";
  }
}

TEST(Ximgproc, FastLineDetectorMatchesTheSegmentsExactly) {
  const cv::Mat g = sample("building.jpg", cv::IMREAD_GRAYSCALE);
  for (auto [len, dist, lo, hi, ap, merge] : {std::tuple{10, 1.41421356, 50.0, 50.0, 3, false},
                                              {30, 2.0, 30.0, 90.0, 5, true}, {20, 1.0, 80.0, 160.0, 3, false}}) {
    Harness h("Edges/FastLineDetector");
    h.set("length-threshold", std::int64_t{len}).set("distance-threshold", dist).set("canny-low", lo);
    h.set("canny-high", hi).set("canny-aperture", std::int64_t{ap}).set("merge", merge).input("image", g);
    ASSERT_TRUE(h.run()) << h.error();
    std::vector<cv::Vec4f> want;
    cv::ximgproc::createFastLineDetector(len, static_cast<float>(dist), lo, hi, ap, merge)->detect(g, want);
    const Segments& got = h.out<Segments>("segments");
    ASSERT_EQ(got.size(), want.size()) << len;
    for (std::size_t i = 0; i < want.size(); ++i) ASSERT_EQ(got[i], want[i]) << "segment " << i;
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
    EXPECT_GT(want.size(), 20u);
  }
}

// --- Bad input ---------------------------------------------------------------------------------

TEST(Ximgproc, RefusesWrongTypesNamingThePort) {
  const cv::Mat bgr(64, 64, CV_8UC3, cv::Scalar(10, 120, 240));
  const cv::Mat g(64, 64, CV_8UC1, cv::Scalar(100));
  const cv::Mat g16(64, 64, CV_16UC1, cv::Scalar(1000));
  const cv::Mat f64(64, 64, CV_64FC1, cv::Scalar(0.5));
  const cv::Mat bgra(64, 64, CV_8UC4, cv::Scalar::all(50));
  const cv::Mat bgrF(64, 64, CV_32FC3, cv::Scalar(0.1, 0.5, 0.9));
  // (block, port, image): the message names the port and the type.
  const std::vector<std::tuple<std::string, std::string, cv::Mat>> cases = {
      {"Filter/GuidedFilter", "image", g16},
      {"Filter/GuidedFilter", "image", bgra},  // guides itself: 1 or 3 channels
      {"Filter/DomainTransform", "image", f64},
      {"Filter/RollingGuidance", "image", bgra},
      {"Filter/RollingGuidance", "image", g16},
      {"Filter/FastGlobalSmoother", "image", f64},
      {"Filter/FastGlobalSmoother", "image", bgrF},  // guides itself: 8-bit
      {"Filter/WeightedMedian", "image", g16},
      {"Filter/WeightedMedian", "image", bgrF},  // weights itself: 8-bit
      {"Segmentation/NiblackThreshold", "image", bgr},
      {"Segmentation/Superpixels", "image", g16},
      {"Segmentation/GraphSegmentation", "image", bgra},
      {"Segmentation/GraphSegmentation", "image", f64},
      {"Morphology/Thinning", "image", bgr},
      {"Edges/FastLineDetector", "image", bgr},
  };
  for (const auto& [type, port, img] : cases) {
    Harness h(type);
    h.input(port, img);
    SCOPED_TRACE(type + " on " + cv::typeToString(img.type()));
    expectRefusal(h, "input '" + port + "'");
    EXPECT_TRUE(contains(h.error(), cv::typeToString(img.type()))) << h.error();
  }
  for (const char* type : {"Filter/GuidedFilter", "Segmentation/Superpixels", "Morphology/Thinning"}) {
    Harness e(type);
    e.input("image", cv::Mat());
    SCOPED_TRACE(type);
    expectRefusal(e, "input 'image' is empty");
  }
  Harness u("Filter/DomainTransform");  // the image is required
  expectRefusal(u, "required input 'image' (image) is not linked");
}

TEST(Ximgproc, RefusesBadSecondInputsNamingThePort) {
  const cv::Mat bgr = crop("fruits.jpg", 0, 0, 64);
  const cv::Mat g = gray(bgr);
  const cv::Mat big = crop("fruits.jpg", 0, 0, 80);
  {
    Harness h("Filter/GuidedFilter");
    h.input("image", bgr).input("guide", big);
    expectRefusal(h, "inputs 'guide' (80x80 CV_8UC3) and 'image' (64x64 CV_8UC3) must have the same size");
  }
  {
    Harness h("Filter/GuidedFilter");
    h.input("image", bgr).input("guide", cv::Mat(64, 64, CV_8UC4, cv::Scalar::all(1)));
    expectRefusal(h, "input 'guide' must have 1 or 3 channels, got 64x64 CV_8UC4");
  }
  {
    Harness h("Filter/DomainTransform");
    h.input("image", bgr).input("guide", cv::Mat(64, 64, CV_16UC1, cv::Scalar(1)));
    expectRefusal(h, "input 'guide' must be 8-bit or 32-bit float");
  }
  {
    Harness h("Filter/FastGlobalSmoother");
    h.input("image", toFloat(bgr)).input("guide", toFloat(bgr));
    expectRefusal(h, "input 'guide' must be 8-bit, got CV_32FC3");
  }
  {  // joint required
    Harness h("Filter/JointBilateral");
    h.input("image", bgr);
    expectRefusal(h, "required input 'joint' (image) is not linked");
  }
  {
    Harness h("Filter/JointBilateral");
    h.input("image", bgr).input("joint", toFloat(bgr));
    expectRefusal(h, "input 'joint' (64x64 CV_32FC3) must have the depth of input 'image' (64x64 CV_8UC3)");
  }
  {
    Harness h("Filter/JointBilateral");
    h.input("image", bgr).input("joint", big);
    expectRefusal(h, "inputs 'joint' (80x80 CV_8UC3) and 'image' (64x64 CV_8UC3) must have the same size");
  }
  {
    Harness h("Filter/WeightedMedian");
    h.input("image", g).input("mask", cv::Mat(64, 64, CV_8UC3, cv::Scalar::all(1)));
    expectRefusal(h, "input 'mask' must be an 8-bit single-channel mask, got CV_8UC3");
  }
  {
    Harness h("Filter/WeightedMedian");
    h.input("image", toFloat(g)).input("joint", toFloat(g));
    expectRefusal(h, "input 'joint' must be 8-bit, got CV_32FC1");
  }
  {  // parameters the image is too small for
    Harness h("Segmentation/NiblackThreshold");
    h.set("block-size", std::int64_t{101}).input("image", g);
    expectRefusal(h, "'block-size' (101) is larger than input 'image' (64x64 CV_8UC1)");
    Harness s("Segmentation/Superpixels");
    s.set("region-size", std::int64_t{65}).input("image", bgr);
    expectRefusal(s, "'region-size' (65) is larger than input 'image' (64x64 CV_8UC3)");
  }
}

TEST(Ximgproc, ParametersAreRangeChecked) {
  EXPECT_THROW(Harness("Filter/GuidedFilter").set("radius", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Filter/GuidedFilter").set("eps", 0.0), ParamError);
  EXPECT_THROW(Harness("Filter/DomainTransform").setText("mode", "xx"), ParamError);
  EXPECT_THROW(Harness("Filter/DomainTransform").set("iterations", std::int64_t{11}), ParamError);
  EXPECT_THROW(Harness("Filter/RollingGuidance").set("diameter", std::int64_t{-2}), ParamError);
  EXPECT_THROW(Harness("Filter/FastGlobalSmoother").set("lambda-attenuation", 1.5), ParamError);
  EXPECT_THROW(Harness("Filter/JointBilateral").set("sigma-space", 0.0), ParamError);
  EXPECT_THROW(Harness("Filter/WeightedMedian").set("radius", std::int64_t{51}), ParamError);
  EXPECT_THROW(Harness("Filter/WeightedMedian").set("seed", std::int64_t{-1}), ParamError);
  EXPECT_THROW(Harness("Segmentation/NiblackThreshold").set("block-size", std::int64_t{30}), ParamError);  // even
  EXPECT_THROW(Harness("Segmentation/NiblackThreshold").set("k", 3.0), ParamError);
  EXPECT_THROW(Harness("Segmentation/Superpixels").setText("algorithm", "lsc"), ParamError);
  EXPECT_THROW(Harness("Segmentation/Superpixels").set("min-element-size", std::int64_t{101}), ParamError);
  EXPECT_THROW(Harness("Segmentation/GraphSegmentation").set("min-size", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Morphology/Thinning").setText("method", "lantuejoul"), ParamError);
  EXPECT_THROW(Harness("Edges/FastLineDetector").set("length-threshold", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Edges/FastLineDetector").set("canny-aperture", std::int64_t{4}), ParamError);  // 3, 5 or 7
  EXPECT_THROW(Harness("Edges/FastLineDetector").set("canny-aperture", std::int64_t{0}), ParamError);
}

// --- The demo net ------------------------------------------------------------------------------

// nets/superpixels.inet: fruits.jpg split into SLIC superpixels of about 20 pixels, their borders
// painted white over the photo and saved. The result makes sense: about area / 20^2
// superpixels (within a factor of 2), every label from 0 to count - 1 used, the borders a few
// percent of the image, and the saved image the photo except on the borders, which are white.
TEST(Ximgproc, SuperpixelsNetDrawsTheBordersOverThePhoto) {
  TempDir tmp;
  auto net = loadNet(sourceDir() + "/nets/superpixels.inet");
  ASSERT_TRUE(net);
  net->setParamText("save.path", tmp.file("superpixels.png"));
  Executor ex(*net);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);

  const cv::Mat in = sample("fruits.jpg");
  const cv::Mat out = cv::imread(tmp.file("superpixels.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(out.empty()) << "the net wrote no " << tmp.file("superpixels.png");
  ASSERT_EQ(out.size(), in.size());
  Block* sp = net->blockByName("superpixels");
  ASSERT_TRUE(sp);
  const cv::Mat labels = sp->output("labels").get<cv::Mat>();
  const cv::Mat contours = sp->output("contours").get<cv::Mat>();
  const auto count = static_cast<int>(sp->output("count").get<std::int64_t>());
  const int regionSize = static_cast<int>(sp->param<std::int64_t>("region-size"));
  const double expected = in.total() / double(regionSize * regionSize);
  EXPECT_GT(count, expected / 2);
  EXPECT_LT(count, expected * 2);

  ASSERT_EQ(labels.type(), CV_32SC1);
  ASSERT_EQ(labels.size(), in.size());
  std::vector<int> area(static_cast<std::size_t>(count), 0);
  for (int i = 0; i < static_cast<int>(labels.total()); ++i) {
    const int l = labels.at<int>(i);
    ASSERT_TRUE(l >= 0 && l < count) << "label " << l << " outside 0.." << count - 1;
    ++area[static_cast<std::size_t>(l)];
  }
  EXPECT_EQ(std::count(area.begin(), area.end(), 0), 0) << "unused labels";

  const double borderShare = cv::countNonZero(contours) / double(contours.total());
  EXPECT_GT(borderShare, 0.02);
  EXPECT_LT(borderShare, 0.25);
  // The border pixels are white, the others the photo's.
  cv::Mat want = in.clone();
  want.setTo(cv::Scalar::all(255), contours);
  EXPECT_TRUE(sameMat(out, want));
  std::cout << "superpixels.inet: " << count << " superpixels (area / region-size^2 = " << expected
            << "), borders " << 100 * borderShare << " % of the pixels\n";
}
