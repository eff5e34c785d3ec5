// The visualisation blocks, each checked against the same drawing calls in plain OpenCV. They
// are designer-only, so every harness runs with RunOptions::designer.

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {

RunOptions designer() {
  RunOptions o;
  o.designer = true;
  return o;
}

cv::Mat load(const char* name, int mode = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, mode);
  EXPECT_FALSE(m.empty()) << name;
  return m;
}

double diff(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1;
  return cv::norm(a, b, cv::NORM_INF);
}

cv::Mat bgrOf(const cv::Mat& m) {
  cv::Mat out;
  if (m.channels() == 1)
    cv::cvtColor(m, out, cv::COLOR_GRAY2BGR);
  else
    out = m.clone();
  return out;
}

}  // namespace

TEST(Viz, EveryBlockIsDesignerOnly) {
  for (const char* t : {"Draw/Points", "Draw/Keypoints", "Draw/Lines", "Draw/Circles", "Draw/Rects", "Draw/Contours",
                        "Draw/Text", "Draw/Matches", "View/ColorMap", "View/SideBySide", "View/Overlay"}) {
    auto b = BlockRegistry::global().create(t);
    ASSERT_TRUE(b) << t;
    EXPECT_TRUE(b->info().has(DesignerOnly)) << t;
  }
}

TEST(Viz, DrawPointsMatchesCircle) {
  cv::Mat bgr = load("fruits.jpg"), g = load("fruits.jpg", cv::IMREAD_GRAYSCALE);
  Points2D pts = {{10.4f, 20.6f}, {100, 200}, {300.5f, 50.2f}, {-5, 10}};
  for (const cv::Mat& img : {bgr, g})
    for (bool filled : {true, false}) {
      cv::Mat before = img.clone();
      Harness h("Draw/Points", designer());
      h.set("radius", std::int64_t{4}).set("filled", filled).set("thickness", std::int64_t{2});
      h.set("color", std::string("#10ff80")).input("image", img).input("points", pts);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want = bgrOf(img);
      for (const auto& p : pts)
        cv::circle(want, {cvRound(p.x), cvRound(p.y)}, 4, cv::Scalar(0x80, 0xff, 0x10), filled ? cv::FILLED : 2);
      EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
      EXPECT_EQ(diff(img, before), 0) << "the input is not drawn on";
    }
}

TEST(Viz, DrawKeypointsMatchesDrawKeypoints) {
  cv::Mat g = load("box.png", cv::IMREAD_GRAYSCALE);
  std::vector<cv::KeyPoint> kps;
  cv::ORB::create(200)->detect(g, kps);
  ASSERT_FALSE(kps.empty());
  cv::Mat bgr = bgrOf(g), bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  for (const cv::Mat& img : {g, bgr, bgra})
    for (bool rich : {false, true}) {
      Harness h("Draw/Keypoints", designer());
      h.set("rich", rich).set("color", std::string("#ff0000")).input("image", img).input("keypoints", kps);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::drawKeypoints(img, kps, want, cv::Scalar(0, 0, 255, 255),  // opaque on BGRA
                        rich ? cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS : cv::DrawMatchesFlags::DEFAULT);
      EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
    }
}

TEST(Viz, DrawLinesMatchesLine) {
  cv::Mat bgr = load("building.jpg");
  Segments segs = {{0, 0, 100, 100}, {10.6f, 200, 300, 20.2f}, {50, 50, 50, 300}};
  for (bool aa : {false, true}) {
    Harness h("Draw/Lines", designer());
    h.set("thickness", std::int64_t{3}).set("antialias", aa).input("image", bgr).input("segments", segs);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = bgr.clone();
    for (const auto& s : segs)
      cv::line(want, {cvRound(s[0]), cvRound(s[1])}, {cvRound(s[2]), cvRound(s[3])}, cv::Scalar(0, 0, 255), 3,
               aa ? cv::LINE_AA : cv::LINE_8);
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
  }
}

TEST(Viz, DrawCirclesMatchesCircle) {
  cv::Mat g = load("smarties.png", cv::IMREAD_GRAYSCALE);
  Circles cs = {{100, 100, 30}, {200.4f, 150.6f, 12.5f}};
  for (bool centers : {true, false}) {
    Harness h("Draw/Circles", designer());
    h.set("centers", centers).input("image", g).input("circles", cs);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = bgrOf(g);
    for (const auto& c : cs) {
      cv::Point p(cvRound(c[0]), cvRound(c[1]));
      cv::circle(want, p, cvRound(c[2]), cv::Scalar(0, 255, 0), 2);
      if (centers) cv::circle(want, p, 2, cv::Scalar(0, 255, 0), cv::FILLED);
    }
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
  }
}

TEST(Viz, DrawRectsMatchesRectangleAndPolylines) {
  cv::Mat bgr = load("fruits.jpg");
  Rects rs = {{10, 10, 100, 50}, {200, 100, 30, 30}};
  RotatedRects rr = {cv::RotatedRect({300, 200}, {80, 40}, 30), cv::RotatedRect({150, 300}, {50, 50}, -10)};
  for (int which : {1, 2, 3}) {
    Harness h("Draw/Rects", designer());
    h.input("image", bgr);
    if (which & 1) h.input("rects", rs);
    if (which & 2) h.input("rotatedrects", rr);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = bgr.clone();
    cv::Scalar yellow(0, 255, 255);
    if (which & 1)
      for (const auto& r : rs) cv::rectangle(want, r, yellow, 2);
    if (which & 2)
      for (const auto& r : rr) {
        cv::Point2f c[4];
        r.points(c);
        std::vector<cv::Point> poly;
        for (const auto& p : c) poly.emplace_back(cvRound(p.x), cvRound(p.y));
        cv::polylines(want, poly, true, yellow, 2);
      }
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0) << which;
  }
}

TEST(Viz, DrawContoursMatchesDrawContours) {
  cv::Mat g = load("pic1.png", cv::IMREAD_GRAYSCALE), bin;
  cv::threshold(g, bin, 128, 255, cv::THRESH_BINARY);
  Contours contours;
  cv::findContours(bin, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  ASSERT_GT(contours.size(), 2u);
  for (auto [index, filled] : {std::pair{-1, false}, {1, false}, {2, true}, {-1, true}}) {
    Harness h("Draw/Contours", designer());
    h.set("index", std::int64_t{index}).set("filled", filled).set("thickness", std::int64_t{3});
    h.set("color", std::string("#0000FF")).input("image", g).input("contours", contours);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = bgrOf(g);
    cv::drawContours(want, contours, index, cv::Scalar(255, 0, 0), filled ? cv::FILLED : 3);
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0) << index;
  }
  Harness h("Draw/Contours", designer());
  h.set("index", std::int64_t{9999}).input("image", g).input("contours", contours);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "parameter 'index' is 9999 but input 'contours' has")) << h.error();
}

TEST(Viz, DrawTextMatchesPutText) {
  cv::Mat bgr = load("messi5.jpg");
  for (bool linked : {false, true}) {
    Harness h("Draw/Text", designer());
    h.set("x", std::int64_t{20}).set("y", std::int64_t{60}).set("scale", 1.5).setText("font", "complex");
    h.set("text", std::string("parameter"));
    if (linked) h.input("text", std::string("area 12.5"));
    h.input("image", bgr);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want = bgr.clone();
    cv::putText(want, linked ? "area 12.5" : "parameter", {20, 60}, cv::FONT_HERSHEY_COMPLEX, 1.5,
                cv::Scalar(255, 255, 255), 2);
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
  }
}

TEST(Viz, DrawMatchesMatchesDrawMatches) {
  cv::Mat a = load("box.png", cv::IMREAD_GRAYSCALE), b = load("box_in_scene.png", cv::IMREAD_GRAYSCALE);
  auto orb = cv::ORB::create(300);
  KeyPoints ka, kb;
  cv::Mat da, db;
  orb->detectAndCompute(a, cv::noArray(), ka, da);
  orb->detectAndCompute(b, cv::noArray(), kb, db);
  Matches m;
  cv::BFMatcher(cv::NORM_HAMMING, true).match(da, db, m);
  ASSERT_FALSE(m.empty());
  for (bool only : {false, true}) {
    Harness h("Draw/Matches", designer());
    h.set("only_matched", only).input("image1", a).input("keypoints1", ka).input("image2", b);
    h.input("keypoints2", kb).input("matches", m);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want;
    cv::drawMatches(a, ka, b, kb, m, want, cv::Scalar(0, 255, 0), cv::Scalar(255, 0, 0), std::vector<char>(),
                    only ? cv::DrawMatchesFlags::NOT_DRAW_SINGLE_POINTS : cv::DrawMatchesFlags::DEFAULT);
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
  }
  // A gray and a colour image, rich keypoints.
  cv::Mat bc;
  cv::cvtColor(b, bc, cv::COLOR_GRAY2BGR);
  Harness mixed("Draw/Matches", designer());
  mixed.set("rich", true).input("image1", a).input("keypoints1", ka).input("image2", bc);
  mixed.input("keypoints2", kb).input("matches", m);
  ASSERT_TRUE(mixed.run()) << mixed.error();
  cv::Mat want;
  cv::drawMatches(a, ka, bc, kb, m, want, cv::Scalar(0, 255, 0, 255), cv::Scalar(255, 0, 0, 255), std::vector<char>(),
                  cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS);
  EXPECT_EQ(diff(mixed.out<cv::Mat>("image"), want), 0);
  Matches bad = {cv::DMatch(0, static_cast<int>(kb.size()), 1.0f)};
  Harness h("Draw/Matches", designer());
  h.input("image1", a).input("keypoints1", ka).input("image2", b).input("keypoints2", kb).input("matches", bad);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "match 0 of input 'matches' has trainIdx")) << h.error();
}

TEST(Viz, ColorMapMatchesApplyColorMap) {
  cv::Mat g = load("baboon.jpg", cv::IMREAD_GRAYSCALE), bgr = load("baboon.jpg");
  for (auto [name, code] : {std::pair{"jet", cv::COLORMAP_JET},
                            {"viridis", cv::COLORMAP_VIRIDIS},
                            {"turbo", cv::COLORMAP_TURBO},
                            {"bone", cv::COLORMAP_BONE}})
    for (const cv::Mat& img : {g, bgr}) {
      Harness h("View/ColorMap", designer());
      h.setText("map", name).input("image", img);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::applyColorMap(img, want, code);
      EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0) << name;
    }
  // Float and 16-bit images: min-max or a given range to 8 bits first.
  cv::Mat f, w;
  g.convertTo(f, CV_32F, 0.01, -0.5);
  g.convertTo(w, CV_16U, 200);
  for (const cv::Mat& img : {f, w}) {
    Harness mm("View/ColorMap", designer());
    mm.input("image", img);
    ASSERT_TRUE(mm.run()) << mm.error();
    cv::Mat eight, want;
    cv::normalize(img, eight, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::applyColorMap(eight, want, cv::COLORMAP_JET);
    EXPECT_EQ(diff(mm.out<cv::Mat>("image"), want), 0);
  }
  Harness r("View/ColorMap", designer());
  r.setText("scaling", "range").set("low", 0.0).set("high", 1.0).setText("map", "hot").input("image", f);
  ASSERT_TRUE(r.run()) << r.error();
  cv::Mat eight, want;
  f.convertTo(eight, CV_8U, 255.0, 0.0);
  cv::applyColorMap(eight, want, cv::COLORMAP_HOT);
  EXPECT_EQ(diff(r.out<cv::Mat>("image"), want), 0);
}

TEST(Viz, SideBySideScalesTheRightImageToTheLeftHeight) {
  cv::Mat left = load("fruits.jpg"), right = load("box.png", cv::IMREAD_GRAYSCALE);
  Harness h("View/SideBySide", designer());
  h.input("left", left).input("right", right);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat r3, scaled, want;
  cv::cvtColor(right, r3, cv::COLOR_GRAY2BGR);
  int w = cvRound(right.cols * static_cast<double>(left.rows) / right.rows);
  cv::resize(r3, scaled, cv::Size(w, left.rows), 0, 0, right.rows > left.rows ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::hconcat(left, scaled, want);
  EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
  // Equal heights: no scaling at all.
  Harness same("View/SideBySide", designer());
  same.input("left", left).input("right", left);
  ASSERT_TRUE(same.run());
  cv::Mat both;
  cv::hconcat(left, left, both);
  EXPECT_EQ(diff(same.out<cv::Mat>("image"), both), 0);
}

TEST(Viz, OverlayTintsTheMaskOnly) {
  cv::Mat bgr = load("fruits.jpg"), g = load("fruits.jpg", cv::IMREAD_GRAYSCALE), mask;
  cv::threshold(g, mask, 150, 255, cv::THRESH_BINARY);
  for (const cv::Mat& img : {bgr, g}) {
    cv::Mat before = img.clone();
    Harness h("View/Overlay", designer());
    h.set("alpha", 0.3).set("color", std::string("#00ff00")).input("image", img).input("mask", mask);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat base = bgrOf(img), blend, want = base.clone();
    cv::addWeighted(base, 0.7, cv::Mat(base.size(), CV_8UC3, cv::Scalar(0, 255, 0)), 0.3, 0, blend);
    blend.copyTo(want, mask);
    EXPECT_EQ(diff(h.out<cv::Mat>("image"), want), 0);
    EXPECT_EQ(diff(img, before), 0) << "the input is not drawn on";
  }
}

TEST(Viz, BadInputsAndColoursAreRefusedWithTheirName) {
  cv::Mat bgr = load("fruits.jpg"), empty, f(20, 20, CV_32FC3, cv::Scalar(0)), small(10, 10, CV_8UC1);
  cv::Mat w(20, 20, CV_16UC1, cv::Scalar(0));
  struct Case {
    const char* type;
    std::vector<std::pair<const char*, Value>> inputs;
    std::string message;
  };
  auto img = [](const cv::Mat& m) { return Value::make(type::Image, m); };
  std::vector<Case> cases = {
      {"Draw/Points",
       {{"image", img(empty)}, {"points", Value::make(type::Points2D, Points2D{})}},
       "input 'image' is empty"},
      {"Draw/Lines",
       {{"image", img(f)}, {"segments", Value::make(type::Segments, Segments{})}},
       "input 'image' must be 8-bit with 1, 3 or 4 channels, got CV_32FC3"},
      {"Draw/Circles",
       {{"image", img(bgr)}, {"circles", Value::make(type::Circles, Circles{{1, 1, -3}})}},
       "input 'circles' has a negative radius"},
      {"Draw/Rects", {{"image", img(bgr)}}, "link input 'rects' or 'rotatedrects'"},
      {"Draw/Keypoints",
       {{"image", img(w)}, {"keypoints", Value::make(type::KeyPoints, KeyPoints{})}},
       "input 'image' must be 8-bit"},
      {"Draw/Contours",
       {{"image", img(empty)}, {"contours", Value::make(type::Contours, Contours{})}},
       "input 'image' is empty"},
      {"Draw/Text", {{"image", img(f)}}, "input 'image' must be 8-bit"},
      {"View/ColorMap", {{"image", img(f)}}, "must be single-channel to be scaled to 8 bits"},
      {"View/ColorMap", {{"image", img(empty)}}, "input 'image' is empty"},
      {"View/SideBySide", {{"left", img(bgr)}, {"right", img(f)}}, "input 'right' must be 8-bit"},
      {"View/Overlay", {{"image", img(bgr)}, {"mask", img(small)}}, "input 'mask' is 10x10 but input 'image' is"},
      {"View/Overlay", {{"image", img(bgr)}, {"mask", img(bgr)}}, "input 'mask' must be 8-bit single-channel"},
  };
  for (const auto& c : cases) {
    Harness h(c.type, designer());
    for (const auto& [port, v] : c.inputs) h.inputValue(port, v);
    EXPECT_FALSE(h.run()) << c.type;
    EXPECT_TRUE(contains(h.error(), c.message)) << c.type << ": " << h.error();
  }
  for (const char* bad : {"red", "#12345", "#gg0000", "00ff00", ""}) {
    Harness h("Draw/Points", designer());
    h.set("color", std::string(bad)).input("image", bgr).input("points", Points2D{{1, 1}});
    EXPECT_FALSE(h.run()) << bad;
    EXPECT_TRUE(contains(h.error(), "parameter 'color': '" + std::string(bad) + "' is not a colour; write #rrggbb"))
        << h.error();
  }
  Harness range("View/ColorMap", designer());
  range.setText("scaling", "range").set("low", 5.0).set("high", 5.0).input("image", w);
  EXPECT_FALSE(range.run());
  EXPECT_TRUE(contains(range.error(), "parameter 'high'")) << range.error();
}

TEST(Viz, DrawingBlocksAreOffOutsideTheDesigner) {
  cv::Mat bgr = load("fruits.jpg");
  Harness h("Draw/Points");  // a headless run
  h.input("image", bgr).input("points", Points2D{{1, 1}});
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(h.output("image").empty()) << "designer-only blocks do not run headless";
}
