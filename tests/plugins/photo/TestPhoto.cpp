// The photo blocks against the same calls to plain OpenCV (photo and xphoto modules), their
// refusals of bad input, and the demo net nets/photo-restore.inet.
//
// Every comparison is exact (cv::norm(..., NORM_INF) == 0): the blocks make the very call the
// test makes, on the same input with the same parameters, and none of these OpenCV functions
// is randomised or depends on the thread count. The slow calls (non-local means, FSR, shift-map,
// stylization, decolor) run on 128x128 or smaller crops.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Lists.h"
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

/// A 128x128 (or `side` x `side`) crop of a sample, copied.
cv::Mat crop(const std::string& name, int x, int y, int side = 128, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = sample(name, flags);
  return m(cv::Rect(x, y, side, side)).clone();
}

/// `img` plus Gaussian noise of standard deviation `sigma` gray levels, from a fixed seed.
cv::Mat noisy(const cv::Mat& img, double sigma, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(img.size(), CV_MAKETYPE(CV_16S, img.channels()));
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat wide, out;
  img.convertTo(wide, noise.type());
  wide += noise;
  wide.convertTo(out, img.type());
  return out;
}

/// A mask of the given size: a filled circle and two scratches, 255 inside, 0 outside.
cv::Mat scratches(cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
  cv::circle(m, {size.width / 3, size.height / 3}, size.width / 12, cv::Scalar(255), cv::FILLED);
  cv::line(m, {5, size.height - 10}, {size.width - 5, 10}, cv::Scalar(255), 3);
  cv::line(m, {size.width / 2, 5}, {size.width / 2 + 10, size.height - 5}, cv::Scalar(255), 2);
  return m;
}

/// `img` with the pixels `mask` marks painted over in white (what an inpainting removes).
cv::Mat damaged(const cv::Mat& img, const cv::Mat& mask) {
  cv::Mat out = img.clone();
  out.setTo(cv::Scalar::all(255), mask);
  return out;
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

Value imageList(const std::vector<cv::Mat>& images) {
  std::vector<Value> items;
  for (const cv::Mat& m : images) items.push_back(Value::make<cv::Mat>(type::Image, m));
  return makeList(type::Image, std::move(items));
}

/// Three exposures of one scene: the image scaled by 0.35, 1 and 2.5 (saturating).
std::vector<cv::Mat> exposures(const cv::Mat& img) {
  std::vector<cv::Mat> out;
  for (double s : {0.35, 1.0, 2.5}) {
    cv::Mat e;
    img.convertTo(e, -1, s);
    out.push_back(e);
  }
  return out;
}

double laplacianVariance(const cv::Mat& bgr) {
  cv::Mat gray, lap;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::Laplacian(gray, lap, CV_64F);
  cv::Scalar mean, sd;
  cv::meanStdDev(lap, mean, sd);
  return sd[0] * sd[0];
}

/// Runs `h` expecting a refusal whose message contains `part`.
void expectRefusal(Harness& h, const std::string& part) {
  ASSERT_FALSE(h.run()) << "ran although it should refuse (" << part << ")";
  EXPECT_TRUE(contains(h.error(), part)) << h.error();
}

}  // namespace

// --- Denoising ---------------------------------------------------------------------------------

TEST(Photo, DenoiseMatchesFastNlMeansDenoising) {
  const cv::Mat in = noisy(crop("fruits.jpg", 200, 150, 128, cv::IMREAD_GRAYSCALE), 12, 7);
  for (auto [hh, tw, sw] : {std::tuple{3.0, 7, 21}, {12.0, 5, 11}, {25.0, 9, 15}}) {
    Harness h("Photo/Denoise");
    h.set("h", hh).set("template-window", std::int64_t{tw}).set("search-window", std::int64_t{sw}).input("image", in);
    cv::Mat want;
    cv::fastNlMeansDenoising(in, want, static_cast<float>(hh), tw, sw);
    EXPECT_TRUE(sameMat(runFor(h), want)) << hh << " " << tw << " " << sw;
  }
}

TEST(Photo, DenoiseColorMatchesFastNlMeansDenoisingColored) {
  const cv::Mat in = noisy(crop("baboon.jpg", 300, 100), 15, 11);
  for (auto [hh, hc, tw, sw] : {std::tuple{3.0, 3.0, 7, 21}, {10.0, 20.0, 5, 11}}) {
    Harness h("Photo/DenoiseColor");
    h.set("h", hh).set("h-color", hc).set("template-window", std::int64_t{tw}).set("search-window", std::int64_t{sw});
    h.input("image", in);
    cv::Mat want;
    cv::fastNlMeansDenoisingColored(in, want, static_cast<float>(hh), static_cast<float>(hc), tw, sw);
    EXPECT_TRUE(sameMat(runFor(h), want)) << hh << " " << hc;
  }
}

TEST(Photo, DenoiseParametersAreRangeChecked) {
  Harness h("Photo/Denoise");
  EXPECT_THROW(h.set("h", 0.0), ParamError);                            // below 0.1
  EXPECT_THROW(h.set("template-window", std::int64_t{6}), ParamError);  // even
  EXPECT_THROW(h.set("search-window", std::int64_t{67}), ParamError);   // above 65
  Harness c("Photo/DenoiseColor");
  EXPECT_THROW(c.set("h-color", 101.0), ParamError);
}

// --- Inpainting and cloning --------------------------------------------------------------------

TEST(Photo, InpaintMatchesTeleaAndNavierStokes) {
  const cv::Mat bgr = sample("fruits.jpg");
  const cv::Mat mask = scratches(bgr.size());
  cv::Mat gray, gray16, grayF;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray16, CV_16U, 256);
  gray.convertTo(grayF, CV_32F, 1 / 255.0);
  for (const cv::Mat& img : {bgr, gray, gray16, grayF})
    for (auto [method, flag, radius] : {std::tuple{"telea", cv::INPAINT_TELEA, 3.0}, {"navier-stokes", cv::INPAINT_NS, 5.0}}) {
      const cv::Mat in = damaged(img, mask);
      Harness h("Photo/Inpaint");
      h.setText("method", method).set("radius", radius).input("image", in).input("mask", mask);
      cv::Mat want;
      cv::inpaint(in, mask, want, radius, flag);
      const cv::Mat got = runFor(h);
      EXPECT_TRUE(sameMat(got, want)) << method << " " << cv::typeToString(img.type());
      // Only the masked pixels change.
      cv::Mat outside;
      cv::compare(got, in, outside, cv::CMP_NE);
      if (outside.channels() > 1) cv::cvtColor(outside, outside, cv::COLOR_BGR2GRAY);
      EXPECT_EQ(cv::countNonZero(outside & (mask == 0)), 0) << method;
    }
}

TEST(Photo, InpaintFSRMatchesXphotoWithTheMaskInverted) {
  const cv::Mat bgr = crop("baboon.jpg", 200, 200, 96);
  const cv::Mat lines = scratches(bgr.size());  // non-zero = to fill
  cv::Mat spot = cv::Mat::zeros(bgr.size(), CV_8UC1);  // FSR_BEST takes seconds on the scratches
  cv::circle(spot, {40, 50}, 4, cv::Scalar(255), cv::FILLED);
  cv::Mat gray, lab;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, lab, cv::COLOR_BGR2Lab);
  for (auto [img, mask, method, algorithm] :
       {std::tuple{bgr, lines, "fsr-fast", int{cv::xphoto::INPAINT_FSR_FAST}},
        {gray, lines, "fsr-fast", int{cv::xphoto::INPAINT_FSR_FAST}},
        {bgr, spot, "fsr-best", int{cv::xphoto::INPAINT_FSR_BEST}},
        {lab, lines, "shiftmap", int{cv::xphoto::INPAINT_SHIFTMAP}}}) {
    const cv::Mat in = damaged(img, mask);
    Harness h("Photo/InpaintFSR");
    h.setText("method", method).input("image", in).input("mask", mask);
    cv::Mat want;
    cv::xphoto::inpaint(in, mask == 0, want, algorithm);  // xphoto's convention: non-zero = known
    const cv::Mat got = runFor(h);
    EXPECT_TRUE(sameMat(got, want)) << method << " " << cv::typeToString(img.type());
    // The white marks are filled: the masked area is no longer white.
    EXPECT_LT(cv::mean(got, mask)[0], 250) << method;
  }
}

TEST(Photo, SeamlessCloneMatchesEachModeAndPlacement) {
  const cv::Mat src = crop("baboon.jpg", 150, 100, 120);
  const cv::Mat dst = sample("fruits.jpg");
  cv::Mat mask = cv::Mat::zeros(src.size(), CV_8UC1);
  cv::ellipse(mask, {60, 60}, {45, 35}, 20, 0, 360, cv::Scalar(255), cv::FILLED);
  const cv::Rect box = cv::boundingRect(mask);
  for (auto [mode, flag] : {std::pair{"normal", cv::NORMAL_CLONE}, {"mixed", cv::MIXED_CLONE},
                            {"monochrome", cv::MONOCHROME_TRANSFER}})
    for (cv::Point p : {cv::Point(-1, -1), cv::Point(300, 200),
                        // the region just fits at the top-left corner
                        cv::Point(box.width / 2, box.height / 2)}) {
      Harness h("Photo/SeamlessClone");
      h.setText("mode", mode).set("center-x", std::int64_t{p.x}).set("center-y", std::int64_t{p.y});
      h.input("source", src).input("destination", dst).input("mask", mask);
      const cv::Point centre(p.x < 0 ? dst.cols / 2 : p.x, p.y < 0 ? dst.rows / 2 : p.y);
      cv::Mat want;
      cv::seamlessClone(src, dst, mask, centre, want, flag);
      const cv::Mat got = runFor(h);
      EXPECT_TRUE(sameMat(got, want)) << mode << " at " << p;
      EXPECT_GT(cv::norm(got, dst, cv::NORM_INF), 0) << mode << " pasted nothing";
    }
}

// --- Non-photorealistic rendering --------------------------------------------------------------

TEST(Photo, DetailEnhanceMatches) {
  const cv::Mat in = sample("fruits.jpg");
  for (auto [s, r] : {std::pair{10.0, 0.15}, {50.0, 0.5}}) {
    Harness h("Photo/DetailEnhance");
    h.set("sigma-s", s).set("sigma-r", r).input("image", in);
    cv::Mat want;
    cv::detailEnhance(in, want, static_cast<float>(s), static_cast<float>(r));
    EXPECT_TRUE(sameMat(runFor(h), want)) << s << " " << r;
  }
}

TEST(Photo, EdgePreservingFilterMatchesBothFilters) {
  const cv::Mat in = sample("fruits.jpg");
  for (auto [filter, flag, s, r] :
       {std::tuple{"recursive", int{cv::RECURS_FILTER}, 60.0, 0.4}, {"normalized", int{cv::NORMCONV_FILTER}, 30.0, 0.2}}) {
    Harness h("Photo/EdgePreservingFilter");
    h.setText("filter", filter).set("sigma-s", s).set("sigma-r", r).input("image", in);
    cv::Mat want;
    cv::edgePreservingFilter(in, want, flag, static_cast<float>(s), static_cast<float>(r));
    EXPECT_TRUE(sameMat(runFor(h), want)) << filter;
  }
}

TEST(Photo, StylizationMatches) {
  const cv::Mat in = crop("fruits.jpg", 100, 100);
  for (auto [s, r] : {std::pair{60.0, 0.45}, {20.0, 0.1}}) {
    Harness h("Photo/Stylization");
    h.set("sigma-s", s).set("sigma-r", r).input("image", in);
    cv::Mat want;
    cv::stylization(in, want, static_cast<float>(s), static_cast<float>(r));
    EXPECT_TRUE(sameMat(runFor(h), want)) << s << " " << r;
  }
}

TEST(Photo, PencilSketchMatchesBothOutputs) {
  const cv::Mat in = crop("baboon.jpg", 100, 100);
  for (auto [s, r, shade] : {std::tuple{60.0, 0.07, 0.02}, {30.0, 0.2, 0.08}}) {
    Harness h("Photo/PencilSketch");
    h.set("sigma-s", s).set("sigma-r", r).set("shade-factor", shade).input("image", in);
    cv::Mat gray, color;
    cv::pencilSketch(in, gray, color, static_cast<float>(s), static_cast<float>(r), static_cast<float>(shade));
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("gray"), gray)) << s;
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("color"), color)) << s;
    EXPECT_EQ(h.out<cv::Mat>("gray").type(), CV_8UC1);
  }
}

TEST(Photo, DecolorMatchesBothOutputs) {
  const cv::Mat in = crop("fruits.jpg", 250, 200);
  Harness h("Photo/Decolor");
  h.input("image", in);
  cv::Mat gray, boost;
  cv::decolor(in, gray, boost);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("gray"), gray));
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("color-boost"), boost));
}

TEST(Photo, OilPaintingMatchesColorAndGray) {
  const cv::Mat bgr = crop("fruits.jpg", 100, 100, 160);
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  for (const cv::Mat& in : {bgr, gray})
    for (auto [size, ratio] : {std::pair{10, 1}, {4, 20}}) {
      Harness h("Photo/OilPainting");
      h.set("size", std::int64_t{size}).set("dyn-ratio", std::int64_t{ratio}).input("image", in);
      cv::Mat want;
      cv::xphoto::oilPainting(in, want, size, ratio);
      EXPECT_TRUE(sameMat(runFor(h), want)) << cv::typeToString(in.type()) << " " << size << " " << ratio;
    }
}

// --- Exposure, tone and colour -----------------------------------------------------------------

TEST(Photo, ExposureFusionMatchesMergeMertens) {
  const std::vector<cv::Mat> ex = exposures(sample("fruits.jpg"));
  for (auto [wc, ws, we] : {std::tuple{1.0, 1.0, 0.0}, {0.5, 2.0, 1.0}}) {
    Harness h("Photo/ExposureFusion");
    h.set("contrast-weight", wc).set("saturation-weight", ws).set("exposure-weight", we);
    h.inputValue("images", imageList(ex));
    cv::Mat want, want8;
    cv::createMergeMertens(static_cast<float>(wc), static_cast<float>(ws), static_cast<float>(we))->process(ex, want);
    want.convertTo(want8, CV_8U, 255);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << wc << " " << ws << " " << we;
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image8"), want8));
    EXPECT_EQ(h.out<cv::Mat>("image").type(), CV_32FC3);
  }
  // One exposure is a valid (if dull) list.
  Harness one("Photo/ExposureFusion");
  one.inputValue("images", imageList({ex[1]}));
  cv::Mat want;
  cv::createMergeMertens()->process(std::vector<cv::Mat>{ex[1]}, want);
  EXPECT_TRUE(sameMat(runFor(one), want));
}

TEST(Photo, TonemapMatchesEachMethodOnTheFusedImage) {
  cv::Mat fused;
  cv::createMergeMertens()->process(exposures(sample("fruits.jpg")), fused);
  struct Case {
    const char* method;
    cv::Ptr<cv::Tonemap> op;
  };
  const Case cases[] = {
      {"linear", cv::createTonemap(2.2f)},
      {"drago", cv::createTonemapDrago(2.2f, 1.5f, 0.7f)},
      {"reinhard", cv::createTonemapReinhard(2.2f, 1.0f, 0.5f, 0.3f)},
      {"mantiuk", cv::createTonemapMantiuk(2.2f, 0.8f, 1.5f)},
  };
  for (const Case& c : cases) {
    Harness h("Photo/Tonemap");
    h.setText("method", c.method).set("gamma", 2.2).set("saturation", 1.5).set("bias", 0.7);
    h.set("intensity", 1.0).set("light-adaptation", 0.5).set("color-adaptation", 0.3).set("scale", 0.8);
    h.input("image", fused);
    cv::Mat want, want8;
    c.op->process(fused, want);
    want.convertTo(want8, CV_8U, 255);
    ASSERT_TRUE(h.run()) << c.method << ": " << h.error();
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << c.method;
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image8"), want8)) << c.method;
  }
}

TEST(Photo, WhiteBalanceMatchesEachMethod) {
  const cv::Mat in = sample("building.jpg");
  {
    Harness h("Photo/WhiteBalance");
    h.setText("method", "simple").set("p", 5.0).input("image", in);
    cv::Ptr<cv::xphoto::SimpleWB> wb = cv::xphoto::createSimpleWB();
    wb->setP(5.0f);
    cv::Mat want;
    wb->balanceWhite(in, want);
    EXPECT_TRUE(sameMat(runFor(h), want)) << "simple";
  }
  for (double t : {0.9, 0.3}) {
    Harness h("Photo/WhiteBalance");
    h.setText("method", "grayworld").set("saturation-threshold", t).input("image", in);
    cv::Ptr<cv::xphoto::GrayworldWB> wb = cv::xphoto::createGrayworldWB();
    wb->setSaturationThreshold(static_cast<float>(t));
    cv::Mat want;
    wb->balanceWhite(in, want);
    EXPECT_TRUE(sameMat(runFor(h), want)) << "grayworld " << t;
  }
  {
    Harness h("Photo/WhiteBalance");
    h.setText("method", "learning").set("learning-saturation-threshold", 0.9).set("histogram-bins", std::int64_t{32});
    h.input("image", in);
    cv::Ptr<cv::xphoto::LearningBasedWB> wb = cv::xphoto::createLearningBasedWB();
    wb->setSaturationThreshold(0.9f);
    wb->setHistBinNum(32);
    cv::Mat want;
    wb->balanceWhite(in, want);
    EXPECT_TRUE(sameMat(runFor(h), want)) << "learning";
  }
}

// --- Bad input ---------------------------------------------------------------------------------

TEST(Photo, RefusesWrongChannelsAndDepthNamingThePort) {
  const cv::Mat bgr(64, 64, CV_8UC3, cv::Scalar(10, 120, 240));
  const cv::Mat gray(64, 64, CV_8UC1, cv::Scalar(100));
  const cv::Mat bgrF(64, 64, CV_32FC3, cv::Scalar(0.1, 0.5, 0.9));
  const cv::Mat bgra(64, 64, CV_8UC4, cv::Scalar::all(50));
  // Each block on an input of the wrong type: the message names the port and the type.
  const std::vector<std::tuple<std::string, std::string, cv::Mat>> cases = {
      {"Photo/Denoise", "image", bgr},
      {"Photo/DenoiseColor", "image", gray},
      {"Photo/DenoiseColor", "image", bgrF},
      {"Photo/DetailEnhance", "image", gray},
      {"Photo/EdgePreservingFilter", "image", bgra},
      {"Photo/Stylization", "image", bgrF},
      {"Photo/PencilSketch", "image", gray},
      {"Photo/Decolor", "image", bgra},
      {"Photo/OilPainting", "image", bgrF},
      {"Photo/OilPainting", "image", bgra},
      {"Photo/WhiteBalance", "image", gray},
      {"Photo/Tonemap", "image", bgr},
  };
  for (const auto& [type, port, img] : cases) {
    Harness h(type);
    h.input(port, img);
    SCOPED_TRACE(type + " on " + cv::typeToString(img.type()));
    expectRefusal(h, "input '" + port + "'");
    EXPECT_TRUE(contains(h.error(), cv::typeToString(img.type()))) << h.error();
  }
  // An empty image.
  Harness e("Photo/Stylization");
  e.input("image", cv::Mat());
  expectRefusal(e, "input 'image' is empty");
  // Inpainting: 16-bit colour for cv::inpaint, 4 channels for FSR, 16-bit float for shift-map.
  cv::Mat bgr16;
  bgr.convertTo(bgr16, CV_16U);
  const cv::Mat mask = scratches(bgr.size());
  Harness i("Photo/Inpaint");
  i.input("image", bgr16).input("mask", mask);
  expectRefusal(i, "input 'image' must be 8-bit with 1 or 3 channels");
  Harness f("Photo/InpaintFSR");
  f.input("image", bgra).input("mask", mask);
  expectRefusal(f, "input 'image' must be 1 or 3 channels (gray or BGR) for FSR, got CV_8UC4");
  cv::Mat half;
  bgr.convertTo(half, CV_16F);
  Harness s("Photo/InpaintFSR");
  s.setText("method", "shiftmap").input("image", half).input("mask", mask);
  expectRefusal(s, "input 'image' must have depth");
  // Seamless cloning takes BGR only, at both images.
  Harness c("Photo/SeamlessClone");
  c.input("source", bgr).input("destination", gray).input("mask", mask);
  expectRefusal(c, "input 'destination' must be CV_8UC3");
}

TEST(Photo, InpaintBlocksRefuseAMissingOrBadMask) {
  const cv::Mat img = crop("fruits.jpg", 0, 0, 64);
  const cv::Mat good = scratches(img.size());
  for (const char* type : {"Photo/Inpaint", "Photo/InpaintFSR"}) {
    SCOPED_TRACE(type);
    {  // not linked
      Harness h(type);
      h.input("image", img);
      expectRefusal(h, "required input 'mask' (image) is not linked");
    }
    {  // linked but empty
      Harness h(type);
      h.input("image", img).input("mask", cv::Mat());
      expectRefusal(h, "input 'mask' is empty");
    }
    {  // wrong type
      cv::Mat three;
      cv::cvtColor(good, three, cv::COLOR_GRAY2BGR);
      Harness h(type);
      h.input("image", img).input("mask", three);
      expectRefusal(h, "input 'mask' must be CV_8UC1");
    }
    {  // wrong size
      cv::Mat big;
      cv::resize(good, big, {80, 64}, 0, 0, cv::INTER_NEAREST);
      Harness h(type);
      h.input("image", img).input("mask", big);
      expectRefusal(h, "inputs 'mask' (80x64 CV_8UC1) and 'image' (64x64 CV_8UC3) must have the same size");
    }
    {  // nothing to fill
      Harness h(type);
      h.input("image", img).input("mask", cv::Mat(cv::Mat::zeros(img.size(), CV_8UC1)));
      expectRefusal(h, "input 'mask' has no non-zero pixel: there is nothing to fill");
    }
    {  // nothing known
      Harness h(type);
      h.input("image", img).input("mask", cv::Mat(img.size(), CV_8UC1, cv::Scalar(1)));
      expectRefusal(h, "input 'mask' is non-zero everywhere");
    }
  }
}

TEST(Photo, SeamlessCloneRefusesBadMasksAndRegionsOutsideTheDestination) {
  const cv::Mat src = crop("baboon.jpg", 0, 0, 100);
  const cv::Mat dst = crop("fruits.jpg", 0, 0, 200);
  cv::Mat mask = cv::Mat::zeros(src.size(), CV_8UC1);
  cv::rectangle(mask, cv::Rect(20, 20, 60, 40), cv::Scalar(255), cv::FILLED);
  {  // 60x40 region centred at (25, 100): columns -5..54
    Harness h("Photo/SeamlessClone");
    h.set("center-x", std::int64_t{25}).set("center-y", std::int64_t{100});
    h.input("source", src).input("destination", dst).input("mask", mask);
    expectRefusal(h, "reaches outside input 'destination' (200x200 CV_8UC3): it would cover columns -5..54");
    EXPECT_TRUE(contains(h.error(), "'center-x'")) << h.error();
  }
  {  // ... and at (100, 185): rows 165..204
    Harness h("Photo/SeamlessClone");
    h.set("center-x", std::int64_t{100}).set("center-y", std::int64_t{185});
    h.input("source", src).input("destination", dst).input("mask", mask);
    expectRefusal(h, "rows 165..204");
  }
  {  // a mask marking only its outermost rows and columns, which OpenCV ignores
    cv::Mat frame = cv::Mat::zeros(src.size(), CV_8UC1);
    cv::rectangle(frame, cv::Rect(0, 0, src.cols, src.rows), cv::Scalar(255), 1);
    Harness h("Photo/SeamlessClone");
    h.input("source", src).input("destination", dst).input("mask", frame);
    expectRefusal(h, "input 'mask' has no non-zero pixel away from its outermost rows and columns");
  }
  {  // a region too thin for the Poisson solver (OpenCV throws std::length_error on it)
    cv::Mat thin = cv::Mat::zeros(src.size(), CV_8UC1);
    cv::line(thin, {20, 50}, {80, 50}, cv::Scalar(255), 1);
    Harness h("Photo/SeamlessClone");
    h.input("source", src).input("destination", dst).input("mask", thin);
    expectRefusal(h, "the non-zero pixels of input 'mask' span 61x1 pixels; seamless cloning needs a region of at least 3x3");
  }
  {  // a mask of another size than the source
    Harness h("Photo/SeamlessClone");
    h.input("source", src).input("destination", dst).input("mask", cv::Mat(dst.size(), CV_8UC1, cv::Scalar(255)));
    expectRefusal(h, "inputs 'mask' (200x200 CV_8UC1) and 'source' (100x100 CV_8UC3) must have the same size");
  }
  {  // no mask
    Harness h("Photo/SeamlessClone");
    h.input("source", src).input("destination", dst);
    expectRefusal(h, "required input 'mask' (image) is not linked");
  }
}

TEST(Photo, ExposureFusionRefusesEmptyListsAndMismatchedElements) {
  const cv::Mat a = crop("fruits.jpg", 0, 0, 64), b = crop("fruits.jpg", 64, 64, 64);
  const cv::Mat small = crop("fruits.jpg", 0, 0, 32);
  cv::Mat gray;
  cv::cvtColor(a, gray, cv::COLOR_BGR2GRAY);
  {
    Harness h("Photo/ExposureFusion");
    h.inputValue("images", imageList({}));
    expectRefusal(h, "input 'images' is an empty list");
  }
  {
    Harness h("Photo/ExposureFusion");
    h.inputValue("images", imageList({a, b, small}));
    expectRefusal(h, "input 'images[2]' is 32x32 but 'images[0]' is 64x64: all exposures must have the same size");
  }
  {
    Harness h("Photo/ExposureFusion");
    h.inputValue("images", imageList({a, gray}));
    expectRefusal(h, "input 'images[1]' must be an 8-bit BGR image (CV_8UC3), got 64x64 CV_8UC1");
  }
  {
    Harness h("Photo/ExposureFusion");
    h.inputValue("images", imageList({a, cv::Mat()}));
    expectRefusal(h, "input 'images[1]' is empty");
  }
}

TEST(Photo, TonemapRefusesConstantAndNonFiniteImages) {
  {
    Harness h("Photo/Tonemap");
    h.input("image", cv::Mat(32, 32, CV_32FC3, cv::Scalar::all(0.5)));
    expectRefusal(h, "input 'image' is constant");
  }
  cv::Mat f(32, 32, CV_32FC3, cv::Scalar(0.1f, 0.2f, 0.3f));
  f.at<cv::Vec3f>(5, 7)[1] = std::numeric_limits<float>::quiet_NaN();
  Harness h("Photo/Tonemap");
  h.input("image", f);
  expectRefusal(h, "input 'image' has a NaN or infinite value at pixel (7, 5)");
}

TEST(Photo, ParametersAreRangeChecked) {
  EXPECT_THROW(Harness("Photo/Inpaint").set("radius", 0.0), ParamError);
  EXPECT_THROW(Harness("Photo/InpaintFSR").setText("method", "telea"), ParamError);
  EXPECT_THROW(Harness("Photo/SeamlessClone").set("center-x", std::int64_t{-2}), ParamError);
  EXPECT_THROW(Harness("Photo/DetailEnhance").set("sigma-s", 201.0), ParamError);
  EXPECT_THROW(Harness("Photo/EdgePreservingFilter").set("sigma-r", 0.0), ParamError);
  EXPECT_THROW(Harness("Photo/PencilSketch").set("shade-factor", 0.2), ParamError);
  EXPECT_THROW(Harness("Photo/OilPainting").set("dyn-ratio", std::int64_t{128}), ParamError);
  EXPECT_THROW(Harness("Photo/ExposureFusion").set("exposure-weight", -1.0), ParamError);
  EXPECT_THROW(Harness("Photo/Tonemap").set("gamma", 0.0), ParamError);
  EXPECT_THROW(Harness("Photo/Tonemap").set("intensity", 9.0), ParamError);
  EXPECT_THROW(Harness("Photo/WhiteBalance").set("p", 50.0), ParamError);
  EXPECT_THROW(Harness("Photo/WhiteBalance").set("histogram-bins", std::int64_t{1}), ParamError);
}

// --- The demo net ------------------------------------------------------------------------------

// nets/photo-restore.inet: building.jpg denoised (DenoiseColor) and white-balanced (gray world
// over the nearly gray pixels), saved as PNG. The result is the restoration one expects: same
// size, changed, less noise (lower Laplacian variance), the colour cast of the nearly gray
// façade reduced, and still close to the photo (PSNR above 25 dB).
TEST(Photo, RestoreNetDenoisesAndBalancesThePhoto) {
  TempDir tmp;
  auto net = loadNet(sourceDir() + "/nets/photo-restore.inet");
  ASSERT_TRUE(net);
  net->setParamText("save.path", tmp.file("restored.png"));
  Executor ex(*net);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);

  const cv::Mat in = sample("building.jpg");
  const cv::Mat out = cv::imread(tmp.file("restored.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(out.empty()) << "the net wrote no " << tmp.file("restored.png");
  EXPECT_TRUE(sameMat(out, net->blockByName("balance")->output("image").get<cv::Mat>()));
  ASSERT_EQ(out.size(), in.size());
  ASSERT_EQ(out.type(), in.type());
  EXPECT_GT(cv::norm(out, in, cv::NORM_INF), 0) << "the net changed nothing";

  const double lapIn = laplacianVariance(in), lapOut = laplacianVariance(out);
  EXPECT_LT(lapOut, 0.9 * lapIn) << "noise not reduced";
  const double psnr = cv::PSNR(in, out);
  EXPECT_GT(psnr, 25) << "too far from the photo";

  // The cast: over the pixels of the photo that are nearly gray (saturation below 0.2, not dark),
  // the spread of the mean B, G and R shrinks.
  cv::Mat hsv, grayish;
  cv::cvtColor(in, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(0, 0, 60), cv::Scalar(180, 51, 255), grayish);
  ASSERT_GT(cv::countNonZero(grayish), 1000);
  auto spread = [&](const cv::Mat& img) {
    const cv::Scalar m = cv::mean(img, grayish);
    return std::max({m[0], m[1], m[2]}) - std::min({m[0], m[1], m[2]});
  };
  EXPECT_LT(spread(out), 0.5 * spread(in)) << "colour cast not reduced";
  std::cout << "photo-restore.inet: Laplacian variance " << lapIn << " -> " << lapOut << ", PSNR " << psnr
            << " dB, channel spread of the gray pixels " << spread(in) << " -> " << spread(out) << "\n";
}
