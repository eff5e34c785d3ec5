// Shape descriptor blocks, each checked against the same OpenCV calls.

#include <gtest/gtest.h>

#include "ShapeTestUtil.h"

using namespace inet;
using namespace inet::test;

TEST(Shape, BoundingRectsMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  cs.emplace_back();  // an empty contour gives an empty box
  Harness h("Shape/BoundingRects");
  runOnContours(h, cs);
  const auto& got = h.out<Rects>("rects");
  ASSERT_EQ(got.size(), cs.size());
  for (std::size_t i = 0; i + 1 < cs.size(); ++i) EXPECT_EQ(got[i], cv::boundingRect(cs[i])) << i;
  EXPECT_EQ(got.back(), cv::Rect());
}

TEST(Shape, MinAreaRectsMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  Harness h("Shape/MinAreaRects");
  runOnContours(h, cs);
  const auto& got = h.out<RotatedRects>("rects");
  ASSERT_EQ(got.size(), cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i) {
    cv::RotatedRect want = cv::minAreaRect(cs[i]);
    EXPECT_EQ(got[i].center, want.center) << i;
    EXPECT_EQ(got[i].size, want.size) << i;
    EXPECT_EQ(got[i].angle, want.angle) << i;
  }
}

TEST(Shape, MomentsMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  cs.push_back({{5, 5}, {9, 5}});  // a line: no area, its points' mean as centroid
  Harness h("Shape/Moments");
  runOnContours(h, cs);
  const auto& m00 = h.out<Numbers>("m00");
  const auto& cents = h.out<Points2D>("centroids");
  const cv::Mat& hu = h.out<cv::Mat>("hu");
  ASSERT_EQ(m00.size(), cs.size());
  ASSERT_EQ(cents.size(), cs.size());
  ASSERT_EQ(hu.rows, static_cast<int>(cs.size()));
  ASSERT_EQ(hu.cols, 7);
  ASSERT_EQ(hu.type(), CV_64FC1);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    cv::Moments m = cv::moments(cs[i]);
    EXPECT_EQ(m00[i], m.m00) << i;
    EXPECT_DOUBLE_EQ(m00[i], cv::contourArea(cs[i])) << i;
    double h7[7];
    cv::HuMoments(m, h7);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(hu.at<double>(static_cast<int>(i), j), h7[j]) << i << " " << j;
    if (m.m00 != 0) {
      EXPECT_EQ(cents[i].x, static_cast<float>(m.m10 / m.m00)) << i;
      EXPECT_EQ(cents[i].y, static_cast<float>(m.m01 / m.m00)) << i;
    }
  }
  EXPECT_EQ(cents.back(), cv::Point2f(7, 5));
}

TEST(Shape, MinEnclosingCirclesMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  Harness h("Shape/MinEnclosingCircle");
  runOnContours(h, cs);
  const auto& got = h.out<Circles>("circles");
  ASSERT_EQ(got.size(), cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i) {
    cv::Point2f c;
    float r = 0;
    cv::minEnclosingCircle(cs[i], c, r);
    EXPECT_EQ(got[i], cv::Vec3f(c.x, c.y, r)) << i;
  }
}

TEST(Shape, FitEllipseMatchesOpenCvAndCountsShortContours) {
  Contours cs = sampleContours("pic1.png");
  cs.insert(cs.begin() + 1, std::vector<cv::Point>{{0, 0}, {4, 0}, {4, 4}, {0, 4}});  // 4 points: skipped
  cs.push_back({{1, 1}, {2, 2}});
  std::size_t shortOnes = 0;
  for (const auto& c : cs) shortOnes += c.size() < 5;
  const char* methods[] = {"least_squares", "ams", "direct"};
  for (int m = 0; m < 3; ++m) {
    Harness h("Shape/FitEllipse");
    h.setText("method", methods[m]);
    runOnContours(h, cs);
    RotatedRects want;
    Numbers idx;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (cs[i].size() < 5) continue;
      want.push_back(m == 0 ? cv::fitEllipse(cs[i]) : m == 1 ? cv::fitEllipseAMS(cs[i]) : cv::fitEllipseDirect(cs[i]));
      idx.push_back(static_cast<double>(i));
    }
    const auto& got = h.out<RotatedRects>("ellipses");
    ASSERT_EQ(got.size(), want.size()) << methods[m];
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(got[i].center, want[i].center) << methods[m] << " " << i;
      EXPECT_EQ(got[i].size, want[i].size) << methods[m] << " " << i;
      EXPECT_EQ(got[i].angle, want[i].angle) << methods[m] << " " << i;
    }
    EXPECT_EQ(h.out<Numbers>("indices"), idx);
    EXPECT_EQ(h.number("skipped"), static_cast<double>(shortOnes));
  }
}

TEST(Shape, MatchShapesComparesTheLargestContours) {
  Contours a = sampleContours("pic1.png"), b = sampleContours("pic2.png");
  auto largest = [](const Contours& cs) {
    return *std::max_element(cs.begin(), cs.end(),
                             [](const auto& x, const auto& y) { return cv::contourArea(x) < cv::contourArea(y); });
  };
  const char* methods[] = {"I1", "I2", "I3"};
  const int cvMethods[] = {cv::CONTOURS_MATCH_I1, cv::CONTOURS_MATCH_I2, cv::CONTOURS_MATCH_I3};
  for (int m = 0; m < 3; ++m) {
    Harness h("Shape/MatchShapes");
    h.setText("method", methods[m]).input("a", a).input("b", b);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("distance"), cv::matchShapes(largest(a), largest(b), cvMethods[m], 0)) << methods[m];
    Harness self("Shape/MatchShapes");
    self.setText("method", methods[m]).input("a", a).input("b", a);
    ASSERT_TRUE(self.run()) << self.error();
    EXPECT_EQ(self.number("distance"), 0) << methods[m];
  }
  Harness empty("Shape/MatchShapes");
  empty.input("a", a).input("b", Contours{});
  ASSERT_FALSE(empty.run());
  EXPECT_TRUE(contains(empty.error(), "input 'b' holds no contour")) << empty.error();
  Harness hollow("Shape/MatchShapes");
  hollow.input("a", Contours{{}}).input("b", b);
  ASSERT_FALSE(hollow.run());
  EXPECT_TRUE(contains(hollow.error(), "input 'a' holds only empty contours")) << hollow.error();
}

TEST(Shape, ContourAreasMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  for (bool oriented : {false, true}) {
    Harness h("Shape/ContourAreas");
    h.set("oriented", oriented);
    runOnContours(h, cs);
    Numbers want;
    for (const auto& c : cs) want.push_back(cv::contourArea(c, oriented));
    EXPECT_EQ(h.out<Numbers>("areas"), want) << oriented;
  }
}

TEST(Shape, PerimetersMatchOpenCv) {
  Contours cs = sampleContours("pic1.png");
  for (bool closed : {false, true}) {
    Harness h("Shape/Perimeters");
    h.set("closed", closed);
    runOnContours(h, cs);
    Numbers want;
    for (const auto& c : cs) want.push_back(cv::arcLength(c, closed));
    EXPECT_EQ(h.out<Numbers>("lengths"), want) << closed;
  }
}

// The per-contour blocks take any list, the empty one included, and give empty lists back.
TEST(Shape, EmptyContourListsGiveEmptyResults) {
  for (auto [type, port] : {std::pair{"Shape/BoundingRects", "rects"},
                            {"Shape/MinAreaRects", "rects"},
                            {"Shape/Moments", "m00"},
                            {"Shape/MinEnclosingCircle", "circles"},
                            {"Shape/FitEllipse", "ellipses"},
                            {"Shape/ContourAreas", "areas"},
                            {"Shape/Perimeters", "lengths"},
                            {"Contours/ConvexHull", "hulls"},
                            {"Contours/ApproxPoly", "contours"},
                            {"Contours/FilterContours", "contours"},
                            {"Contours/LargestContours", "contours"}}) {
    Harness h(type);
    h.input("contours", Contours{});
    ASSERT_TRUE(h.run()) << type << ": " << h.error();
    EXPECT_TRUE(h.output(port)) << type;
    EXPECT_EQ(h.output(port).describe().rfind("0 ", 0), 0u) << type << ": " << h.output(port).describe();
  }
}
