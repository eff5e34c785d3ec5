// Arithmetic blocks against the same OpenCV calls.

#include <functional>
#include <opencv2/imgproc.hpp>

#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

namespace {
// Two different images of the same size and type.
std::pair<cv::Mat, cv::Mat> pair8u() {
  cv::Mat a = sample("fruits.jpg"), b;
  cv::flip(a, b, 1);
  return {a, b};
}

cv::Mat runAB(Harness& h, const cv::Mat& a, const cv::Mat& b) {
  h.input("a", a).input("b", b);
  EXPECT_TRUE(h.run()) << h.error();
  return h.output("image").empty() ? cv::Mat() : h.out<cv::Mat>("image");
}

struct BinaryCase {
  const char* type;
  std::function<void(const cv::Mat&, const cv::Mat&, cv::Mat&)> cv;
};
const BinaryCase kBinary[] = {
    {"Arithmetic/Add", [](auto& a, auto& b, auto& o) { cv::add(a, b, o); }},
    {"Arithmetic/Subtract", [](auto& a, auto& b, auto& o) { cv::subtract(a, b, o); }},
    {"Arithmetic/AbsDiff", [](auto& a, auto& b, auto& o) { cv::absdiff(a, b, o); }},
    {"Arithmetic/Multiply", [](auto& a, auto& b, auto& o) { cv::multiply(a, b, o); }},
    {"Arithmetic/AddWeighted", [](auto& a, auto& b, auto& o) { cv::addWeighted(a, 0.5, b, 0.5, 0, o); }},
    {"Arithmetic/Min", [](auto& a, auto& b, auto& o) { cv::min(a, b, o); }},
    {"Arithmetic/Max", [](auto& a, auto& b, auto& o) { cv::max(a, b, o); }},
    {"Arithmetic/BitwiseAnd", [](auto& a, auto& b, auto& o) { cv::bitwise_and(a, b, o); }},
    {"Arithmetic/BitwiseOr", [](auto& a, auto& b, auto& o) { cv::bitwise_or(a, b, o); }},
    {"Arithmetic/BitwiseXor", [](auto& a, auto& b, auto& o) { cv::bitwise_xor(a, b, o); }},
};
}  // namespace

TEST(Arithmetic, TwoInputBlocksMatchOpenCvWithDefaults) {
  auto [a, b] = pair8u();
  cv::Mat fa, fb, sa, sb;
  a.convertTo(fa, CV_32F, 1 / 255.0);
  b.convertTo(fb, CV_32F, 1 / 255.0);
  a.convertTo(sa, CV_16S, 1, -100);
  b.convertTo(sb, CV_16S, 1, -100);
  for (const auto& c : kBinary)
    for (const auto& [x, y] : {std::pair{a, b}, {sa, sb}, {fa, fb}}) {
      if (x.depth() == CV_32F && std::string(c.type).find("Bitwise") != std::string::npos) continue;
      Harness h(c.type);
      cv::Mat want;
      c.cv(x, y, want);
      EXPECT_TRUE(sameMat(runAB(h, x, y), want)) << c.type << " " << cv::typeToString(x.type());
    }
}

TEST(Arithmetic, MultiplyAndAddWeightedUseTheirParameters) {
  auto [a, b] = pair8u();
  Harness m("Arithmetic/Multiply");
  m.set("scale", 1 / 255.0);
  cv::Mat want;
  cv::multiply(a, b, want, 1 / 255.0);
  EXPECT_TRUE(sameMat(runAB(m, a, b), want));
  Harness w("Arithmetic/AddWeighted");
  w.set("alpha", 0.3).set("beta", -0.8).set("gamma", 100.0);
  cv::addWeighted(a, 0.3, b, -0.8, 100, want);
  EXPECT_TRUE(sameMat(runAB(w, a, b), want));
}

TEST(Arithmetic, TwoInputBlocksNameThePortsThatDiffer) {
  auto [a, b] = pair8u();
  cv::Mat small, gray;
  cv::resize(b, small, cv::Size(100, 80));
  cv::cvtColor(b, gray, cv::COLOR_BGR2GRAY);
  for (const auto& c : kBinary) {
    Harness h(c.type);
    h.input("a", a).input("b", small);
    ASSERT_FALSE(h.run()) << c.type;
    std::string size = std::to_string(a.cols) + "x" + std::to_string(a.rows);
    EXPECT_TRUE(
        contains(h.error(), "inputs 'a' (" + size + " CV_8UC3) and 'b' (100x80 CV_8UC3) must have the same size"))
        << h.error();
    Harness t(c.type);
    t.input("a", a).input("b", gray);
    ASSERT_FALSE(t.run()) << c.type;
    EXPECT_TRUE(
        contains(t.error(), "inputs 'a' (" + size + " CV_8UC3) and 'b' (" + size + " CV_8UC1) must have the same type"))
        << t.error();
  }
}

TEST(Arithmetic, BitwiseNotMatches) {
  cv::Mat bgr = sample("fruits.jpg"), want;
  cv::bitwise_not(bgr, want);
  Harness h("Arithmetic/BitwiseNot");
  EXPECT_TRUE(sameMat(runOn(h, bgr), want));
}

TEST(Arithmetic, NormalizeMatchesForEveryNormAndDepth) {
  cv::Mat gray = sample("fruits.jpg", cv::IMREAD_GRAYSCALE);
  const char* norms[] = {"minmax", "inf", "l1", "l2"};
  const int cvNorms[] = {cv::NORM_MINMAX, cv::NORM_INF, cv::NORM_L1, cv::NORM_L2};
  for (int n = 0; n < 4; ++n)
    for (auto [depth, cvDepth] : {std::pair{"same", -1}, {"32f", CV_32F}, {"16u", CV_16U}}) {
      double alpha = n == 0 ? 10 : 1000, beta = 200;
      Harness h("Arithmetic/Normalize");
      h.setText("norm", norms[n]).set("alpha", alpha).set("beta", beta).setText("depth", depth);
      cv::Mat want;
      cv::normalize(gray, want, alpha, beta, cvNorms[n], cvDepth);
      EXPECT_TRUE(sameMat(runOn(h, gray), want)) << norms[n] << " " << depth;
    }
}

TEST(Arithmetic, NormalizeWithAMask) {
  cv::Mat gray = sample("fruits.jpg", cv::IMREAD_GRAYSCALE), mask, want;
  cv::threshold(gray, mask, 100, 255, cv::THRESH_BINARY);
  Harness h("Arithmetic/Normalize");
  h.input("mask", mask).setText("depth", "32f");
  cv::normalize(gray, want, 0, 255, cv::NORM_MINMAX, CV_32F, mask);
  EXPECT_TRUE(sameMat(runOn(h, gray), want));
  // minmax of a colour image with a mask is something OpenCV does not do: refused clearly.
  Harness c("Arithmetic/Normalize");
  c.input("image", sample("fruits.jpg")).input("mask", mask);
  ASSERT_FALSE(c.run());
  EXPECT_TRUE(contains(c.error(), "'minmax' with a mask needs a single-channel image")) << c.error();
}

TEST(Arithmetic, ConvertDepthMatchesConvertTo) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [depth, cvDepth] : {std::pair{"8u", CV_8U},
                                {"8s", CV_8S},
                                {"16u", CV_16U},
                                {"16s", CV_16S},
                                {"32s", CV_32S},
                                {"32f", CV_32F},
                                {"64f", CV_64F}}) {
    Harness h("Arithmetic/ConvertDepth");
    h.setText("depth", depth).set("alpha", 1.7).set("beta", -20.0);
    cv::Mat want;
    bgr.convertTo(want, cvDepth, 1.7, -20);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << depth;
  }
  Harness same("Arithmetic/ConvertDepth");
  same.setText("depth", "8u");
  EXPECT_EQ(runOn(same, bgr).data, bgr.data);  // nothing to convert: shared, not copied
}

TEST(Arithmetic, ApplyMaskMatchesCopyToWithMask) {
  cv::Mat bgr = sample("fruits.jpg"), gray, mask, mask3;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, mask, 120, 255, cv::THRESH_BINARY);
  cv::inRange(bgr, cv::Scalar(0, 0, 100), cv::Scalar(255, 255, 255), gray);
  cv::merge(std::vector<cv::Mat>{mask, gray, mask}, mask3);
  for (const cv::Mat& m : {mask, mask3}) {
    Harness h("Arithmetic/ApplyMask");
    h.set("background", 9.0).input("mask", m);
    cv::Mat want(bgr.size(), bgr.type(), cv::Scalar::all(9));
    bgr.copyTo(want, m);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << m.channels();
  }
  Harness bad("Arithmetic/ApplyMask");
  cv::Mat two(bgr.size(), CV_8UC2, cv::Scalar::all(1));
  bad.input("image", bgr).input("mask", two);
  ASSERT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "input 'mask' must have 1 channel or as many as 'image' (3)")) << bad.error();
}
