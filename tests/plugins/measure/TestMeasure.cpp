// The evaluators of the measure plug-in, each checked against the same computation in plain OpenCV.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "BlockHarness.h"
#include "KapurReference.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {

cv::Mat load(const char* name, int mode = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, mode);
  EXPECT_FALSE(m.empty()) << name;
  return m;
}

cv::Mat gray(const char* name) { return load(name, cv::IMREAD_GRAYSCALE); }

cv::Mat hist1d(const cv::Mat& img, int channel, int bins, float lo, float hi, const cv::Mat& mask = {}) {
  float range[] = {lo, hi};
  const float* ranges[] = {range};
  cv::Mat h;
  cv::calcHist(&img, 1, &channel, mask, h, 1, &bins, ranges, true, false);
  return h;
}

double entropyOf(const cv::Mat& hist) {
  double total = cv::sum(hist)[0], e = 0;
  for (int i = 0; i < hist.rows; ++i) {
    double p = hist.at<float>(i) / total;
    if (p > 0) e -= p * std::log2(p);
  }
  return e;
}

// The getMSSIM function of the OpenCV tutorial "Video Input with OpenCV and similarity measurement".
cv::Scalar tutorialMssim(const cv::Mat& i1, const cv::Mat& i2) {
  const double C1 = 6.5025, C2 = 58.5225;
  cv::Mat I1, I2;
  i1.convertTo(I1, CV_32F);
  i2.convertTo(I2, CV_32F);
  cv::Mat I2_2 = I2.mul(I2), I1_2 = I1.mul(I1), I1_I2 = I1.mul(I2);
  cv::Mat mu1, mu2;
  cv::GaussianBlur(I1, mu1, cv::Size(11, 11), 1.5);
  cv::GaussianBlur(I2, mu2, cv::Size(11, 11), 1.5);
  cv::Mat mu1_2 = mu1.mul(mu1), mu2_2 = mu2.mul(mu2), mu1_mu2 = mu1.mul(mu2);
  cv::Mat sigma1_2, sigma2_2, sigma12;
  cv::GaussianBlur(I1_2, sigma1_2, cv::Size(11, 11), 1.5);
  sigma1_2 -= mu1_2;
  cv::GaussianBlur(I2_2, sigma2_2, cv::Size(11, 11), 1.5);
  sigma2_2 -= mu2_2;
  cv::GaussianBlur(I1_I2, sigma12, cv::Size(11, 11), 1.5);
  sigma12 -= mu1_mu2;
  cv::Mat t1 = 2 * mu1_mu2 + C1, t2 = 2 * sigma12 + C2, t3 = t1.mul(t2);
  t1 = mu1_2 + mu2_2 + C1;
  t2 = sigma1_2 + sigma2_2 + C2;
  t1 = t1.mul(t2);
  cv::Mat ssim_map;
  cv::divide(t3, t1, ssim_map);
  return cv::mean(ssim_map);
}

cv::Mat noisy(const cv::Mat& m, double sigma) {
  cv::Mat noise(m.size(), CV_MAKETYPE(CV_16S, m.channels())), out;
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat wide;
  m.convertTo(wide, noise.type());
  wide += noise;
  wide.convertTo(out, m.type());
  return out;
}

}  // namespace

TEST(Measure, HistogramMatchesCalcHist) {
  cv::Mat bgr = load("fruits.jpg");
  cv::Mat mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
  cv::circle(mask, {bgr.cols / 2, bgr.rows / 2}, 100, 255, cv::FILLED);
  for (bool masked : {false, true})
    for (auto [channel, bins, lo, hi] : {std::tuple{0, 256, 0.0, 256.0}, {1, 32, 0.0, 256.0}, {2, 10, 50.0, 200.0}}) {
      Harness h("Measure/Histogram");
      h.set("channel", std::int64_t{channel}).set("bins", std::int64_t{bins}).set("low", lo).set("high", hi);
      h.input("image", bgr);
      if (masked) h.input("mask", mask);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want =
          hist1d(bgr, channel, bins, static_cast<float>(lo), static_cast<float>(hi), masked ? mask : cv::Mat());
      const cv::Mat& m = h.out<cv::Mat>("matrix");
      EXPECT_EQ(cv::norm(m, want, cv::NORM_INF), 0);
      const auto& hist = h.out<inet::Histogram>("histogram");
      ASSERT_EQ(hist.bins.size(), static_cast<std::size_t>(bins));
      EXPECT_EQ(hist.low, lo);
      EXPECT_EQ(hist.high, hi);
      for (int i = 0; i < bins; ++i) EXPECT_EQ(hist.bins[static_cast<std::size_t>(i)], want.at<float>(i));
      cv::Point maxLoc;
      cv::minMaxLoc(want, nullptr, nullptr, nullptr, &maxLoc);  // first maximum, as the block
      EXPECT_DOUBLE_EQ(h.number("mode"), lo + (maxLoc.y + 0.5) * (hi - lo) / bins);
    }
}

TEST(Measure, HistogramOfFloatAnd16BitImages) {
  cv::Mat f(64, 80, CV_32FC1), w(64, 80, CV_16UC1);
  cv::RNG rng(3);
  rng.fill(f, cv::RNG::UNIFORM, -1.0, 2.0);
  rng.fill(w, cv::RNG::UNIFORM, 0, 65536);
  for (auto [img, lo, hi] : {std::tuple{f, 0.0, 1.0}, {w, 0.0, 65536.0}}) {
    Harness h("Measure/Histogram");
    h.set("bins", std::int64_t{20}).set("low", lo).set("high", hi).input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(cv::norm(h.out<cv::Mat>("matrix"), hist1d(img, 0, 20, float(lo), float(hi)), cv::NORM_INF), 0);
  }
}

TEST(Measure, EntropyMatchesTheHistogramFormula) {
  for (const char* name : {"fruits.jpg", "baboon.jpg", "sudoku.png"}) {
    cv::Mat g = gray(name);
    Harness h("Measure/Entropy");
    h.input("image", g);
    ASSERT_TRUE(h.run()) << h.error();
    // Same sums in the same order: only the last bits may differ.
    EXPECT_NEAR(h.number("entropy"), entropyOf(hist1d(g, 0, 256, 0, 256)), 1e-12) << name;
  }
  // Known values: a flat image has none, a two-level half/half image has one bit.
  cv::Mat flat(40, 40, CV_8UC1, cv::Scalar(77)), halves(40, 40, CV_8UC1, cv::Scalar(0));
  halves.colRange(0, 20).setTo(200);
  for (auto [img, want] : {std::pair{flat, 0.0}, {halves, 1.0}}) {
    Harness h("Measure/Entropy");
    h.input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_DOUBLE_EQ(h.number("entropy"), want);
  }
  // With a mask only the left half counts: one level, no entropy.
  cv::Mat mask = cv::Mat::zeros(halves.size(), CV_8UC1);
  mask.colRange(0, 20).setTo(255);
  Harness h("Measure/Entropy");
  h.input("image", halves).input("mask", mask);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_DOUBLE_EQ(h.number("entropy"), 0.0);
}

TEST(Measure, HistogramEntropyMatchesTheFormula) {
  cv::Mat g = gray("building.jpg");
  cv::Mat want = hist1d(g, 0, 64, 0, 256);
  inet::Histogram hist;
  hist.bins.assign(want.begin<float>(), want.end<float>());
  Harness h("Measure/HistogramEntropy");
  h.input("histogram", hist);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_NEAR(h.number("entropy"), entropyOf(want), 1e-12);  // same formula; rounding only
  inet::Histogram uniform;
  uniform.bins.assign(16, 5.0);
  Harness u("Measure/HistogramEntropy");
  u.input("histogram", uniform);
  ASSERT_TRUE(u.run()) << u.error();
  EXPECT_DOUBLE_EQ(u.number("entropy"), 4.0);
}

TEST(Measure, MeanStdDevMatchesOpenCv) {
  cv::Mat bgr = load("baboon.jpg");
  cv::Mat mask;
  cv::threshold(gray("baboon.jpg"), mask, 100, 255, cv::THRESH_BINARY);
  for (bool masked : {false, true}) {
    Harness h("Measure/MeanStdDev");
    h.input("image", bgr);
    if (masked) h.input("mask", mask);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Scalar mean, dev;
    cv::meanStdDev(bgr, mean, dev, masked ? mask : cv::noArray());
    const auto& means = h.out<Numbers>("means");
    const auto& devs = h.out<Numbers>("stddevs");
    ASSERT_EQ(means.size(), 3u);
    ASSERT_EQ(devs.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(means[static_cast<std::size_t>(c)], mean[c]);
      EXPECT_EQ(devs[static_cast<std::size_t>(c)], dev[c]);
    }
    EXPECT_EQ(h.number("mean"), mean[0]);
    EXPECT_EQ(h.number("stddev"), dev[0]);
  }
}

TEST(Measure, CountNonZeroMatchesOpenCv) {
  cv::Mat bin;
  cv::threshold(gray("sudoku.png"), bin, 120, 255, cv::THRESH_BINARY);
  cv::Mat f;
  bin.convertTo(f, CV_32F);
  for (const cv::Mat& img : {bin, f}) {
    Harness h("Measure/CountNonZero");
    h.input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    int n = cv::countNonZero(img);
    EXPECT_EQ(h.number("count"), n);
    EXPECT_DOUBLE_EQ(h.number("ratio"), static_cast<double>(n) / static_cast<double>(img.total()));
  }
}

TEST(Measure, SharpnessIsTheVarianceOfTheLaplacian) {
  cv::Mat g = gray("building.jpg"), blurred;
  cv::GaussianBlur(g, blurred, cv::Size(9, 9), 3);
  double sharp = 0, soft = 0;
  for (int k : {1, 3, 5}) {
    for (const cv::Mat* img : {&g, &blurred}) {
      Harness h("Measure/Sharpness");
      h.set("ksize", std::int64_t{k}).input("image", *img);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat lap;
      cv::Laplacian(*img, lap, CV_64F, k);
      cv::Scalar mean, dev;
      cv::meanStdDev(lap, mean, dev);
      EXPECT_EQ(h.number("sharpness"), dev[0] * dev[0]);
      (img == &g ? sharp : soft) = h.number("sharpness");
    }
    EXPECT_GT(sharp, soft) << "blurring lowers the sharpness, ksize " << k;
  }
  auto b = BlockRegistry::global().create("Measure/Sharpness");
  EXPECT_THROW(b->setParam("ksize", std::int64_t{4}), ParamError) << "even apertures are refused";
  EXPECT_THROW(b->setParam("ksize", std::int64_t{33}), ParamError) << "cv::Laplacian allows at most 31";
}

TEST(Measure, ContrastMatchesOpenCv) {
  cv::Mat g = gray("fruits.jpg"), w, f;
  g.convertTo(w, CV_16U, 257);  // the same intensities in 16 bits
  g.convertTo(f, CV_32F, 1.0 / 255);
  cv::Scalar mean, dev;
  cv::meanStdDev(g, mean, dev);
  double lo, hi;
  cv::minMaxLoc(g, &lo, &hi);
  for (const cv::Mat& img : {g, w, f}) {
    Harness h("Measure/Contrast");
    h.input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    // The three depths hold the same normalised intensities; float rounding of 1/255 and the
    // 32-bit sums differ in the last digits only.
    EXPECT_NEAR(h.number("rms"), dev[0] / 255, 1e-6) << cv::typeToString(img.type());
    EXPECT_NEAR(h.number("michelson"), (hi - lo) / (hi + lo), 1e-6);
  }
  Harness h("Measure/Contrast");
  h.input("image", g);
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.number("rms"), dev[0] * (1.0 / 255)) << "8-bit: exactly the std dev over 255";
  Harness z("Measure/Contrast");
  z.input("image", cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)));
  ASSERT_TRUE(z.run());
  EXPECT_EQ(z.number("michelson"), 0.0);
  EXPECT_EQ(z.number("rms"), 0.0);
}

TEST(Measure, CountItemsCountsEveryListType) {
  struct Case {
    Value v;
    std::size_t n;
  };
  std::vector<Case> cases = {
      {Value::make(type::Contours, Contours(3)), 3}, {Value::make(type::KeyPoints, KeyPoints(5)), 5},
      {Value::make(type::Rects, Rects(2)), 2},       {Value::make(type::RotatedRects, RotatedRects(4)), 4},
      {Value::make(type::Points2D, Points2D(7)), 7}, {Value::make(type::Circles, Circles(1)), 1},
      {Value::make(type::Segments, Segments(6)), 6}, {Value::make(type::Matches, Matches(9)), 9},
      {Value::make(type::Numbers, Numbers(0)), 0},
  };
  for (const auto& c : cases) {
    Harness h("Measure/CountItems");
    h.inputValue("items", c.v);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("count"), static_cast<double>(c.n)) << c.v.type();
  }
  Harness h("Measure/CountItems");
  h.input("items", 3.0, type::Double);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'items' must be a list")) << h.error();
}

TEST(Measure, PsnrMatchesOpenCv) {
  cv::Mat bgr = load("fruits.jpg");
  cv::Mat noisy1 = noisy(bgr, 10);
  cv::Mat g = gray("fruits.jpg"), g16;
  g.convertTo(g16, CV_16U, 256);
  cv::Mat n16 = noisy(g16, 500);
  for (auto [a, b, peak] : {std::tuple{bgr, noisy1, 255.0}, {g16, n16, 65535.0}, {bgr, bgr, 255.0}}) {
    Harness h("Measure/PSNR");
    h.set("peak", peak).input("image", a).input("reference", b);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("psnr"), cv::PSNR(a, b, peak));
  }
}

TEST(Measure, SsimIsOneForIdenticalImagesAndMatchesTheTutorial) {
  cv::Mat bgr = load("baboon.jpg");
  Harness same("Measure/SSIM");
  same.input("image", bgr).input("reference", bgr);
  ASSERT_TRUE(same.run()) << same.error();
  // Numerator and denominator are rounded differently in float: equal to about 1e-7.
  EXPECT_NEAR(same.number("ssim"), 1.0, 1e-6);
  std::vector<cv::Mat> refs;
  cv::split(bgr, refs);
  for (double sigma : {5.0, 20.0, 60.0}) {
    cv::Mat n = noisy(bgr, sigma);
    Harness h("Measure/SSIM");
    h.input("image", n).input("reference", bgr);
    ASSERT_TRUE(h.run()) << h.error();
    // The tutorial's function on each channel alone (on 3 channels its "+ C1" reaches only
    // channel 0). Both compute in float, with the constants added in a different order:
    // they agree to float precision.
    std::vector<cv::Mat> ns;
    cv::split(n, ns);
    const auto& per = h.out<Numbers>("channels");
    ASSERT_EQ(per.size(), 3u);
    double sum = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      double want = tutorialMssim(ns[c], refs[c])[0];
      EXPECT_NEAR(per[c], want, 1e-6) << sigma;
      sum += want;
    }
    EXPECT_NEAR(h.number("ssim"), sum / 3, 1e-6);
    EXPECT_LT(h.number("ssim"), 0.999);
  }
  cv::Mat g = gray("baboon.jpg"), gn = noisy(g, 20);
  Harness h("Measure/SSIM");
  h.input("image", gn).input("reference", g);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_NEAR(h.number("ssim"), tutorialMssim(gn, g)[0], 1e-6);
}

TEST(Measure, BetweenClassVarianceIsMaximalAtOtsusThreshold) {
  std::vector<cv::Mat> images;
  for (const char* name : {"fruits.jpg", "sudoku.png", "baboon.jpg", "building.jpg", "pic1.png", "smarties.png"})
    images.push_back(gray(name));
  cv::Mat twoLevels(50, 60, CV_8UC1, cv::Scalar(40));
  twoLevels.rowRange(0, 20).setTo(180);
  images.push_back(twoLevels);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const cv::Mat& g = images[k];
    Harness h("Measure/BetweenClassVariance");
    h.input("image", g);
    // Direct formula from the class sizes and sums, for comparison with the recurrence.
    cv::Mat hist = hist1d(g, 0, 256, 0, 256);
    double total = static_cast<double>(g.total());
    std::vector<double> sigma(256);
    for (int t = 0; t < 256; ++t) {
      h.set("t", std::int64_t{t});
      ASSERT_TRUE(h.run()) << h.error();
      sigma[static_cast<std::size_t>(t)] = h.number("variance");
      double n0 = 0, s0 = 0, n1 = 0, s1 = 0;
      for (int i = 0; i < 256; ++i)
        (i <= t ? n0 : n1) += hist.at<float>(i), (i <= t ? s0 : s1) += i * double(hist.at<float>(i));
      double direct = n0 > 0 && n1 > 0 ? (n0 / total) * (n1 / total) * std::pow(s0 / n0 - s1 / n1, 2) : 0;
      // The recurrence accumulates rounding over t steps; relative 1e-9 is far above it. It
      // skips classes below FLT_EPSILON of the image, so tiny classes are 0 there.
      if (std::min(n0, n1) / total >= 1e-6) {
        EXPECT_NEAR(sigma[static_cast<std::size_t>(t)], direct, 1e-9 * direct + 1e-12) << k << " t " << t;
      }
    }
    cv::Mat bin;
    double otsu = cv::threshold(g, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    auto best = std::max_element(sigma.begin(), sigma.end()) - sigma.begin();
    EXPECT_EQ(static_cast<double>(best), otsu) << "image " << k;
  }
}

// The use the block is made for: a feedback loop that maximises it over t finds Otsu's level.
TEST(Measure, BetweenClassVarianceInAFeedbackLoopFindsOtsusThreshold) {
  for (const char* name : {"fruits.jpg", "sudoku.png", "smarties.png"}) {
    cv::Mat g = gray(name);
    Harness h("Measure/BetweenClassVariance");
    h.input("image", g);
    Net& net = h.net();
    int id = h.block().id();
    int eval = net.addBlock("Test/Pass", "eval");
    link(net, id, "variance", eval, "in");
    FeedbackRule r;
    r.block = id;
    r.objective = Objective::Maximize;
    r.strategy = Strategy::Sweep;
    r.params = {{"t", 0, 255, 1, {}, 0}};
    r.maxIterations = 300;
    ASSERT_EQ(net.setFeedback(r), "");
    link(net, eval, "out", id, FeedbackInput, true);
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_EQ(h.result().feedback.size(), 1u);
    const FeedbackResult& fb = h.result().feedback[0];
    cv::Mat bin;
    double otsu = cv::threshold(g, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    ASSERT_EQ(fb.chosen.size(), 1u);
    EXPECT_EQ(fb.chosen[0], otsu) << name << ": " << fb.message;
    EXPECT_EQ(h.block().param<int>("t"), static_cast<int>(otsu));
  }
}

TEST(Measure, KapurEntropyEqualsItsDefinition) {
  // Every level equally often: H(t) = log2(t + 1) + log2(255 - t), largest (14 bits) at 127.
  cv::Mat ramp(64, 256, CV_8UC1);
  for (int y = 0; y < ramp.rows; ++y)
    for (int x = 0; x < ramp.cols; ++x) ramp.at<uchar>(y, x) = static_cast<uchar>(x);
  Harness u("Measure/KapurEntropy");
  u.input("image", ramp);
  for (int t : {0, 10, 127, 200, 254}) {
    u.set("t", std::int64_t{t});
    ASSERT_TRUE(u.run()) << u.error();
    EXPECT_NEAR(u.number("entropy"), std::log2(t + 1.0) + std::log2(255.0 - t), 1e-12) << t;
  }
  u.set("t", std::int64_t{255});
  ASSERT_TRUE(u.run());
  EXPECT_EQ(u.number("entropy"), 0) << "one class is empty";

  for (const char* name : {"fruits.jpg", "sudoku.png", "baboon.jpg", "smarties.png"}) {
    const cv::Mat g = gray(name);
    Harness h("Measure/KapurEntropy");
    h.input("image", g);
    for (int t = 0; t < 256; t += 5) {
      h.set("t", std::int64_t{t});
      ASSERT_TRUE(h.run()) << h.error();
      EXPECT_NEAR(h.number("entropy"), kapurReference(g, t), 1e-9) << name << " t " << t;
    }
    // The threshold input wins over the parameter (rounded down).
    h.input("t", 99.7, type::Double);
    ASSERT_TRUE(h.run());
    EXPECT_NEAR(h.number("entropy"), kapurReference(g, 99), 1e-9) << name;
  }
}

TEST(Measure, BadInputsAreRefusedWithTheirPort) {
  cv::Mat bgr = load("fruits.jpg"), g = gray("fruits.jpg");
  cv::Mat small(10, 10, CV_8UC1, cv::Scalar(1)), empty;
  cv::Mat mask16(g.size(), CV_16UC1, cv::Scalar(1)), zeroMask = cv::Mat::zeros(g.size(), CV_8UC1);
  cv::Mat s8(g.size(), CV_8SC1, cv::Scalar(1));
  struct Case {
    const char* type;
    std::vector<std::pair<const char*, cv::Mat>> inputs;
    std::string message;
  };
  std::vector<Case> cases = {
      {"Measure/Histogram", {{"image", empty}}, "input 'image' is empty"},
      {"Measure/Histogram", {{"image", s8}}, "input 'image' must be 8-bit, 16-bit unsigned or 32-bit float"},
      {"Measure/Histogram", {{"image", g}, {"mask", small}}, "input 'mask' is 10x10 but the image is"},
      {"Measure/Histogram", {{"image", g}, {"mask", mask16}}, "input 'mask' must be an 8-bit single-channel mask"},
      {"Measure/Entropy", {{"image", bgr}}, "input 'image' must be 8-bit single-channel, got CV_8UC3"},
      {"Measure/Entropy", {{"image", g}, {"mask", zeroMask}}, "input 'mask' selects no pixels"},
      {"Measure/MeanStdDev", {{"image", empty}}, "input 'image' is empty"},
      {"Measure/MeanStdDev", {{"image", bgr}, {"mask", small}}, "input 'mask' is 10x10"},
      {"Measure/CountNonZero", {{"image", bgr}}, "input 'image' must be single-channel, got CV_8UC3"},
      {"Measure/Sharpness", {{"image", bgr}}, "input 'image' must be single-channel"},
      {"Measure/Sharpness", {{"image", empty}}, "input 'image' is empty"},
      {"Measure/Contrast", {{"image", bgr}}, "input 'image' must be single-channel"},
      {"Measure/Contrast", {{"image", s8}}, "input 'image' must be 8-bit, 16-bit unsigned or float"},
      {"Measure/PSNR", {{"image", g}, {"reference", small}}, "inputs 'image' and 'reference' must have the same size"},
      {"Measure/PSNR", {{"image", g}, {"reference", bgr}}, "must have the same size and type"},
      {"Measure/PSNR", {{"image", g}, {"reference", empty}}, "input 'reference' is empty"},
      {"Measure/SSIM", {{"image", g}, {"reference", small}}, "inputs 'image' and 'reference' must have the same size"},
      {"Measure/SSIM", {{"image", empty}, {"reference", g}}, "input 'image' is empty"},
      {"Measure/BetweenClassVariance", {{"image", bgr}}, "input 'image' must be 8-bit single-channel, got CV_8UC3"},
      {"Measure/BetweenClassVariance", {{"image", empty}}, "input 'image' is empty"},
      {"Measure/KapurEntropy", {{"image", bgr}}, "input 'image' must be 8-bit single-channel, got CV_8UC3"},
      {"Measure/KapurEntropy", {{"image", empty}}, "input 'image' is empty"},
  };
  for (const auto& c : cases) {
    Harness h(c.type);
    for (const auto& [port, m] : c.inputs) h.input(port, m);
    EXPECT_FALSE(h.run()) << c.type;
    EXPECT_TRUE(contains(h.error(), c.message)) << c.type << ": " << h.error();
  }
  Harness kt("Measure/KapurEntropy");
  kt.input("image", g).input("t", 300.0, type::Double);
  EXPECT_FALSE(kt.run());
  EXPECT_TRUE(contains(kt.error(), "input 't' is 300")) << kt.error();
  // Parameters that contradict the input.
  Harness ch("Measure/Histogram");
  ch.set("channel", std::int64_t{1}).input("image", g);
  EXPECT_FALSE(ch.run());
  EXPECT_TRUE(contains(ch.error(), "parameter 'channel' is 1 but input 'image' has 1 channel(s)")) << ch.error();
  Harness range("Measure/Histogram");
  range.set("low", 100.0).set("high", 100.0).input("image", g);
  EXPECT_FALSE(range.run());
  EXPECT_TRUE(contains(range.error(), "parameter 'high'")) << range.error();
  Harness eh("Measure/HistogramEntropy");
  eh.input("histogram", inet::Histogram{});
  EXPECT_FALSE(eh.run());
  EXPECT_TRUE(contains(eh.error(), "input 'histogram' has no bins")) << eh.error();
  inet::Histogram zeros;
  zeros.bins.assign(4, 0.0);
  Harness ez("Measure/HistogramEntropy");
  ez.input("histogram", zeros);
  EXPECT_FALSE(ez.run());
  EXPECT_TRUE(contains(ez.error(), "is empty (all bins are 0)")) << ez.error();
}
