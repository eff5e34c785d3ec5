// The blocks of the stereo plug-in, each checked against the same computation in plain OpenCV on
// the Aloe pair, and their refusals of bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/calib3d.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "BlockHarness.h"
#include "StereoTestData.h"
#include "logicnet/PointCloud.h"

using namespace inet;
using namespace inet::test;

namespace {

struct Pair {
  cv::Mat colorL, colorR, grayL, grayR;
};

const Pair& halfPair() {
  static Pair p = [] {
    Pair q;
    q.colorL = half(aloe("aloeL.jpg"));
    q.colorR = half(aloe("aloeR.jpg"));
    cv::cvtColor(q.colorL, q.grayL, cv::COLOR_BGR2GRAY);
    cv::cvtColor(q.colorR, q.grayR, cv::COLOR_BGR2GRAY);
    return q;
  }();
  return p;
}

/// The raw BM disparity of the half-size pair, as plain OpenCV computes it.
cv::Mat referenceBM(int numDisparities = 64, int blockSize = 15) {
  auto bm = cv::StereoBM::create(numDisparities, blockSize);
  cv::Mat raw;
  bm->compute(halfPair().grayL, halfPair().grayR, raw);
  return raw;
}

cv::Mat referenceBMPixels() { return referencePixels(referenceBM(), 0); }

std::string runError(Harness& h) {
  EXPECT_FALSE(h.run()) << "the block should have failed";
  return h.error();
}

}  // namespace

// ---- Stereo/BlockMatching ---------------------------------------------------------------------

TEST(StereoBlockMatching, EqualsStereoBMWithTheSameParameters) {
  const Pair& p = halfPair();
  Harness h("Stereo/BlockMatching");
  h.setText("minDisparity", "4")
      .setText("numDisparities", "48")
      .setText("blockSize", "11")
      .setText("preFilterType", "normalized_response")
      .setText("preFilterSize", "7")
      .setText("preFilterCap", "40")
      .setText("textureThreshold", "5")
      .setText("uniquenessRatio", "8")
      .setText("speckleWindowSize", "60")
      .setText("speckleRange", "2");
  h.input("left", p.grayL).input("right", p.grayR);
  ASSERT_TRUE(h.run()) << h.error();

  auto bm = cv::StereoBM::create(48, 11);
  bm->setMinDisparity(4);
  bm->setPreFilterType(cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE);
  bm->setPreFilterSize(7);
  bm->setPreFilterCap(40);
  bm->setTextureThreshold(5);
  bm->setUniquenessRatio(8);
  bm->setSpeckleWindowSize(60);
  bm->setSpeckleRange(2 * 16);  // StereoBM filters the fixed-point map: 2 px = 32
  cv::Mat raw;
  bm->compute(p.grayL, p.grayR, raw);

  const cv::Mat& gotRaw = h.out<cv::Mat>("raw");
  ASSERT_EQ(gotRaw.type(), CV_16SC1);
  EXPECT_EQ(cv::norm(gotRaw, raw, cv::NORM_INF), 0);
  const cv::Mat& got = h.out<cv::Mat>("disparity");
  ASSERT_EQ(got.type(), CV_32FC1);
  std::string why;
  EXPECT_TRUE(sameDisparity(got, referencePixels(raw, 4), why)) << why;
  // Some pixels are invalid (NaN) and the valid ones lie in the searched range.
  int invalid = cv::countNonZero(raw < 4 * 16);
  EXPECT_GT(invalid, 0);
  double lo, hi;
  cv::minMaxLoc(got, &lo, &hi, nullptr, nullptr, raw >= 4 * 16);
  EXPECT_GE(lo, 4);
  EXPECT_LT(hi, 4 + 48);
}

// StereoBM's left-right check (disp12MaxDiff >= 0) is not deterministic in OpenCV 4.6: two plain
// calls on the same pair differ at a few hundred pixels (it depends on how the rows are split among
// threads). So here the block is compared with OpenCV up to that: under 1 % of the pixels differ,
// and the check invalidates pixels that the run without it keeps.
TEST(StereoBlockMatching, LeftRightCheckAsStereoBM) {
  const Pair& p = halfPair();
  Harness h("Stereo/BlockMatching");
  h.setText("numDisparities", "64").setText("blockSize", "15").setText("disp12MaxDiff", "1");
  h.input("left", p.grayL).input("right", p.grayR);
  ASSERT_TRUE(h.run()) << h.error();
  auto bm = cv::StereoBM::create(64, 15);
  bm->setDisp12MaxDiff(1);
  cv::Mat raw;
  bm->compute(p.grayL, p.grayR, raw);
  const cv::Mat& got = h.out<cv::Mat>("raw");
  const int differ = cv::countNonZero(got != raw);
  std::cout << "[ stereo  ] StereoBM with disp12MaxDiff 1: block and OpenCV differ at " << differ << " of "
            << raw.total() << " pixels\n";
  EXPECT_LT(differ, static_cast<int>(raw.total() / 100));
  EXPECT_GT(cv::countNonZero(got < 0), cv::countNonZero(referenceBM() < 0) + 1000);
}

TEST(StereoBlockMatching, DefaultsEqualStereoBMCreate) {
  const Pair& p = halfPair();
  Harness h("Stereo/BlockMatching");
  h.input("left", p.grayL).input("right", p.grayR);
  ASSERT_TRUE(h.run()) << h.error();
  auto bm = cv::StereoBM::create(64, 21);
  cv::Mat raw;
  bm->compute(p.grayL, p.grayR, raw);
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), raw, cv::NORM_INF), 0);
}

TEST(StereoBlockMatching, RefusesBadInputAndParameters) {
  const Pair& p = halfPair();
  {
    Harness h("Stereo/BlockMatching");
    EXPECT_THROW(h.setText("numDisparities", "50"), ParamError) << "not a multiple of 16";
    EXPECT_THROW(h.setText("numDisparities", "0"), ParamError);
    EXPECT_THROW(h.setText("blockSize", "10"), ParamError) << "even block";
    EXPECT_THROW(h.setText("blockSize", "3"), ParamError) << "StereoBM needs at least 5";
    EXPECT_THROW(h.setText("preFilterCap", "64"), ParamError);
    EXPECT_NO_THROW(h.setText("numDisparities", "96"));
  }
  {
    Harness h("Stereo/BlockMatching");
    h.input("left", p.colorL).input("right", p.colorR);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'left'") && contains(e, "gray")) << e;
  }
  {
    Harness h("Stereo/BlockMatching");
    cv::Mat smaller = p.grayR(cv::Rect(0, 0, 600, 500)).clone();
    h.input("left", p.grayL).input("right", smaller);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'left'") && contains(e, "'right'")) << e;
  }
  {
    Harness h("Stereo/BlockMatching");
    h.input("left", cv::Mat()).input("right", p.grayR);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'left'") && contains(e, "empty")) << e;
  }
  {
    Harness h("Stereo/BlockMatching");
    cv::Mat f;
    p.grayL.convertTo(f, CV_32F);
    h.input("left", f).input("right", f);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'left'") && contains(e, "8-bit")) << e;
  }
  {
    Harness h("Stereo/BlockMatching");
    h.setText("numDisparities", "64");
    cv::Mat narrow = p.grayL(cv::Rect(0, 0, 60, 100)).clone();
    h.input("left", narrow).input("right", narrow);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "numDisparities") && contains(e, "60 pixels wide")) << e;
  }
  {
    Harness h("Stereo/BlockMatching");
    h.input("left", std::string("not an image"), type::String).input("right", p.grayR);
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "left")) << h.error();
  }
}

// ---- Stereo/SemiGlobalMatching ----------------------------------------------------------------

TEST(StereoSemiGlobalMatching, EqualsStereoSGBMOnTheColourPair) {
  const Pair& p = halfPair();
  Harness h("Stereo/SemiGlobalMatching");
  h.setText("numDisparities", "64")
      .setText("blockSize", "5")
      .setText("mode", "sgbm_3way")
      .setText("uniquenessRatio", "5")
      .setText("speckleWindowSize", "80")
      .setText("speckleRange", "1");
  h.input("left", p.colorL).input("right", p.colorR);
  ASSERT_TRUE(h.run()) << h.error();
  // P1 and P2 at 0 take the values of OpenCV's stereo_match sample: 8 and 32 x channels x block^2.
  auto sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 3 * 25, 32 * 3 * 25, 1, 63, 5, 80, 1, cv::StereoSGBM::MODE_SGBM_3WAY);
  cv::Mat raw;
  sgbm->compute(p.colorL, p.colorR, raw);
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), raw, cv::NORM_INF), 0);
  std::string why;
  EXPECT_TRUE(sameDisparity(h.out<cv::Mat>("disparity"), referencePixels(raw, 0), why)) << why;
}

TEST(StereoSemiGlobalMatching, ExplicitPenaltiesAndGrayInput) {
  const Pair& p = halfPair();
  Harness h("Stereo/SemiGlobalMatching");
  h.setText("minDisparity", "8").setText("numDisparities", "48").setText("blockSize", "3");
  h.setText("P1", "100").setText("P2", "1200").setText("mode", "hh4");
  h.input("left", p.grayL).input("right", p.grayR);
  ASSERT_TRUE(h.run()) << h.error();
  auto sgbm = cv::StereoSGBM::create(8, 48, 3, 100, 1200, 1, 63, 10, 100, 2, cv::StereoSGBM::MODE_HH4);
  cv::Mat raw;
  sgbm->compute(p.grayL, p.grayR, raw);
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), raw, cv::NORM_INF), 0);
}

TEST(StereoSemiGlobalMatching, RefusesBadInputAndParameters) {
  const Pair& p = halfPair();
  {
    Harness h("Stereo/SemiGlobalMatching");
    EXPECT_THROW(h.setText("numDisparities", "40"), ParamError);
    EXPECT_THROW(h.setText("blockSize", "4"), ParamError);
    EXPECT_THROW(h.setText("mode", "fast"), ParamError);
  }
  {
    Harness h("Stereo/SemiGlobalMatching");
    h.setText("P1", "500").setText("P2", "400");
    h.input("left", p.grayL).input("right", p.grayR);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'P2'") && contains(e, "'P1'")) << e;
  }
  {
    Harness h("Stereo/SemiGlobalMatching");
    h.input("left", p.colorL).input("right", p.grayR);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'left'") && contains(e, "'right'")) << e;
  }
}

// ---- Stereo/WLSFilter and Stereo/SpeckleFilter --------------------------------------------------

TEST(StereoWLSFilter, EqualsDisparityWLSFilter) {
  const Pair& p = halfPair();
  cv::Mat raw = referenceBM();
  Harness h("Stereo/WLSFilter");
  h.setText("lambda", "5000").setText("sigmaColor", "1.2");
  h.input("raw", raw).input("guide", p.colorL);
  ASSERT_TRUE(h.run()) << h.error();
  auto wls = cv::ximgproc::createDisparityWLSFilterGeneric(false);
  wls->setLambda(5000);
  wls->setSigmaColor(1.2);
  cv::Mat want;
  wls->filter(raw, p.colorL, want, cv::Mat(), cv::Rect(0, 0, raw.cols, raw.rows));
  ASSERT_EQ(h.out<cv::Mat>("raw").type(), CV_16SC1);
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), want, cv::NORM_INF), 0);
  EXPECT_TRUE(h.out<cv::Mat>("confidence").empty());
  std::string why;
  EXPECT_TRUE(sameDisparity(h.out<cv::Mat>("disparity"), referencePixels(want, 0), why)) << why;
  // The filter fills holes: fewer invalid pixels than the block-matching input.
  EXPECT_LT(cv::countNonZero(want < 0), cv::countNonZero(raw < 0));
}

TEST(StereoWLSFilter, WithTheRightViewEqualsTheConfidenceFilter) {
  const Pair& p = halfPair();
  Harness m("Stereo/BlockMatching");
  m.setText("numDisparities", "64").setText("blockSize", "15").set("rightView", true);
  m.input("left", p.grayL).input("right", p.grayR);
  ASSERT_TRUE(m.run()) << m.error();
  // The right view as OpenCV's disparity-filtering sample computes it.
  auto bm = cv::StereoBM::create(64, 15);
  cv::Mat leftRaw, rightRaw;
  bm->compute(p.grayL, p.grayR, leftRaw);
  cv::ximgproc::createRightMatcher(bm)->compute(p.grayR, p.grayL, rightRaw);
  EXPECT_EQ(cv::norm(m.out<cv::Mat>("raw"), leftRaw, cv::NORM_INF), 0);
  ASSERT_EQ(m.out<cv::Mat>("rightRaw").type(), CV_16SC1);
  EXPECT_EQ(cv::norm(m.out<cv::Mat>("rightRaw"), rightRaw, cv::NORM_INF), 0);

  Harness h("Stereo/WLSFilter");
  h.setText("lambda", "8000").setText("sigmaColor", "1.5").setText("lrcThresh", "20").setText(
      "depthDiscontinuityRadius", "5");
  h.input("raw", leftRaw).input("guide", p.colorL).input("rightRaw", rightRaw);
  ASSERT_TRUE(h.run()) << h.error();
  auto wls = cv::ximgproc::createDisparityWLSFilterGeneric(true);
  wls->setLambda(8000);
  wls->setSigmaColor(1.5);
  wls->setLRCthresh(20);
  wls->setDepthDiscontinuityRadius(5);
  cv::Mat want;
  wls->filter(leftRaw, p.colorL, want, rightRaw, cv::Rect(0, 0, leftRaw.cols, leftRaw.rows));
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), want, cv::NORM_INF), 0);
  const cv::Mat& conf = h.out<cv::Mat>("confidence");
  ASSERT_EQ(conf.size(), leftRaw.size());
  EXPECT_EQ(cv::norm(conf, wls->getConfidenceMap(), cv::NORM_INF), 0);
  double lo, hi;
  cv::minMaxLoc(conf, &lo, &hi);
  EXPECT_GE(lo, 0);
  EXPECT_LE(hi, 255);
  EXPECT_LT(lo, hi) << "some pixels are trusted less than others";
  // Without the right view the matcher's rightRaw is empty, and the filter says what to do.
  Harness off("Stereo/WLSFilter");
  off.input("raw", leftRaw).input("guide", p.colorL).input("rightRaw", cv::Mat());
  std::string e = runError(off);
  EXPECT_TRUE(contains(e, "'rightRaw'") && contains(e, "rightView")) << e;
}

TEST(StereoWLSFilter, RefusesBadInput) {
  const Pair& p = halfPair();
  {
    Harness h("Stereo/WLSFilter");
    h.input("raw", referenceBMPixels()).input("guide", p.colorL);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'raw'") && contains(e, "CV_16SC1")) << e;
  }
  {
    Harness h("Stereo/WLSFilter");
    h.input("raw", referenceBM()).input("guide", aloe("aloeL.jpg"));
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'raw'") && contains(e, "'guide'")) << e;
  }
}

TEST(StereoSpeckleFilter, EqualsFilterSpecklesAndLeavesItsInput) {
  cv::Mat raw = referenceBM();
  const cv::Mat before = raw.clone();
  Harness h("Stereo/SpeckleFilter");
  h.setText("maxSpeckleSize", "200").setText("maxDiff", "1.5");
  h.input("raw", raw);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat want = raw.clone();
  cv::filterSpeckles(want, -16, 200, 1.5 * 16);
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("raw"), want, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(raw, before, cv::NORM_INF), 0) << "the input must not be written";
  EXPECT_GT(cv::countNonZero(want < 0), cv::countNonZero(raw < 0)) << "speckles were removed";
  std::string why;
  EXPECT_TRUE(sameDisparity(h.out<cv::Mat>("disparity"), referencePixels(want, 0), why)) << why;
}

TEST(StereoSpeckleFilter, RefusesAFloatDisparity) {
  Harness h("Stereo/SpeckleFilter");
  h.input("raw", referenceBMPixels());
  std::string e = runError(h);
  EXPECT_TRUE(contains(e, "'raw'") && contains(e, "CV_32FC1")) << e;
}

// ---- Stereo/DisparityToDepth ------------------------------------------------------------------

namespace {

/// A Q matrix of a real rectification: two cameras 0.12 apart with f = 700 px.
cv::Mat rectifiedQ(cv::Size size) {
  cv::Mat K = (cv::Mat_<double>(3, 3) << 700, 0, size.width / 2.0 - 3, 0, 700, size.height / 2.0 + 2, 0, 0, 1);
  cv::Mat D = cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat R = cv::Mat::eye(3, 3, CV_64F), T = (cv::Mat_<double>(3, 1) << -0.12, 0, 0);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, D, K, D, size, R, T, R1, R2, P1, P2, Q, 0);
  return Q;
}

}  // namespace

TEST(StereoDisparityToDepth, EqualsReprojectImageTo3DDepthWithAQInput) {
  cv::Mat disp = referenceBMPixels();
  cv::Mat Q = rectifiedQ(disp.size());
  Harness h("Stereo/DisparityToDepth");
  h.input("disparity", disp).input("Q", Q);
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& depth = h.out<cv::Mat>("depth");
  ASSERT_EQ(depth.type(), CV_32FC1);
  cv::Mat xyz;
  cv::reprojectImageTo3D(disp, xyz, Q, false, CV_32F);
  int compared = 0;
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      float d = disp.at<float>(y, x), z = depth.at<float>(y, x), zr = xyz.at<cv::Vec3f>(y, x)[2];
      if (std::isnan(d) || d <= 0) {
        EXPECT_TRUE(std::isnan(z)) << x << "," << y;
        continue;
      }
      ASSERT_NEAR(z, zr, 1e-5 * zr) << x << "," << y;
      ++compared;
    }
  EXPECT_GT(compared, disp.total() / 4);
}

TEST(StereoDisparityToDepth, FocalLengthTimesBaselineOverDisparity) {
  cv::Mat disp = (cv::Mat_<float>(1, 5) << 10, 20, 0, std::nanf(""), -3);
  Harness h("Stereo/DisparityToDepth");
  h.setText("focalLength", "800").setText("baseline", "0.25");
  h.input("disparity", disp);
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& z = h.out<cv::Mat>("depth");
  EXPECT_FLOAT_EQ(z.at<float>(0), 800 * 0.25 / 10);  // 20 (baseline units)
  EXPECT_FLOAT_EQ(z.at<float>(1), 10);
  EXPECT_TRUE(std::isnan(z.at<float>(2))) << "d = 0 is at infinity";
  EXPECT_TRUE(std::isnan(z.at<float>(3)));
  EXPECT_TRUE(std::isnan(z.at<float>(4))) << "behind the camera";
  // doffs shifts the disparity: Z = f B / (d + doffs).
  h.setText("doffs", "30");
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_FLOAT_EQ(h.out<cv::Mat>("depth").at<float>(0), 800 * 0.25 / 40);
}

TEST(StereoDisparityToDepth, RefusesBadInput) {
  {
    Harness h("Stereo/DisparityToDepth");
    h.input("disparity", referenceBM());
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'disparity'") && contains(e, "CV_32FC1")) << e;
  }
  {
    Harness h("Stereo/DisparityToDepth");
    h.input("disparity", referenceBMPixels()).input("Q", cv::Mat(cv::Mat::eye(3, 3, CV_64F)));
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'Q'") && contains(e, "4x4") && contains(e, "3x3")) << e;
  }
  {
    Harness h("Stereo/DisparityToDepth");
    h.input("disparity", referenceBMPixels()).input("Q", cv::Mat());
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'Q'") && contains(e, "empty")) << e;
  }
  Harness h("Stereo/DisparityToDepth");
  EXPECT_THROW(h.setText("baseline", "0"), ParamError);
  EXPECT_THROW(h.setText("focalLength", "-5"), ParamError);
}

// ---- Stereo/DepthColorMap ---------------------------------------------------------------------

TEST(StereoDepthColorMap, EqualsApplyColorMapOverTheValidRange) {
  cv::Mat disp = referenceBMPixels();
  Harness h("Stereo/DepthColorMap");
  h.setText("colormap", "turbo");
  h.input("image", disp);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat valid = disp == disp;  // false for NaN
  double lo, hi;
  cv::minMaxLoc(disp, &lo, &hi, nullptr, nullptr, valid);
  EXPECT_DOUBLE_EQ(h.number("min"), lo);
  EXPECT_DOUBLE_EQ(h.number("max"), hi);
  cv::Mat u8, want;
  disp.convertTo(u8, CV_8U, 255 / (hi - lo), -lo * 255 / (hi - lo));
  cv::applyColorMap(u8, want, cv::COLORMAP_TURBO);
  want.setTo(cv::Scalar::all(0), ~valid);
  const cv::Mat& got = h.out<cv::Mat>("image");
  ASSERT_EQ(got.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0);
  // The ends of the range take the ends of the map, invalid pixels are black.
  cv::Mat lut(1, 256, CV_8UC1), lutColors;
  for (int i = 0; i < 256; ++i) lut.at<uchar>(i) = static_cast<uchar>(i);
  cv::applyColorMap(lut, lutColors, cv::COLORMAP_TURBO);
  cv::Point pmin, pmax;
  cv::minMaxLoc(disp, nullptr, nullptr, &pmin, &pmax, valid);
  EXPECT_EQ(got.at<cv::Vec3b>(pmin), lutColors.at<cv::Vec3b>(0));
  EXPECT_EQ(got.at<cv::Vec3b>(pmax), lutColors.at<cv::Vec3b>(255));
  cv::Point nanAt;
  cv::minMaxLoc(valid, nullptr, nullptr, &nanAt, nullptr);
  ASSERT_EQ(valid.at<uchar>(nanAt), 0);
  EXPECT_EQ(got.at<cv::Vec3b>(nanAt), cv::Vec3b(0, 0, 0));
}

TEST(StereoDepthColorMap, FixedInvertedRange) {
  cv::Mat depth = (cv::Mat_<float>(1, 4) << 1, 2, 3, std::numeric_limits<float>::infinity());
  Harness h("Stereo/DepthColorMap");
  h.set("autoRange", false).setText("min", "1").setText("max", "3").set("invert", true).setText("colormap", "jet");
  h.input("image", depth);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat lut(1, 256, CV_8UC1), jet;
  for (int i = 0; i < 256; ++i) lut.at<uchar>(i) = static_cast<uchar>(i);
  cv::applyColorMap(lut, jet, cv::COLORMAP_JET);
  const cv::Mat& got = h.out<cv::Mat>("image");
  EXPECT_EQ(got.at<cv::Vec3b>(0), jet.at<cv::Vec3b>(255)) << "near = last colour when inverted";
  EXPECT_EQ(got.at<cv::Vec3b>(1), jet.at<cv::Vec3b>(255 - 128));  // 127.5 rounds to 128
  EXPECT_EQ(got.at<cv::Vec3b>(2), jet.at<cv::Vec3b>(0));
  EXPECT_EQ(got.at<cv::Vec3b>(3), cv::Vec3b(0, 0, 0)) << "infinite = invalid = black";

  h.setText("min", "5").setText("max", "5");
  std::string e = runError(h);
  EXPECT_TRUE(contains(e, "'max'") && contains(e, "'min'")) << e;
}

TEST(StereoDepthColorMap, RefusesAColourImage) {
  Harness h("Stereo/DepthColorMap");
  h.input("image", halfPair().colorL);
  std::string e = runError(h);
  EXPECT_TRUE(contains(e, "'image'") && contains(e, "single-channel")) << e;
}

// ---- Stereo/ReprojectTo3D ---------------------------------------------------------------------

namespace {

/// The reference cloud: cv::reprojectImageTo3D, keeping pixels with a valid disparity in front of
/// the camera, coloured from the BGR image.
PointCloud referenceCloud(const cv::Mat& disp, const cv::Mat& bgr, const cv::Mat& Q) {
  cv::Mat xyz;
  cv::reprojectImageTo3D(disp, xyz, Q, false, CV_32F);
  PointCloud c;
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      cv::Vec3f v = xyz.at<cv::Vec3f>(y, x);
      float d = disp.at<float>(y, x);
      if (std::isnan(d) || !(v[2] > 0) || !std::isfinite(v[2])) continue;
      pcl::PointXYZRGB p;
      p.x = v[0];
      p.y = v[1];
      p.z = v[2];
      cv::Vec3b col = bgr.at<cv::Vec3b>(y, x);
      p.b = col[0];
      p.g = col[1];
      p.r = col[2];
      c.push_back(p);
    }
  return c;
}

void expectSameCloud(const PointCloud& got, const PointCloud& want) {
  ASSERT_EQ(got.size(), want.size());
  ASSERT_GT(want.size(), 1000u);
  EXPECT_EQ(got.height, 1u);
  EXPECT_EQ(got.width, got.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_NEAR(got[i].x, want[i].x, 1e-5 * std::abs(want[i].z)) << i;
    ASSERT_NEAR(got[i].y, want[i].y, 1e-5 * std::abs(want[i].z)) << i;
    ASSERT_NEAR(got[i].z, want[i].z, 1e-5 * std::abs(want[i].z)) << i;
    ASSERT_EQ(got[i].r, want[i].r) << i;
    ASSERT_EQ(got[i].g, want[i].g) << i;
    ASSERT_EQ(got[i].b, want[i].b) << i;
  }
}

}  // namespace

TEST(StereoReprojectTo3D, EqualsReprojectImageTo3DWithAQInput) {
  const Pair& p = halfPair();
  cv::Mat disp = referenceBMPixels();
  cv::Mat Q = rectifiedQ(disp.size());
  Harness h("Stereo/ReprojectTo3D");
  h.input("disparity", disp).input("color", p.colorL).input("Q", Q);
  ASSERT_TRUE(h.run()) << h.error();
  expectSameCloud(h.out<PointCloud>("cloud"), referenceCloud(disp, p.colorL, Q));
  const cv::Mat& pts = h.out<cv::Mat>("points");
  ASSERT_EQ(pts.type(), CV_32FC3);
  ASSERT_EQ(pts.size(), disp.size());
}

TEST(StereoReprojectTo3D, QFromParametersIsTheRectifiedPinholeModel) {
  const Pair& p = halfPair();
  cv::Mat disp = referenceBMPixels();
  Harness h("Stereo/ReprojectTo3D");
  h.setText("focalLength", "1870").setText("baseline", "0.16").setText("cx", "320").setText("cy", "277");
  h.input("disparity", disp).input("color", p.colorL);
  ASSERT_TRUE(h.run()) << h.error();
  // The same camera pair as cv::stereoRectify describes it: right camera 0.16 along +x.
  cv::Mat K = (cv::Mat_<double>(3, 3) << 1870, 0, 320, 0, 1870, 277, 0, 0, 1);
  cv::Mat D = cv::Mat::zeros(1, 5, CV_64F), R = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat T = (cv::Mat_<double>(3, 1) << -0.16, 0, 0);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K, D, K, D, disp.size(), R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  const PointCloud& got = h.out<PointCloud>("cloud");
  expectSameCloud(got, referenceCloud(disp, p.colorL, Q));
  // And by the textbook formula for one point: Z = f B / d, X = (x - cx) Z / f.
  for (int y = 100; y < disp.rows; ++y)
    for (int x = 300; x < disp.cols; ++x) {
      float d = disp.at<float>(y, x);
      if (std::isnan(d) || d <= 0) continue;
      const cv::Vec3f v = h.out<cv::Mat>("points").at<cv::Vec3f>(y, x);
      double z = 1870 * 0.16 / d;
      EXPECT_NEAR(v[2], z, 1e-5 * z);
      EXPECT_NEAR(v[0], (x - 320) * z / 1870, 1e-5 * z);
      EXPECT_NEAR(v[1], (y - 277) * z / 1870, 1e-5 * z);
      return;
    }
  FAIL() << "no valid disparity found";
}

TEST(StereoReprojectTo3D, MaxDepthGrayColourAndNoColour) {
  const Pair& p = halfPair();
  cv::Mat disp = referenceBMPixels();
  Harness h("Stereo/ReprojectTo3D");
  h.setText("focalLength", "1000").setText("baseline", "0.1").setText("maxDepth", "2.5");
  h.input("disparity", disp).input("color", p.grayL);
  ASSERT_TRUE(h.run()) << h.error();
  const PointCloud& c = h.out<PointCloud>("cloud");
  std::size_t want = 0;
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      float d = disp.at<float>(y, x);
      if (!std::isnan(d) && d > 0 && 1000 * 0.1 / d <= 2.5) ++want;  // d >= 40
    }
  ASSERT_EQ(c.size(), want);
  for (const auto& pt : c) {
    ASSERT_LE(pt.z, 2.5f + 1e-6f);
    ASSERT_TRUE(pt.r == pt.g && pt.g == pt.b) << "gray colour";
  }
  Harness w("Stereo/ReprojectTo3D");
  w.input("disparity", disp);
  ASSERT_TRUE(w.run()) << w.error();
  for (const auto& pt : w.out<PointCloud>("cloud")) ASSERT_TRUE(pt.r == 255 && pt.g == 255 && pt.b == 255);
}

TEST(StereoReprojectTo3D, AllInvalidGivesAnEmptyCloudAndAWarning) {
  cv::Mat disp(40, 50, CV_32FC1, cv::Scalar(std::nanf("")));
  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness h("Stereo/ReprojectTo3D", o);
  h.input("disparity", disp);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<PointCloud>("cloud").size(), 0u);
  bool warned = false;
  for (const auto& e : log.events())
    warned |= e.level == LogLevel::Warning && e.blockName == "block" && contains(e.text, "cloud is empty");
  EXPECT_TRUE(warned);
}

TEST(StereoReprojectTo3D, RefusesBadInput) {
  const Pair& p = halfPair();
  cv::Mat disp = referenceBMPixels();
  {
    Harness h("Stereo/ReprojectTo3D");
    h.input("disparity", disp).input("Q", cv::Mat(cv::Mat::eye(4, 3, CV_64F)));
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'Q'") && contains(e, "4x4")) << e;
  }
  {
    Harness h("Stereo/ReprojectTo3D");
    h.input("disparity", disp).input("color", aloe("aloeL.jpg"));
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'disparity'") && contains(e, "'color'")) << e;
  }
  {
    Harness h("Stereo/ReprojectTo3D");
    h.input("disparity", referenceBM()).input("color", p.colorL);
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'disparity'") && contains(e, "CV_32FC1")) << e;
  }
  {
    Harness h("Stereo/ReprojectTo3D");
    h.input("disparity", cv::Mat());
    std::string e = runError(h);
    EXPECT_TRUE(contains(e, "'disparity'") && contains(e, "empty")) << e;
  }
}
