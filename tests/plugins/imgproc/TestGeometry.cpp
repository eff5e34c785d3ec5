// Geometry blocks against the same OpenCV calls.

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

namespace {
const char* kInterpolations[] = {"nearest", "linear", "cubic", "area", "lanczos4", "linear_exact", "nearest_exact"};
const int kCvInterpolations[] = {cv::INTER_NEAREST,  cv::INTER_LINEAR,       cv::INTER_CUBIC,        cv::INTER_AREA,
                                 cv::INTER_LANCZOS4, cv::INTER_LINEAR_EXACT, cv::INTER_NEAREST_EXACT};
}  // namespace

TEST(Geometry, ResizeToSizeMatchesForEveryInterpolation) {
  cv::Mat bgr = sample("fruits.jpg");
  for (int i = 0; i < 7; ++i) {
    Harness h("Geometry/Resize");
    h.set("width", std::int64_t{333}).set("height", std::int64_t{201}).setText("interpolation", kInterpolations[i]);
    cv::Mat want;
    cv::resize(bgr, want, cv::Size(333, 201), 0, 0, kCvInterpolations[i]);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << kInterpolations[i];
  }
}

TEST(Geometry, ResizeByFactorMatches) {
  cv::Mat gray = sample("fruits.jpg", cv::IMREAD_GRAYSCALE);
  for (auto [fx, fy] : {std::pair{0.5, 0.5}, {1.7, 0.3}, {2.0, 2.0}}) {
    Harness h("Geometry/Resize");
    h.setText("mode", "scale").set("fx", fx).set("fy", fy).setText("interpolation", "cubic");
    cv::Mat want;
    cv::resize(gray, want, cv::Size(), fx, fy, cv::INTER_CUBIC);
    EXPECT_TRUE(sameMat(runOn(h, gray), want)) << fx << " " << fy;
  }
  Harness h("Geometry/Resize");
  h.setText("mode", "scale").set("fx", 0.001).set("fy", 0.5);
  h.input("image", cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)));  // 100 * 0.001 rounds to 0 columns
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "leaves no pixels")) << h.error();
}

TEST(Geometry, CropSharesThePixelsOfTheInput) {
  cv::Mat bgr = sample("fruits.jpg");
  Harness h("Geometry/Crop");
  h.set("x", std::int64_t{10})
      .set("y", std::int64_t{20})
      .set("width", std::int64_t{100})
      .set("height", std::int64_t{50});
  cv::Mat got = runOn(h, bgr);
  cv::Rect r(10, 20, 100, 50);
  EXPECT_TRUE(sameMat(got, bgr(r)));
  EXPECT_EQ(got.data, bgr.ptr(20, 10));  // a view, not a copy
  // The whole image is a valid rectangle.
  Harness all("Geometry/Crop");
  all.set("width", std::int64_t{bgr.cols}).set("height", std::int64_t{bgr.rows});
  EXPECT_TRUE(sameMat(runOn(all, bgr), bgr));
}

// The rectangle at input 'rect' (one element of a rects list) wins over the parameters.
TEST(Geometry, CropTakesItsRectangleFromItsInput) {
  cv::Mat bgr = sample("fruits.jpg");
  Harness h("Geometry/Crop");
  h.set("width", std::int64_t{5}).input("image", bgr).input("rect", cv::Rect(30, 40, 64, 32), "rect");
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), bgr(cv::Rect(30, 40, 64, 32))));
  h.input("rect", cv::Rect(500, 40, 64, 32), "rect");
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'rect': rectangle 64x32 at (500, 40) lies outside the 512x480 image")) << h.error();
  h.input("rect", cv::Rect(3, 4, 0, 10), "rect");
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'rect' is an empty rectangle")) << h.error();
}

TEST(Geometry, CropOutsideTheImageIsRefused) {
  cv::Mat gray(100, 200, CV_8UC1, cv::Scalar(1));
  for (auto [x, y, w, hh] : {std::tuple{150, 0, 51, 10}, {0, 95, 10, 6}, {300, 300, 1, 1}}) {
    Harness h("Geometry/Crop");
    h.set("x", std::int64_t{x}).set("y", std::int64_t{y}).set("width", std::int64_t{w}).set("height", std::int64_t{hh});
    h.input("image", gray);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "lies outside the 200x100 image")) << h.error();
  }
}

TEST(Geometry, FlipMatchesEveryAxis) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [axis, code] : {std::pair{"horizontal", 1}, {"vertical", 0}, {"both", -1}}) {
    Harness h("Geometry/Flip");
    h.setText("axis", axis);
    cv::Mat want;
    cv::flip(bgr, want, code);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << axis;
  }
}

TEST(Geometry, RotateMatchesEveryAngle) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [angle, code] : {std::pair{"cw90", cv::ROTATE_90_CLOCKWISE},
                             {"cw180", cv::ROTATE_180},
                             {"cw270", cv::ROTATE_90_COUNTERCLOCKWISE}}) {
    Harness h("Geometry/Rotate");
    h.setText("angle", angle);
    cv::Mat want;
    cv::rotate(bgr, want, code);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << angle;
  }
}

TEST(Geometry, RotateAngleMatchesWarpAffine) {
  cv::Mat bgr = sample("fruits.jpg");
  cv::Point2f centre((bgr.cols - 1) / 2.0f, (bgr.rows - 1) / 2.0f);
  for (auto [angle, scale] : {std::pair{30.0, 1.0}, {-115.0, 0.7}, {0.0, 1.0}}) {
    Harness h("Geometry/RotateAngle");
    h.set("angle", angle).set("scale", scale).setText("interpolation", "cubic").setText("border", "replicate");
    cv::Mat got = runOn(h, bgr);
    cv::Mat m = cv::getRotationMatrix2D(centre, angle, scale), want;
    cv::warpAffine(bgr, want, m, bgr.size(), cv::INTER_CUBIC, cv::BORDER_REPLICATE);
    EXPECT_TRUE(sameMat(got, want)) << angle;
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("matrix"), m));
  }
}

TEST(Geometry, RotateAngleExpandKeepsTheWholeImage) {
  cv::Mat bgr = sample("fruits.jpg");
  Harness h("Geometry/RotateAngle");
  h.set("angle", 90.0).set("expand", true).set("value", 7.0);
  cv::Mat got = runOn(h, bgr);
  // A quarter turn of the whole image: the size swaps, and every pixel lands on the grid, so
  // the result is exactly cv::rotate's (counter-clockwise for a positive angle).
  cv::Mat want;
  cv::rotate(bgr, want, cv::ROTATE_90_COUNTERCLOCKWISE);
  EXPECT_TRUE(sameMat(got, want));
  // Any angle: the output is the bounding box of the rotated image, warped by the matrix output.
  Harness h2("Geometry/RotateAngle");
  h2.set("angle", 30.0).set("expand", true);
  got = runOn(h2, bgr);
  double c = std::cos(CV_PI / 6), s = std::sin(CV_PI / 6);
  EXPECT_EQ(got.cols, static_cast<int>(std::ceil(bgr.rows * s + bgr.cols * c - 1e-9)));
  EXPECT_EQ(got.rows, static_cast<int>(std::ceil(bgr.rows * c + bgr.cols * s - 1e-9)));
  cv::warpAffine(bgr, want, h2.out<cv::Mat>("matrix"), got.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  EXPECT_TRUE(sameMat(got, want));
}

TEST(Geometry, PadMatchesCopyMakeBorderForEveryBorder) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [border, code] : {std::pair{"constant", cv::BORDER_CONSTANT},
                              {"reflect101", cv::BORDER_REFLECT_101},
                              {"replicate", cv::BORDER_REPLICATE},
                              {"reflect", cv::BORDER_REFLECT},
                              {"wrap", cv::BORDER_WRAP}}) {
    Harness h("Geometry/Pad");
    h.set("top", std::int64_t{3}).set("bottom", std::int64_t{0}).set("left", std::int64_t{17});
    h.set("right", std::int64_t{900}).setText("border", border).set("value", 42.0);
    cv::Mat want;
    cv::copyMakeBorder(bgr, want, 3, 0, 17, 900, code, cv::Scalar::all(42));
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << border;
  }
}

TEST(Geometry, WarpAffineMatchesForMatrixDepthsAndFlags) {
  cv::Mat bgr = sample("fruits.jpg");
  cv::Mat m64 = (cv::Mat_<double>(2, 3) << 0.9, 0.2, -15, -0.1, 1.1, 30), m32;
  m64.convertTo(m32, CV_32F);
  for (const cv::Mat& m : {m64, m32})
    for (bool inverse : {false, true}) {
      Harness h("Geometry/WarpAffine");
      h.set("width", std::int64_t{300}).set("inverse", inverse).setText("border", "reflect").input("matrix", m);
      cv::Mat want, md;
      m.convertTo(md, CV_64F);
      cv::warpAffine(bgr, want, md, cv::Size(300, bgr.rows), cv::INTER_LINEAR | (inverse ? cv::WARP_INVERSE_MAP : 0),
                     cv::BORDER_REFLECT);
      EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << cv::typeToString(m.type()) << " inverse " << inverse;
    }
}

TEST(Geometry, WarpPerspectiveMatchesAHomography) {
  cv::Mat bgr = sample("box_in_scene.png");
  cv::Point2f from[] = {{0, 0}, {300, 0}, {300, 200}, {0, 200}};
  cv::Point2f to[] = {{10, 20}, {280, 5}, {310, 230}, {-5, 190}};
  cv::Mat hm = cv::getPerspectiveTransform(from, to);
  Harness h("Geometry/WarpPerspective");
  h.set("width", std::int64_t{320}).set("height", std::int64_t{240}).setText("interpolation", "nearest");
  h.set("value", 255.0).input("matrix", hm);
  cv::Mat want;
  cv::warpPerspective(bgr, want, hm, cv::Size(320, 240), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar::all(255));
  EXPECT_TRUE(sameMat(runOn(h, bgr), want));
}

TEST(Geometry, WarpsRefuseMatricesOfTheWrongShape) {
  cv::Mat gray(50, 50, CV_8UC1, cv::Scalar(3));
  for (auto [type, m] : {std::pair{"Geometry/WarpAffine", cv::Mat(cv::Mat::eye(3, 3, CV_64F))},
                         {"Geometry/WarpPerspective", cv::Mat(cv::Mat::eye(2, 3, CV_64F))},
                         {"Geometry/WarpAffine", cv::Mat()}}) {
    Harness h(type);
    h.input("image", gray).input("matrix", m);
    ASSERT_FALSE(h.run()) << type;
    EXPECT_TRUE(contains(h.error(), "input 'matrix' must be a")) << h.error();
  }
  cv::Mat nan = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, NAN, 0);
  Harness h("Geometry/WarpAffine");
  h.input("image", gray).input("matrix", nan);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "NaN")) << h.error();
}

TEST(Geometry, RemapMatchesForEveryMapFormat) {
  cv::Mat bgr = sample("fruits.jpg");
  // A mirrored and slightly waved map of a smaller output.
  cv::Mat mx(200, 300, CV_32FC1), my(200, 300, CV_32FC1);
  for (int y = 0; y < mx.rows; ++y)
    for (int x = 0; x < mx.cols; ++x) {
      mx.at<float>(y, x) = static_cast<float>(bgr.cols - 1 - 1.5 * x + 3 * std::sin(y / 7.0));
      my.at<float>(y, x) = static_cast<float>(1.2 * y + 2 * std::cos(x / 5.0));
    }
  cv::Mat xy, fixed, frac;
  cv::merge(std::vector<cv::Mat>{mx, my}, xy);
  cv::convertMaps(mx, my, fixed, frac, CV_16SC2);
  struct Case {
    const char* name;
    cv::Mat map1, map2;
  };
  for (const Case& c : {Case{"32FC1 pair", mx, my}, Case{"32FC2", xy, {}}, Case{"16SC2 + 16UC1", fixed, frac},
                        Case{"16SC2 alone", fixed, {}}}) {
    Harness h("Geometry/Remap");
    h.setText("border", "wrap").input("map1", c.map1);
    if (!c.map2.empty()) h.input("map2", c.map2);
    cv::Mat want;
    // (A fixed-point map alone is the nearest-neighbour form: OpenCV's linear interpolation
    // of it without its fraction table is undefined, so the block uses nearest.)
    const bool whole = c.map1.type() == CV_16SC2 && c.map2.empty();
    cv::remap(bgr, want, c.map1, c.map2, whole ? cv::INTER_NEAREST : cv::INTER_LINEAR, cv::BORDER_WRAP);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << c.name;
  }
  Harness h("Geometry/Remap");
  h.input("image", bgr).input("map1", mx);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'map2' (y coordinates) is needed")) << h.error();
}

TEST(Geometry, PyrDownAndPyrUpMatch) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [border, code] : {std::pair{"reflect101", cv::BORDER_REFLECT_101},
                              {"replicate", cv::BORDER_REPLICATE},
                              {"reflect", cv::BORDER_REFLECT}}) {
    Harness h("Geometry/PyrDown");
    h.setText("border", border);
    cv::Mat want;
    cv::pyrDown(bgr, want, cv::Size(), code);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << border;
  }
  Harness up("Geometry/PyrUp");
  cv::Mat want;
  cv::pyrUp(bgr, want);
  EXPECT_TRUE(sameMat(runOn(up, bgr), want));
  EXPECT_EQ(want.size(), cv::Size(bgr.cols * 2, bgr.rows * 2));
}
