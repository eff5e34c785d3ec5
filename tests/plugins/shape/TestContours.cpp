// Contour blocks, each checked against the same OpenCV calls.

#include <gtest/gtest.h>

#include "ShapeTestUtil.h"
#include "logicnet/Session.h"

using namespace inet;
using namespace inet::test;

TEST(Contours, FindContoursMatchesOpenCvForEveryModeAndMethod) {
  const char* modes[] = {"external", "list", "ccomp", "tree"};
  const int cvModes[] = {cv::RETR_EXTERNAL, cv::RETR_LIST, cv::RETR_CCOMP, cv::RETR_TREE};
  const char* methods[] = {"simple", "none", "tc89_l1", "tc89_kcos"};
  const int cvMethods[] = {cv::CHAIN_APPROX_SIMPLE, cv::CHAIN_APPROX_NONE, cv::CHAIN_APPROX_TC89_L1,
                           cv::CHAIN_APPROX_TC89_KCOS};
  for (const char* file : {"sudoku.png", "pic1.png"}) {
    cv::Mat bin = binarySample(file), before = bin.clone();
    for (int m = 0; m < 4; ++m)
      for (int a = 0; a < 4; ++a) {
        Harness h("Contours/FindContours");
        h.setText("mode", modes[m]).setText("method", methods[a]).input("image", bin);
        ASSERT_TRUE(h.run()) << h.error();
        Contours want;
        std::vector<cv::Vec4i> hier;
        cv::findContours(bin, want, hier, cvModes[m], cvMethods[a]);
        std::string what = std::string(file) + " " + modes[m] + " " + methods[a];
        EXPECT_EQ(h.out<Contours>("contours"), want) << what;
        EXPECT_EQ(h.number("count"), static_cast<double>(want.size())) << what;
        const cv::Mat& hm = h.out<cv::Mat>("hierarchy");
        ASSERT_EQ(hm.type(), CV_32SC1) << what;
        ASSERT_EQ(hm.cols, 4) << what;
        ASSERT_EQ(hm.rows, static_cast<int>(hier.size())) << what;
        for (int i = 0; i < hm.rows; ++i)
          for (int j = 0; j < 4; ++j) EXPECT_EQ(hm.at<int>(i, j), hier[static_cast<std::size_t>(i)][j]) << what;
      }
    EXPECT_EQ(cv::norm(bin, before, cv::NORM_INF), 0) << "the input image was written into";
  }
  // An image without foreground: no contours, a 0 x 4 hierarchy.
  Harness none("Contours/FindContours");
  none.input("image", cv::Mat(30, 30, CV_8UC1, cv::Scalar(0)));
  ASSERT_TRUE(none.run()) << none.error();
  EXPECT_EQ(none.number("count"), 0);
  EXPECT_EQ(none.out<cv::Mat>("hierarchy").rows, 0);
  EXPECT_EQ(none.out<cv::Mat>("hierarchy").cols, 4);
}

TEST(Contours, FindContoursRefusesImagesThatAreNotBinary) {
  for (auto [img, msg] :
       {std::pair{cv::Mat(), std::string("input 'image' is empty")},
        {cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)),
         std::string("input 'image' must be CV_8UC1, got 10x10 CV_8UC3 (threshold the image first)")},
        {cv::Mat(10, 10, CV_32FC1, cv::Scalar(0)), std::string("input 'image' must be CV_8UC1, got 10x10 CV_32FC1")}}) {
    Harness h("Contours/FindContours");
    h.input("image", img);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), msg)) << h.error();
  }
}

TEST(Contours, FindContoursRefusesGrayImagesAndAcceptsZeroOne) {
  cv::Mat gray = cv::imread(kData + "/pic1.png", cv::IMREAD_GRAYSCALE);
  Harness h("Contours/FindContours");
  h.input("image", gray);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "must be a binary image (0 and one other value)")) << h.error();
  // 0/1 images are binary too, and give the contours of the 0/255 image.
  cv::Mat bin = binarySample("pic1.png"), one = bin / 255;
  Harness h1("Contours/FindContours");
  h1.input("image", one);
  ASSERT_TRUE(h1.run()) << h1.error();
  Contours want;
  cv::findContours(bin, want, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  EXPECT_EQ(h1.out<Contours>("contours"), want);
}

TEST(Contours, FilterContoursKeepsWhatTheSameMeasuresKeep) {
  Contours cs = sampleContours("pic1.png");
  struct Case {
    double minA, maxA, minP, maxP, minR, maxR;
  };
  for (const Case& c : {Case{0, 0, 0, 0, 0, 0}, Case{100, 0, 0, 0, 0, 0}, Case{50, 5000, 0, 0, 0, 0},
                        Case{0, 0, 40, 400, 0, 0}, Case{0, 0, 0, 0, 0.8, 1.25}, Case{10, 1e6, 20, 0, 0.5, 2}}) {
    Harness h("Contours/FilterContours");
    h.set("minArea", c.minA).set("maxArea", c.maxA).set("minPerimeter", c.minP).set("maxPerimeter", c.maxP);
    h.set("minAspect", c.minR).set("maxAspect", c.maxR);
    runOnContours(h, cs);
    Contours want;
    Numbers idx;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      double a = cv::contourArea(cs[i]), p = cv::arcLength(cs[i], true);
      cv::Rect b = cv::boundingRect(cs[i]);
      double r = static_cast<double>(b.width) / b.height;
      if (a < c.minA || (c.maxA > 0 && a > c.maxA)) continue;
      if (p < c.minP || (c.maxP > 0 && p > c.maxP)) continue;
      if (r < c.minR || (c.maxR > 0 && r > c.maxR)) continue;
      want.push_back(cs[i]);
      idx.push_back(static_cast<double>(i));
    }
    EXPECT_EQ(h.out<Contours>("contours"), want) << c.minA << " " << c.maxA;
    EXPECT_EQ(h.out<Numbers>("indices"), idx);
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  }
}

TEST(Contours, CountContoursCounts) {
  for (const Contours& cs : {Contours{}, sampleContours("pic1.png")}) {
    Harness h("Contours/CountContours");
    runOnContours(h, cs);
    EXPECT_EQ(h.number("count"), static_cast<double>(cs.size()));
  }
}

TEST(Contours, LargestContoursSortsByOpenCvAreas) {
  Contours cs = sampleContours("pic1.png");
  for (std::int64_t keep : {1, 3, 1000}) {
    Harness h("Contours/LargestContours");
    h.set("keep", keep);
    runOnContours(h, cs);
    std::vector<std::size_t> order(cs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cv::contourArea(cs[a]) > cv::contourArea(cs[b]); });
    order.resize(std::min(order.size(), static_cast<std::size_t>(keep)));
    Contours want;
    Numbers idx, areas;
    for (std::size_t i : order) {
      want.push_back(cs[i]);
      idx.push_back(static_cast<double>(i));
      areas.push_back(cv::contourArea(cs[i]));
    }
    EXPECT_EQ(h.out<Contours>("contours"), want) << keep;
    EXPECT_EQ(h.out<Numbers>("indices"), idx) << keep;
    EXPECT_EQ(h.out<Numbers>("areas"), areas) << keep;
  }
}

TEST(Contours, ConvexHullMatchesOpenCv) {
  Contours cs = sampleContours("pic1.png");
  for (bool cw : {false, true}) {
    Harness h("Contours/ConvexHull");
    h.set("clockwise", cw);
    runOnContours(h, cs);
    Contours want(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i) cv::convexHull(cs[i], want[i], cw, true);
    EXPECT_EQ(h.out<Contours>("hulls"), want) << cw;
  }
}

TEST(Contours, ApproxPolyMatchesOpenCvInBothUnits) {
  Contours cs = sampleContours("pic1.png");
  for (bool closed : {true, false}) {
    Harness frac("Contours/ApproxPoly");
    frac.set("epsilon", 0.02).setText("unit", "fraction").set("closed", closed);
    runOnContours(frac, cs);
    Harness px("Contours/ApproxPoly");
    px.set("epsilon", 3.0).setText("unit", "pixels").set("closed", closed);
    runOnContours(px, cs);
    Contours wantFrac(cs.size()), wantPx(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i) {
      cv::approxPolyDP(cs[i], wantFrac[i], 0.02 * cv::arcLength(cs[i], closed), closed);
      cv::approxPolyDP(cs[i], wantPx[i], 3.0, closed);
    }
    EXPECT_EQ(frac.out<Contours>("contours"), wantFrac) << closed;
    EXPECT_EQ(px.out<Contours>("contours"), wantPx) << closed;
  }
}

// Counting sweets: Threshold -> FindContours -> FilterContours -> CountContours as one net, against
// the same pipeline in plain OpenCV.
TEST(Contours, CountingSmartiesAsANetMatchesOpenCv) {
  cv::Mat gray = cv::imread(kData + "/smarties.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  Net net;
  int in = net.addBlock("Net/Input", "in");
  net.block(in)->setParam("name", "image");
  int t = net.addBlock("Segmentation/Threshold", "threshold");
  net.block(t)->setParamText("method", "otsu");
  net.block(t)->setParamText("type", "binary_inv");
  int f = net.addBlock("Contours/FindContours", "find");
  int k = net.addBlock("Contours/FilterContours", "filter");
  net.block(k)->setParam("minArea", 200.0);
  int c = net.addBlock("Contours/CountContours", "count");
  link(net, in, "out", t, "image");
  link(net, t, "image", f, "image");
  link(net, f, "contours", k, "contours");
  link(net, k, "contours", c, "contours");
  injectInput(*net.block(in), Value::make<cv::Mat>(type::Image, gray));
  Executor ex(net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures[0].text);

  cv::Mat bin;
  cv::threshold(gray, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  Contours cs;
  cv::findContours(bin, cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  long want = std::count_if(cs.begin(), cs.end(), [](const auto& x) { return cv::contourArea(x) >= 200; });
  EXPECT_EQ(number(*net.block(c), "count"), static_cast<double>(want));
  EXPECT_GE(want, 10) << "smarties.png shows more sweets than that";
  EXPECT_LE(want, 20);
}
