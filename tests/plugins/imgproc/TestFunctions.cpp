// The small functions behind WhiteBalance, GammaLUT, UnsharpMask and Skeleton, on their own.

#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"
#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;
using namespace inet::imgproc;

TEST(Functions, GammaTableEndsAndMiddle) {
  cv::Mat t = gammaTable(2.0);
  EXPECT_EQ(t.at<uchar>(0), 0);
  EXPECT_EQ(t.at<uchar>(255), 255);
  EXPECT_EQ(t.at<uchar>(128), 64);  // 255 * (128/255)^2 = 64.25
  cv::Mat id = gammaTable(1.0);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(id.at<uchar>(i), i);
}

TEST(Functions, GrayWorldEqualizesTheChannelMeans) {
  // A gray scene under a warm light: blue is dim, red is strong.
  cv::Mat noise(120, 160, CV_8UC1), img;
  cv::randu(noise, 0, 60);
  std::vector<cv::Mat> ch;
  for (int offset : {40, 90, 150}) ch.push_back(noise + offset);
  cv::merge(ch, img);
  cv::Scalar before = cv::mean(img);
  cv::Mat out = grayWorld(img);
  ASSERT_EQ(out.type(), img.type());
  cv::Scalar after = cv::mean(out);
  double gray = (before[0] + before[1] + before[2]) / 3;
  // Each channel is scaled by gray / mean exactly; rounding to 8 bits and saturation of the
  // few red pixels above 255 move the means by less than one gray level.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(after[c], gray, 1.0) << c;
  // Exactly: every channel is the input channel times gray / its mean (cv::convertTo).
  std::vector<cv::Mat> got;
  cv::split(out, got);
  for (int c = 0; c < 3; ++c) {
    cv::Mat want;
    ch[static_cast<std::size_t>(c)].convertTo(want, CV_8U, gray / before[c]);
    EXPECT_TRUE(sameMat(got[static_cast<std::size_t>(c)], want)) << c;
  }
}

TEST(Functions, GrayWorldKeepsAlphaAndBlackChannels) {
  cv::Mat img(10, 10, CV_32FC4, cv::Scalar(0, 0.2, 0.6, 0.5));
  cv::Mat out = grayWorld(img);
  std::vector<cv::Mat> ch;
  cv::split(out, ch);
  EXPECT_EQ(cv::norm(ch[0], cv::NORM_INF), 0);     // a channel without light stays black
  EXPECT_NEAR(cv::mean(ch[1])[0], 0.8 / 3, 1e-6);  // means become (0 + 0.2 + 0.6) / 3
  EXPECT_NEAR(cv::mean(ch[2])[0], 0.8 / 3, 1e-6);
  EXPECT_EQ(cv::norm(ch[3], cv::Mat(10, 10, CV_32F, cv::Scalar(0.5)), cv::NORM_INF), 0);  // alpha unchanged
}

TEST(Functions, UnsharpMaskIdentities) {
  cv::Mat bgr = sample("fruits.jpg");
  EXPECT_TRUE(sameMat(unsharpMask(bgr, 2, 0, 0), bgr));      // amount 0 adds nothing
  EXPECT_TRUE(sameMat(unsharpMask(bgr, 2, 1.5, 256), bgr));  // every difference is below 256
  cv::Mat flat(50, 50, CV_8UC1, cv::Scalar(77));
  EXPECT_TRUE(sameMat(unsharpMask(flat, 3, 2, 0), flat));  // nothing to sharpen on a flat image
  // An edge gets steeper: overshoot on both sides.
  cv::Mat edge(20, 40, CV_8UC1, cv::Scalar(100));
  edge.colRange(20, 40).setTo(150);
  cv::Mat s = unsharpMask(edge, 2, 1, 0);
  EXPECT_LT(s.at<uchar>(10, 19), 100);
  EXPECT_GT(s.at<uchar>(10, 20), 150);
}

namespace {
cv::Mat cross3() { return cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)); }
}  // namespace

TEST(Functions, SkeletonOfABarIsItsMiddleLineWithBranchesToTheCorners) {
  cv::Mat bar = cv::Mat::zeros(21, 41, CV_8UC1);
  bar(cv::Rect(5, 8, 31, 5)).setTo(255);  // 31 x 5 pixels, rows 8..12
  cv::Mat s = morphologicalSkeleton(bar, cross3());
  // As the medial axis of a rectangle: the middle row (shortened by the two erosions at each
  // end) and diagonal branches to the four corners. Opening with the cross removes exactly the
  // corners of the bar and of its first erosion; the second erosion is a line the opening
  // removes completely.
  cv::Mat want = cv::Mat::zeros(bar.size(), CV_8UC1);
  want(cv::Rect(7, 10, 27, 1)).setTo(255);
  for (cv::Point p : {cv::Point(5, 8), {35, 8}, {5, 12}, {35, 12}, {6, 9}, {34, 9}, {6, 11}, {34, 11}})
    want.at<uchar>(p) = 255;
  EXPECT_TRUE(sameMat(s, want));
}

TEST(Functions, SkeletonProperties) {
  cv::Mat empty = cv::Mat::zeros(30, 30, CV_8UC1);
  EXPECT_EQ(cv::countNonZero(morphologicalSkeleton(empty, cross3())), 0);
  // A thin line is its own skeleton; nonzero values count as foreground.
  cv::Mat line = cv::Mat::zeros(30, 30, CV_8UC1);
  cv::line(line, {3, 3}, {25, 3}, cv::Scalar(1));
  cv::Mat want = line * 255;
  EXPECT_TRUE(sameMat(morphologicalSkeleton(line, cross3()), want));
  // A full image ends too (outside is background), and the skeleton lies inside the shape.
  cv::Mat full(31, 31, CV_8UC1, cv::Scalar(255));
  cv::Mat s = morphologicalSkeleton(full, cross3());
  EXPECT_GT(cv::countNonZero(s), 0);
  EXPECT_EQ(s.at<uchar>(15, 15), 255);
  cv::Mat disc = cv::Mat::zeros(60, 60, CV_8UC1);
  cv::circle(disc, {30, 30}, 20, cv::Scalar(255), cv::FILLED);
  cv::Mat sd = morphologicalSkeleton(disc, cross3());
  EXPECT_EQ(cv::countNonZero(sd & ~disc), 0);
  EXPECT_EQ(sd.at<uchar>(30, 30), 255);
  // Cancelled before the first erosion: nothing yet.
  std::atomic<bool> cancel{true};
  EXPECT_EQ(cv::countNonZero(morphologicalSkeleton(disc, cross3(), &cancel)), 0);
}
