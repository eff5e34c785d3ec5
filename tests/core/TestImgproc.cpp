// The first product blocks, each checked against the same calls to plain OpenCV.

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;


TEST(Imgproc, ThresholdMatchesOpenCvForEveryTypeAndMethod) {
  cv::Mat gray = cv::imread(kData + "/fruits.jpg", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  const char* types[] = {"binary", "binary_inv", "trunc", "tozero", "tozero_inv"};
  const int cvTypes[] = {cv::THRESH_BINARY, cv::THRESH_BINARY_INV, cv::THRESH_TRUNC, cv::THRESH_TOZERO,
                         cv::THRESH_TOZERO_INV};
  const char* methods[] = {"fixed", "otsu", "triangle"};
  const int cvMethods[] = {0, cv::THRESH_OTSU, cv::THRESH_TRIANGLE};
  for (int ti = 0; ti < 5; ++ti)
    for (int mi = 0; mi < 3; ++mi) {
      Net net;
      int src = net.addBlock("IO/LoadImage", "load");
      net.block(src)->setParam("path", kData + "/fruits.jpg");
      net.block(src)->setParamText("mode", "gray");
      int t = net.addBlock("Segmentation/Threshold", "t");
      net.block(t)->setParamText("type", types[ti]);
      net.block(t)->setParamText("method", methods[mi]);
      net.block(t)->setParam("value", 97.0);
      net.block(t)->setParam("max", 200.0);
      link(net, src, "image", t, "image");
      Executor ex(net, {});
      ASSERT_EQ(ex.run().status, RunStatus::Done);
      cv::Mat want;
      double level = cv::threshold(gray, want, 97, 200, cvTypes[ti] | cvMethods[mi]);
      EXPECT_EQ(cv::norm(net.block(t)->output("image").get<cv::Mat>(), want, cv::NORM_INF), 0)
          << types[ti] << " " << methods[mi];
      EXPECT_DOUBLE_EQ(number(*net.block(t), "threshold"), level);
    }
}

TEST(Imgproc, OtsuOnColourIsRefusedWithAHint) {
  Net net;
  int src = net.addBlock("IO/LoadImage", "load");
  net.block(src)->setParam("path", kData + "/fruits.jpg");
  int t = net.addBlock("Segmentation/Threshold", "t");
  net.block(t)->setParamText("method", "otsu");
  link(net, src, "image", t, "image");
  Executor ex(net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  EXPECT_TRUE(contains(r.failures[0].text, "need an 8-bit single-channel image, got CV_8UC3 (convert to gray first)"))
      << r.failures[0].text;
}

TEST(Imgproc, ConvertColorMatchesOpenCv) {
  cv::Mat bgr = cv::imread(kData + "/fruits.jpg");
  for (auto [name, code] : {std::pair{"bgr2gray", cv::COLOR_BGR2GRAY}, {"bgr2hsv", cv::COLOR_BGR2HSV},
                            {"bgr2lab", cv::COLOR_BGR2Lab}, {"bgr2rgb", cv::COLOR_BGR2RGB}}) {
    Net net;
    int src = net.addBlock("IO/LoadImage", "load");
    net.block(src)->setParam("path", kData + "/fruits.jpg");
    int c = net.addBlock("Color/ConvertColor", "c");
    net.block(c)->setParamText("conversion", name);
    link(net, src, "image", c, "image");
    Executor ex(net, {});
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    cv::Mat want;
    cv::cvtColor(bgr, want, code);
    EXPECT_EQ(cv::norm(net.block(c)->output("image").get<cv::Mat>(), want, cv::NORM_INF), 0) << name;
  }
}

TEST(Imgproc, LoadImageReportsMissingAndUnreadableFiles) {
  TempDir t;
  std::string junk = t.write("junk.png", "not an image");
  for (auto [path, msg] : {std::pair{std::string("/no/such.png"), std::string("image file '/no/such.png' does not exist")},
                           {junk, "is not an image OpenCV can read"},
                           {std::string(""), "parameter 'path' is empty"}}) {
    Net net;
    int src = net.addBlock("IO/LoadImage", "load");
    net.block(src)->setParam("path", path);
    Executor ex(net, {});
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Failed);
    EXPECT_TRUE(contains(r.failures[0].text, msg)) << r.failures[0].text;
  }
}

// The acceptance command: inet-run writes exactly threshold(cvtColor(imread(X)), 97).
TEST(Imgproc, InetRunGrayThresholdWritesExactlyWhatOpenCvComputes) {
  TempDir t;
  for (const char* img : {"fruits.jpg", "baboon.jpg", "lena.jpg", "building.jpg"}) {
    std::string in = kData + "/" + img;
    if (!std::filesystem::exists(in)) continue;
    std::string out = t.file(std::string(img) + ".png");
    std::string cmd = std::string(INET_RUN) + " " + sourceDir() + "/nets/gray-threshold.inet --set load.path=" + in +
                      " --set threshold.value=97 --save threshold.image=" + out + " --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    cv::Mat gray, want;
    cv::cvtColor(cv::imread(in), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, want, 97, 255, cv::THRESH_BINARY);
    cv::Mat got = cv::imread(out, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(got.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0) << img;
  }
}

TEST(Imgproc, GaussianBlurMatchesOpenCv) {
  cv::Mat bgr = cv::imread(kData + "/fruits.jpg");
  for (auto [k, sigma] : {std::pair{5, 0.0}, {9, 2.5}, {1, 0.0}, {31, 7.0}}) {
    Net net;
    int src = net.addBlock("IO/LoadImage", "load");
    net.block(src)->setParam("path", kData + "/fruits.jpg");
    int b = net.addBlock("Filter/GaussianBlur", "blur");
    net.block(b)->setParam("ksize", std::int64_t{k});
    net.block(b)->setParam("sigma", sigma);
    link(net, src, "image", b, "image");
    Executor ex(net, {});
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    cv::Mat want;
    cv::GaussianBlur(bgr, want, cv::Size(k, k), sigma, sigma);
    EXPECT_EQ(cv::norm(net.block(b)->output("image").get<cv::Mat>(), want, cv::NORM_INF), 0) << k;
  }
  auto blur = BlockRegistry::global().create("Filter/GaussianBlur");
  EXPECT_THROW(blur->setParam("ksize", std::int64_t{4}), ParamError) << "even kernel sizes are refused";
}
