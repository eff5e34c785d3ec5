// Threshold and region blocks, each checked against the same OpenCV calls.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "SegTestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {
cv::Mat binarySmarties() {
  cv::Mat gray = sample("smarties.png", cv::IMREAD_GRAYSCALE), bin;
  cv::threshold(gray, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  return bin;
}
}  // namespace

TEST(Segmentation, ThresholdOtsuMatchesOpenCv) {
  cv::Mat gray = sample("sudoku.png", cv::IMREAD_GRAYSCALE), want;
  Harness h("Segmentation/Threshold");
  h.setText("method", "otsu").setText("type", "binary_inv").input("image", gray);
  ASSERT_TRUE(h.run()) << h.error();
  double level = cv::threshold(gray, want, 128, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want));
  EXPECT_DOUBLE_EQ(h.number("threshold"), level);
}

TEST(Segmentation, AdaptiveThresholdMatchesOpenCv) {
  cv::Mat gray = sample("sudoku.png", cv::IMREAD_GRAYSCALE);
  const char* methods[] = {"mean", "gaussian"};
  const char* types[] = {"binary", "binary_inv"};
  for (int m = 0; m < 2; ++m)
    for (int t = 0; t < 2; ++t)
      for (auto [block, c] : {std::pair{3, 0.0}, {11, 2.0}, {31, -5.5}}) {
        Harness h("Segmentation/AdaptiveThreshold");
        h.setText("method", methods[m]).setText("type", types[t]);
        h.set("blockSize", std::int64_t{block}).set("C", c).set("max", 200.0).input("image", gray);
        ASSERT_TRUE(h.run()) << h.error();
        cv::Mat want;
        cv::adaptiveThreshold(gray, want, 200, m ? cv::ADAPTIVE_THRESH_GAUSSIAN_C : cv::ADAPTIVE_THRESH_MEAN_C,
                              t ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY, block, c);
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << methods[m] << " " << types[t] << " " << block;
      }
  Harness h("Segmentation/AdaptiveThreshold");
  EXPECT_THROW(h.set("blockSize", std::int64_t{4}), ParamError) << "even block sizes are refused";
  EXPECT_THROW(h.set("blockSize", std::int64_t{1}), ParamError) << "block size 1 is refused";
}

TEST(Segmentation, ConnectedComponentsMatchesOpenCv) {
  for (const char* file : {"smarties.png", "pic1.png"}) {
    cv::Mat gray = sample(file, cv::IMREAD_GRAYSCALE), bin;
    cv::threshold(gray, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    for (int conn : {8, 4})
      for (bool drop : {true, false}) {
        Harness h("Segmentation/ConnectedComponents");
        h.setText("connectivity", std::to_string(conn)).set("dropBackground", drop).input("image", bin);
        ASSERT_TRUE(h.run()) << h.error();
        cv::Mat labels, stats, centroids;
        int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, conn, CV_32S);
        int first = drop ? 1 : 0;
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("labels"), labels)) << file << " " << conn;
        EXPECT_EQ(h.number("count"), n - first);
        const auto& areas = h.out<Numbers>("areas");
        const auto& boxes = h.out<Rects>("boxes");
        const auto& cents = h.out<Points2D>("centroids");
        ASSERT_EQ(areas.size(), static_cast<std::size_t>(n - first));
        ASSERT_EQ(boxes.size(), areas.size());
        ASSERT_EQ(cents.size(), areas.size());
        for (int i = first; i < n; ++i) {
          auto k = static_cast<std::size_t>(i - first);
          EXPECT_EQ(areas[k], stats.at<int>(i, cv::CC_STAT_AREA));
          EXPECT_EQ(boxes[k], cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)));
          // Centroids are doubles in OpenCV and floats in points2d: equal after the same conversion.
          EXPECT_EQ(cents[k].x, static_cast<float>(centroids.at<double>(i, 0)));
          EXPECT_EQ(cents[k].y, static_cast<float>(centroids.at<double>(i, 1)));
        }
      }
  }
}

TEST(Segmentation, DistanceTransformMatchesOpenCvForEveryMetricAndMask) {
  cv::Mat bin = binarySmarties();
  const char* dists[] = {"L2", "L1", "C"};
  const int cvDists[] = {cv::DIST_L2, cv::DIST_L1, cv::DIST_C};
  const char* masks[] = {"3", "5", "precise"};
  const int cvMasks[] = {cv::DIST_MASK_3, cv::DIST_MASK_5, cv::DIST_MASK_PRECISE};
  for (int d = 0; d < 3; ++d)
    for (int m = 0; m < 3; ++m) {
      Harness h("Segmentation/DistanceTransform");
      h.setText("distance", dists[d]).setText("mask", masks[m]).input("image", bin);
      ASSERT_TRUE(h.run()) << h.error();
      cv::Mat want;
      cv::distanceTransform(bin, want, cvDists[d], cvMasks[m], CV_32F);
      EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << dists[d] << " " << masks[m];
    }
}

TEST(Segmentation, WatershedMatchesOpenCvAndLeavesTheMarkersAlone) {
  cv::Mat img = sample("smarties.png");
  // Seeds: the cores of the sweets (distance peaks) and a frame of background.
  cv::Mat bin = binarySmarties(), dist, sure;
  cv::distanceTransform(bin, dist, cv::DIST_L2, 5);
  double maxDist = 0;
  cv::minMaxLoc(dist, nullptr, &maxDist);
  cv::threshold(dist, sure, 0.5 * maxDist, 255, cv::THRESH_BINARY);
  sure.convertTo(sure, CV_8U);
  cv::Mat markers;
  int n = cv::connectedComponents(sure, markers, 8, CV_32S);
  cv::rectangle(markers, cv::Rect(0, 0, markers.cols, markers.rows), cv::Scalar(n), 3);
  cv::Mat before = markers.clone();

  Harness h("Segmentation/Watershed");
  h.input("image", img).input("markers", markers);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat want = markers.clone();
  cv::watershed(img, want);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("markers"), want));
  EXPECT_TRUE(sameMat(markers, before)) << "the input markers were written into";
  EXPECT_GT(cv::countNonZero(want == -1), 0) << "no boundaries: the test's seeds are not meaningful";

  Harness small("Segmentation/Watershed");
  small.input("image", img).input("markers", cv::Mat(markers, cv::Rect(0, 0, 10, 10)));
  ASSERT_FALSE(small.run());
  EXPECT_TRUE(contains(small.error(),
                       "inputs 'image' (413x356 CV_8UC3) and 'markers' (10x10 CV_32SC1) must have the same size"))
      << small.error();
}

TEST(Segmentation, FloodFillMatchesOpenCvAndWorksOnACopy) {
  cv::Mat colour = sample("fruits.jpg"), gray, grayF;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(grayF, CV_32F, 1.0 / 255);
  struct Case {
    cv::Mat img;
    double lo, up, value;
  };
  for (const Case& c : {Case{colour, 20, 30, 255}, Case{gray, 5, 8, 0}, Case{grayF, 0.02, 0.03, 2.5}})
    for (int conn : {4, 8})
      for (bool fixed : {false, true}) {
        cv::Mat before = c.img.clone();
        Harness h("Segmentation/FloodFill");
        h.set("x", std::int64_t{200}).set("y", std::int64_t{150}).set("value", c.value);
        h.set("loDiff", c.lo).set("upDiff", c.up).setText("connectivity", std::to_string(conn));
        h.setText("range", fixed ? "fixed" : "floating").input("image", c.img);
        ASSERT_TRUE(h.run()) << h.error();

        cv::Mat want = c.img.clone(), mask = cv::Mat::zeros(c.img.rows + 2, c.img.cols + 2, CV_8U);
        int flags = conn | (255 << 8) | (fixed ? cv::FLOODFILL_FIXED_RANGE : 0);
        int area = cv::floodFill(want, mask, cv::Point(200, 150), cv::Scalar::all(c.value), nullptr,
                                 cv::Scalar::all(c.lo), cv::Scalar::all(c.up), flags);
        std::string what = cv::typeToString(c.img.type()) + " conn " + std::to_string(conn);
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("image"), want)) << what;
        EXPECT_TRUE(sameMat(h.out<cv::Mat>("mask"), mask(cv::Rect(1, 1, c.img.cols, c.img.rows)))) << what;
        EXPECT_EQ(h.number("area"), area) << what;
        EXPECT_GT(area, 1) << what << ": the test's seed fills nothing";
        EXPECT_TRUE(sameMat(c.img, before)) << what << ": the input was written into";
      }

  Harness out("Segmentation/FloodFill");
  out.set("x", std::int64_t{colour.cols}).input("image", colour);
  ASSERT_FALSE(out.run());
  EXPECT_TRUE(contains(out.error(), "lies outside the")) << out.error();
}

TEST(Segmentation, GrabCutMatchesOpenCvWithTheSameSeed) {
  cv::Mat img = sample("messi5.jpg");
  cv::Rect rect(60, 30, 300, 300);
  Harness h("Segmentation/GrabCut");
  h.set("x", std::int64_t{rect.x}).set("y", std::int64_t{rect.y});
  h.set("width", std::int64_t{rect.width}).set("height", std::int64_t{rect.height});
  h.set("iterations", std::int64_t{2}).input("image", img);
  ASSERT_TRUE(h.run()) << h.error();

  cv::Mat labels, bgd, fgd;
  cv::theRNG() = cv::RNG();  // the block seeds k-means the same way
  cv::grabCut(img, labels, rect, bgd, fgd, 2, cv::GC_INIT_WITH_RECT);
  cv::Mat fg = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("labels"), labels));
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("mask"), fg));
  int n = cv::countNonZero(fg);
  EXPECT_GT(n, 0);
  EXPECT_LT(n, rect.area());

  Harness again("Segmentation/GrabCut");
  again.set("x", std::int64_t{rect.x}).set("y", std::int64_t{rect.y});
  again.set("width", std::int64_t{rect.width}).set("height", std::int64_t{rect.height});
  again.set("iterations", std::int64_t{2}).input("image", img);
  ASSERT_TRUE(again.run()) << again.error();
  EXPECT_TRUE(sameMat(again.out<cv::Mat>("mask"), h.out<cv::Mat>("mask"))) << "equal inputs, different masks";

  Harness whole("Segmentation/GrabCut");
  whole.set("width", std::int64_t{img.cols}).set("height", std::int64_t{img.rows}).input("image", img);
  ASSERT_FALSE(whole.run());
  EXPECT_TRUE(contains(whole.error(), "covers the whole image")) << whole.error();
  Harness outside("Segmentation/GrabCut");
  outside.set("x", std::int64_t{img.cols + 5}).input("image", img);
  ASSERT_FALSE(outside.run());
  EXPECT_TRUE(contains(outside.error(), "lies outside")) << outside.error();
}
