// Color blocks against the same OpenCV calls.

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"
#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

TEST(Color, SplitChannelsMatchesSplitAndLeavesUnusedOutputsEmpty) {
  cv::Mat bgr = sample("fruits.jpg"), bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  for (const cv::Mat& in : {bgr, bgra}) {
    Harness h("Color/SplitChannels");
    h.input("image", in);
    ASSERT_TRUE(h.run()) << h.error();
    std::vector<cv::Mat> want;
    cv::split(in, want);
    for (int c = 0; c < 4; ++c) {
      std::string port = "c" + std::to_string(c);
      if (c < in.channels())
        EXPECT_TRUE(sameMat(h.out<cv::Mat>(port), want[static_cast<std::size_t>(c)])) << port;
      else
        EXPECT_TRUE(h.output(port).empty()) << port;
    }
  }
}

TEST(Color, SplitChannelsOfGrayPassesThePixelsOn) {
  cv::Mat gray = sample("fruits.jpg", cv::IMREAD_GRAYSCALE);
  Harness h("Color/SplitChannels");
  h.input("image", gray);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<cv::Mat>("c0").data, gray.data);
  EXPECT_TRUE(h.output("c1").empty());
}

TEST(Color, MergeChannelsMatchesMerge) {
  cv::Mat bgr = sample("fruits.jpg");
  std::vector<cv::Mat> ch;
  cv::split(bgr, ch);
  for (int n = 1; n <= 4; ++n) {
    Harness h("Color/MergeChannels");
    std::vector<cv::Mat> used;
    for (int c = 0; c < n; ++c) {
      used.push_back(ch[static_cast<std::size_t>(c % 3)]);
      h.input("c" + std::to_string(c), used.back());
    }
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want;
    cv::merge(used, want);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << n << " channels";
  }
}

TEST(Color, MergeChannelsRefusesGapsAndMismatches) {
  cv::Mat gray = sample("fruits.jpg", cv::IMREAD_GRAYSCALE), small, wide;
  cv::resize(gray, small, cv::Size(10, 10));
  gray.convertTo(wide, CV_16U);
  {
    Harness h("Color/MergeChannels");
    h.input("c0", gray).input("c2", gray);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "input 'c2' has a value but 'c1' has none")) << h.error();
  }
  {
    Harness h("Color/MergeChannels");
    h.input("c0", gray).input("c1", small);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "and 'c1' (10x10 CV_8UC1) must have the same size")) << h.error();
  }
  {
    Harness h("Color/MergeChannels");
    h.input("c0", gray).input("c1", wide);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "CV_8UC1) and 'c1' (" + std::to_string(gray.cols) + "x" +
                                        std::to_string(gray.rows) + " CV_16UC1) must have the same type"))
        << h.error();
  }
}

TEST(Color, InRangeMatchesInRangeOnHsv) {
  cv::Mat hsv;
  cv::cvtColor(sample("fruits.jpg"), hsv, cv::COLOR_BGR2HSV);
  Harness h("Color/InRange");
  h.set("low0", 10.0).set("high0", 35.0).set("low1", 80.0).set("high1", 255.0).set("low2", 60.0).set("high2", 250.0);
  cv::Mat got = runOn(h, hsv, "image", "mask");
  cv::Mat want;
  cv::inRange(hsv, cv::Scalar(10, 80, 60), cv::Scalar(35, 255, 250), want);
  EXPECT_TRUE(sameMat(got, want));
  EXPECT_GT(cv::countNonZero(want), 1000);  // the range selects something
}

TEST(Color, InRangeOnFloatGray) {
  cv::Mat f;
  sample("fruits.jpg", cv::IMREAD_GRAYSCALE).convertTo(f, CV_32F, 1 / 255.0);
  Harness h("Color/InRange");
  h.set("low0", 0.25).set("high0", 0.5);
  cv::Mat want;
  cv::inRange(f, cv::Scalar(0.25), cv::Scalar(0.5), want);
  EXPECT_TRUE(sameMat(runOn(h, f, "image", "mask"), want));
}

TEST(Color, EqualizeHistMatchesOpenCv) {
  cv::Mat gray = sample("building.jpg", cv::IMREAD_GRAYSCALE), want;
  Harness h("Color/EqualizeHist");
  cv::equalizeHist(gray, want);
  EXPECT_TRUE(sameMat(runOn(h, gray), want));
}

TEST(Color, ClaheMatchesOpenCvOn8And16Bit) {
  cv::Mat gray = sample("building.jpg", cv::IMREAD_GRAYSCALE), gray16;
  gray.convertTo(gray16, CV_16U, 256);
  for (const cv::Mat& in : {gray, gray16})
    for (auto [clip, tx, ty] : {std::tuple{2.0, 8, 8}, {4.5, 3, 5}, {0.0, 1, 1}}) {
      Harness h("Color/CLAHE");
      h.set("clip", clip).set("tiles_x", std::int64_t{tx}).set("tiles_y", std::int64_t{ty});
      cv::Mat want;
      cv::createCLAHE(clip, cv::Size(tx, ty))->apply(in, want);
      EXPECT_TRUE(sameMat(runOn(h, in), want)) << cv::typeToString(in.type()) << " clip " << clip;
    }
}

TEST(Color, GammaLutMatchesLutWithTheGammaCurve) {
  cv::Mat bgr = sample("fruits.jpg");
  for (double gamma : {0.4, 1.0, 2.2}) {
    cv::Mat table(1, 256, CV_8U), want;
    for (int i = 0; i < 256; ++i) table.at<uchar>(i) = cv::saturate_cast<uchar>(255 * std::pow(i / 255.0, gamma));
    cv::LUT(bgr, table, want);
    Harness h("Color/GammaLUT");
    h.set("gamma", gamma);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << gamma;
  }
  Harness h("Color/GammaLUT");
  h.set("gamma", 1.0);
  EXPECT_TRUE(sameMat(runOn(h, bgr), bgr));  // gamma 1 is the identity
  EXPECT_THROW(h.set("gamma", 0.0), ParamError);
}

TEST(Color, WhiteBalanceIsTheGrayWorldFunction) {
  cv::Mat bgr = sample("fruits.jpg"), bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  for (const cv::Mat& in : {bgr, bgra}) {
    Harness h("Color/WhiteBalance");
    EXPECT_TRUE(sameMat(runOn(h, in), imgproc::grayWorld(in)));
  }
}
