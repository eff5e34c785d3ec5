// Edge and line blocks, each checked against the same OpenCV calls.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "SegTestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {
const char* kDepthNames[] = {"16S", "32F", "64F"};
const int kDepths[] = {CV_16S, CV_32F, CV_64F};

cv::Mat sudokuEdges() {
  cv::Mat gray = sample("sudoku.png", cv::IMREAD_GRAYSCALE), edges;
  cv::Canny(gray, edges, 50, 150);
  return edges;
}
}  // namespace

TEST(Edges, CannyMatchesOpenCv) {
  cv::Mat colour = sample("building.jpg"), gray;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  for (const cv::Mat* img : {&gray, &colour})
    for (int aperture : {3, 5, 7})
      for (bool l2 : {false, true}) {
        // Larger apertures give larger gradient magnitudes: scale the thresholds with them.
        double t1 = 50.0 * (aperture == 3 ? 1 : aperture == 5 ? 16 : 256), t2 = 3 * t1;
        Harness h("Edges/Canny");
        h.set("threshold1", t1).set("threshold2", t2).set("aperture", std::int64_t{aperture});
        h.set("L2gradient", l2).input("image", *img);
        ASSERT_TRUE(h.run()) << h.error();
        cv::Mat want;
        cv::Canny(*img, want, t1, t2, aperture, l2);
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("edges"), want)) << img->channels() << " " << aperture << " " << l2;
        EXPECT_GT(cv::countNonZero(want), 0);
      }
  Harness h("Edges/Canny");
  EXPECT_THROW(h.set("aperture", std::int64_t{4}), ParamError);
  EXPECT_THROW(h.set("aperture", std::int64_t{9}), ParamError);
}

TEST(Edges, SobelMatchesOpenCv) {
  cv::Mat gray = sample("building.jpg", cv::IMREAD_GRAYSCALE), grayF;
  gray.convertTo(grayF, CV_32F, 1.0 / 255);
  struct Order {
    int dx, dy, k;
  };
  for (auto o :
       {Order{1, 0, 3}, Order{0, 1, 3}, Order{1, 1, 3}, Order{2, 0, 5}, Order{1, 0, 1}, Order{0, 2, 1}, Order{3, 1, 7}})
    for (int d = 0; d < 3; ++d) {
      Harness h("Edges/Sobel");
      h.set("dx", std::int64_t{o.dx}).set("dy", std::int64_t{o.dy}).set("ksize", std::int64_t{o.k});
      h.setText("depth", kDepthNames[d]).set("scale", 0.5).set("delta", 3.0).input("image", gray);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::Sobel(gray, want, kDepths[d], o.dx, o.dy, o.k, 0.5, 3.0);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << o.dx << o.dy << " k" << o.k << " " << kDepthNames[d];
    }
  // Float input, replicated border.
  Harness f("Edges/Sobel");
  f.setText("depth", "32F").setText("border", "replicate").set("ksize", std::int64_t{5}).input("image", grayF);
  ASSERT_TRUE(f.run()) << f.error();
  cv::Mat want;
  cv::Sobel(grayF, want, CV_32F, 1, 0, 5, 1, 0, cv::BORDER_REPLICATE);
  EXPECT_TRUE(sameMat(f.out<cv::Mat>("image"), want));

  Harness narrow("Edges/Sobel");
  narrow.setText("depth", "16S").input("image", grayF);
  ASSERT_FALSE(narrow.run());
  EXPECT_TRUE(contains(narrow.error(), "output depth 16S cannot hold derivatives of a CV_32FC1 image"))
      << narrow.error();
  Harness none("Edges/Sobel");
  none.set("dx", std::int64_t{0}).input("image", gray);
  ASSERT_FALSE(none.run());
  EXPECT_TRUE(contains(none.error(), "dx and dy are both 0")) << none.error();
  Harness high("Edges/Sobel");
  high.set("dx", std::int64_t{3}).input("image", gray);
  ASSERT_FALSE(high.run());
  EXPECT_TRUE(contains(high.error(), "must be less than 3")) << high.error();
  EXPECT_THROW(high.set("ksize", std::int64_t{9}), ParamError);
}

TEST(Edges, ScharrMatchesOpenCv) {
  cv::Mat colour = sample("fruits.jpg");
  for (int dir = 0; dir < 2; ++dir)
    for (int d = 0; d < 3; ++d) {
      Harness h("Edges/Scharr");
      h.setText("direction", dir ? "y" : "x").setText("depth", kDepthNames[d]).set("scale", 0.25);
      h.input("image", colour);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::Scharr(colour, want, kDepths[d], dir ? 0 : 1, dir ? 1 : 0, 0.25);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << dir << " " << kDepthNames[d];
    }
}

TEST(Edges, LaplacianMatchesOpenCv) {
  cv::Mat gray = sample("building.jpg", cv::IMREAD_GRAYSCALE);
  for (int k : {1, 3, 5, 31})
    for (int d = 0; d < 3; ++d) {
      // Kernel 31 overflows 16 bits on any real image; the comparison still holds (both saturate).
      Harness h("Edges/Laplacian");
      h.set("ksize", std::int64_t{k}).setText("depth", kDepthNames[d]).set("delta", 1.0).input("image", gray);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::Laplacian(gray, want, kDepths[d], k, 1, 1.0);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << k << " " << kDepthNames[d];
    }
  Harness h("Edges/Laplacian");
  EXPECT_THROW(h.set("ksize", std::int64_t{33}), ParamError);
  EXPECT_THROW(h.set("ksize", std::int64_t{2}), ParamError);
}

TEST(Edges, HoughLinesMatchesOpenCvAndClipsToTheImage) {
  cv::Mat edges = sudokuEdges();
  Harness h("Edges/HoughLines");
  h.set("threshold", std::int64_t{150}).input("image", edges);
  ASSERT_TRUE(h.run()) << h.error();
  std::vector<cv::Vec2f> want;
  cv::HoughLines(edges, want, 1, CV_PI / 180, 150, 0, 0, 0, CV_PI);
  ASSERT_GT(want.size(), 4u);
  const cv::Mat& lines = h.out<cv::Mat>("lines");
  ASSERT_EQ(lines.type(), CV_32FC1);
  ASSERT_EQ(lines.rows, static_cast<int>(want.size()));
  ASSERT_EQ(lines.cols, 2);
  for (int i = 0; i < lines.rows; ++i) {
    EXPECT_EQ(lines.at<float>(i, 0), want[static_cast<std::size_t>(i)][0]);
    EXPECT_EQ(lines.at<float>(i, 1), want[static_cast<std::size_t>(i)][1]);
  }
  EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  // Every line crosses the image here, so each has its segment: both ends on the line (to float
  // precision, 1e-3 px) and on the image border (to 1e-3 px).
  const auto& segs = h.out<Segments>("segments");
  ASSERT_EQ(segs.size(), want.size());
  double w = edges.cols - 1, hgt = edges.rows - 1;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    float rho = want[i][0], theta = want[i][1];
    for (int e = 0; e < 2; ++e) {
      double x = segs[i][2 * e], y = segs[i][2 * e + 1];
      EXPECT_NEAR(x * std::cos(theta) + y * std::sin(theta), rho, 1e-3) << i;
      EXPECT_GE(x, -1e-3);
      EXPECT_LE(x, w + 1e-3);
      EXPECT_GE(y, -1e-3);
      EXPECT_LE(y, hgt + 1e-3);
      bool onBorder = std::abs(x) < 1e-3 || std::abs(y) < 1e-3 || std::abs(x - w) < 1e-3 || std::abs(y - hgt) < 1e-3;
      EXPECT_TRUE(onBorder) << i << ": (" << x << ", " << y << ")";
    }
  }
  // Restricting theta to 80..100 degrees keeps the near-horizontal lines only.
  Harness band("Edges/HoughLines");
  band.set("threshold", std::int64_t{150}).set("minTheta", 80.0).set("maxTheta", 100.0).input("image", edges);
  ASSERT_TRUE(band.run()) << band.error();
  std::vector<cv::Vec2f> horiz;
  cv::HoughLines(edges, horiz, 1, CV_PI / 180, 150, 0, 0, 80 * CV_PI / 180, 100 * CV_PI / 180);
  EXPECT_EQ(band.number("count"), static_cast<double>(horiz.size()));

  Harness bad("Edges/HoughLines");
  bad.set("minTheta", 90.0).set("maxTheta", 90.0).input("image", edges);
  ASSERT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "must be less than maxTheta")) << bad.error();
}

TEST(Edges, HoughLineClippingHandlesAxisParallelLines) {
  // Not an OpenCV call: the clipping is this plug-in's own small function, checked on cases with
  // known answers through the block on synthetic images.
  cv::Mat img = cv::Mat::zeros(100, 200, CV_8U);
  cv::line(img, {0, 40}, {199, 40}, cv::Scalar(255));  // horizontal: theta 90 degrees, rho 40
  cv::line(img, {70, 0}, {70, 99}, cv::Scalar(255));   // vertical: theta 0, rho 70
  Harness h("Edges/HoughLines");
  h.set("threshold", std::int64_t{90}).input("image", img);
  ASSERT_TRUE(h.run()) << h.error();
  const auto& segs = h.out<Segments>("segments");
  ASSERT_EQ(segs.size(), 2u);
  for (const auto& s : segs) {
    bool horizontal =
        std::abs(s[1] - 40) < 1e-3 && std::abs(s[3] - 40) < 1e-3 && std::abs(std::abs(s[2] - s[0]) - 199) < 1e-3;
    bool vertical =
        std::abs(s[0] - 70) < 1e-3 && std::abs(s[2] - 70) < 1e-3 && std::abs(std::abs(s[3] - s[1]) - 99) < 1e-3;
    EXPECT_TRUE(horizontal || vertical) << s;
  }
}

TEST(Edges, HoughLinesPMatchesOpenCv) {
  cv::Mat edges = sudokuEdges();
  Harness h("Edges/HoughLinesP");
  h.set("threshold", std::int64_t{80}).set("minLength", 30.0).set("maxGap", 5.0).input("image", edges);
  ASSERT_TRUE(h.run()) << h.error();
  std::vector<cv::Vec4i> want;
  cv::HoughLinesP(edges, want, 1, CV_PI / 180, 80, 30, 5);
  ASSERT_GT(want.size(), 4u);
  const auto& segs = h.out<Segments>("segments");
  ASSERT_EQ(segs.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(segs[i], cv::Vec4f(want[i])) << i;
  EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
}

TEST(Edges, HoughCirclesMatchesOpenCvForBothMethods) {
  cv::Mat gray = sample("smarties.png", cv::IMREAD_GRAYSCALE), blurred;
  cv::medianBlur(gray, blurred, 5);
  struct Case {
    const char* name;
    int method;
    double dp, p2;
  };
  for (const Case& c :
       {Case{"gradient", cv::HOUGH_GRADIENT, 1, 30}, Case{"gradient_alt", cv::HOUGH_GRADIENT_ALT, 1.5, 0.8}}) {
    Harness h("Edges/HoughCircles");
    h.setText("method", c.name).set("dp", c.dp).set("minDist", 16.0).set("param1", 100.0).set("param2", c.p2);
    h.set("minRadius", std::int64_t{10}).set("maxRadius", std::int64_t{40}).input("image", blurred);
    ASSERT_TRUE(h.run()) << h.error();
    std::vector<cv::Vec3f> want;
    cv::HoughCircles(blurred, want, c.method, c.dp, 16, 100, c.p2, 10, 40);
    EXPECT_GT(want.size(), 5u) << c.name;
    const auto& got = h.out<Circles>("circles");
    ASSERT_EQ(got.size(), want.size()) << c.name;
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got[i], want[i]) << c.name << " " << i;
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  }
  Harness alt("Edges/HoughCircles");
  alt.setText("method", "gradient_alt").set("param2", 30.0).input("image", blurred);
  ASSERT_FALSE(alt.run());
  EXPECT_TRUE(contains(alt.error(), "perfectness in (0, 1]")) << alt.error();
  Harness radii("Edges/HoughCircles");
  radii.set("minRadius", std::int64_t{30}).set("maxRadius", std::int64_t{10}).input("image", blurred);
  ASSERT_FALSE(radii.run());
  EXPECT_TRUE(contains(radii.error(), "maxRadius (10) is less than minRadius (30)")) << radii.error();
}
