// The demo nets a configurator opens first: each runs, and its results equal the same
// pipeline written with plain OpenCV.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/video.hpp>
#include <opencv2/videoio.hpp>

#include "TestUtil.h"
#include "logicnet/Lists.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {
std::unique_ptr<Net> demo(const std::string& name) { return loadNet(sourceDir() + "/nets/" + name); }

RunResult runOnce(Net& net) {
  Executor ex(net, {});
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);
  return r;
}

cv::Mat gray(const std::string& file) {
  cv::Mat g;
  cv::cvtColor(cv::imread(kData + "/" + file), g, cv::COLOR_BGR2GRAY);
  return g;
}
}  // namespace

TEST(DemoNets, EdgeDetection) {
  auto net = demo("edge-detection.inet");
  runOnce(*net);
  cv::Mat smooth, edges;
  cv::GaussianBlur(gray("building.jpg"), smooth, cv::Size(5, 5), 1.4, 1.4);
  cv::Canny(smooth, edges, 50, 150, 3, false);
  EXPECT_EQ(cv::norm(net->blockByName("canny")->output("edges").get<cv::Mat>(), edges, cv::NORM_INF), 0);
  EXPECT_EQ(number(*net->blockByName("edgePixels"), "count"), cv::countNonZero(edges));
  EXPECT_GT(cv::countNonZero(edges), 1000);
}

TEST(DemoNets, CountObjects) {
  auto net = demo("count-objects.inet");
  runOnce(*net);
  cv::Mat smooth, bin;
  cv::GaussianBlur(gray("smarties.png"), smooth, cv::Size(5, 5), 0);
  cv::threshold(smooth, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  cv::morphologyEx(bin, bin, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bin, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  int large = 0;
  for (const auto& c : contours) large += cv::contourArea(c) >= 300;
  double counted = number(*net->blockByName("large"), "count");
  EXPECT_EQ(counted, large);
  EXPECT_GE(counted, 8) << "the photo shows more than a handful of sweets";
  EXPECT_LE(counted, 40);
}

TEST(DemoNets, FaceDetection) {
  auto net = demo("face-detection.inet");
  runOnce(*net);
  cv::Mat eq;
  cv::equalizeHist(gray("messi5.jpg"), eq);
  cv::CascadeClassifier cascade("/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml");
  ASSERT_FALSE(cascade.empty());
  std::vector<cv::Rect> faces;
  cascade.detectMultiScale(eq, faces, 1.1, 5, 0, cv::Size(30, 30));
  // The block lists the boxes largest first (OpenCV's order varies with its threads).
  std::sort(faces.begin(), faces.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::make_tuple(-a.area(), a.y, a.x, a.width) < std::make_tuple(-b.area(), b.y, b.x, b.width);
  });
  const auto& got = net->blockByName("faces")->output("rects").get<Rects>();
  EXPECT_EQ(got, faces);
  EXPECT_GE(faces.size(), 1u) << "the photo shows a face";
}

TEST(DemoNets, FeatureMatchingWithHomography) {
  auto net = demo("feature-homography.inet");
  runOnce(*net);
  cv::Mat obj = cv::imread(kData + "/box.png", cv::IMREAD_GRAYSCALE), scene = cv::imread(kData + "/box_in_scene.png", cv::IMREAD_GRAYSCALE);
  auto orb = cv::ORB::create(1000);
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  orb->detectAndCompute(obj, cv::noArray(), k1, d1);
  orb->detectAndCompute(scene, cv::noArray(), k2, d2);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(d1, d2, knn, 2);
  std::vector<cv::DMatch> good;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) good.push_back(m[0]);
  std::vector<cv::Point2f> p1, p2;
  for (const auto& m : good) {
    p1.push_back(k1[static_cast<std::size_t>(m.queryIdx)].pt);
    p2.push_back(k2[static_cast<std::size_t>(m.trainIdx)].pt);
  }
  cv::Mat mask;
  cv::Mat H = cv::findHomography(p1, p2, cv::RANSAC, 3.0, mask, 2000, 0.995);
  EXPECT_EQ(number(*net->blockByName("match"), "count"), static_cast<double>(good.size()));
  EXPECT_EQ(number(*net->blockByName("homography"), "inliers"), cv::countNonZero(mask));
  const cv::Mat& got = net->blockByName("homography")->output("homography").get<cv::Mat>();
  EXPECT_LT(cv::norm(got, H, cv::NORM_INF), 1e-9);
  EXPECT_GE(cv::countNonZero(mask), 20) << "the box is found in the scene";
}

TEST(DemoNets, BackgroundSubtractionOnVideo) {
  auto net = demo("background-subtraction.inet");
  TempDir t;
  net->setParamText("write.path", t.file("mask.avi"));
  Executor ex(*net, {});
  cv::VideoCapture cap(kData + "/vtest.avi");
  auto mog = cv::createBackgroundSubtractorMOG2();
  cv::Mat frame, mask;
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(cap.read(frame));
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
    mog->apply(frame, mask);
    ASSERT_EQ(cv::norm(net->blockByName("background")->output("mask").get<cv::Mat>(), mask, cv::NORM_INF), 0) << "frame " << i;
    EXPECT_DOUBLE_EQ(number(*net->blockByName("foreground"), "count"), cv::countNonZero(mask));
  }
  EXPECT_EQ(number(*net->blockByName("write"), "frames"), 40);
}

TEST(DemoNets, ColorTrackingByHsvRange) {
  auto net = demo("color-tracking.inet");
  runOnce(*net);
  cv::Mat hsv, mask, clean;
  cv::cvtColor(cv::imread(kData + "/fruits.jpg"), hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(5, 150, 120), cv::Scalar(22, 255, 255), mask);
  cv::morphologyEx(mask, clean, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
  EXPECT_EQ(cv::norm(net->blockByName("clean")->output("image").get<cv::Mat>(), clean, cv::NORM_INF), 0);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(clean, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  Points2D want;
  for (const auto& c : contours)
    if (cv::contourArea(c) >= 500) {
      cv::Moments m = cv::moments(c);
      want.emplace_back(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
    }
  const auto& got = net->blockByName("where")->output("centroids").get<Points2D>();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_LT(cv::norm(got[i] - want[i]), 1e-3) << i;
  EXPECT_GE(want.size(), 1u) << "the photo shows an orange";
  EXPECT_EQ(number(*net->blockByName("coverage"), "count"), cv::countNonZero(clean));
}

// Every demo that segments an image gives a mask a user would keep: neither class a sliver
// (2 to 98 % foreground), and the objects counted where the picture says how many there are.
TEST(DemoNets, SegmentationDemosGiveMasksWorthKeeping) {
  struct Case {
    const char* net;
    const char* mask;   // block.port of the binary result
    int objects = -1;   // block.port "count" holds this many objects, when known
    const char* count = nullptr;
  };
  const Case cases[] = {
      {"gray-threshold.inet", "threshold.image"},
      {"otsu-by-feedback.inet", "threshold.image"},
      {"entropy-threshold.inet", "threshold.image"},
      {"goal-area.inet", "threshold.image"},
      {"cascaded.inet", "segment.mask"},
      {"count-objects.inet", "despeckle.image", 13, "large.count"},  // the sweets of smarties.png
      {"color-tracking.inet", "clean.image"},
  };
  for (const Case& c : cases) {
    auto net = demo(c.net);
    for (const char* sink : {"save", "write"})
      if (Block* b = net->blockByName(sink)) net->removeBlock(b->id());
    runOnce(*net);
    const std::string mask(c.mask);
    const Block* b = net->blockByName(mask.substr(0, mask.find('.')));
    ASSERT_TRUE(b) << c.net << ": " << c.mask;
    const cv::Mat& m = b->output(mask.substr(mask.find('.') + 1)).get<cv::Mat>();
    ASSERT_EQ(m.type(), CV_8UC1) << c.net;
    const double share = cv::countNonZero(m) / static_cast<double>(m.total());
    EXPECT_GT(share, 0.02) << c.net;
    EXPECT_LT(share, 0.98) << c.net;
    if (c.count) {
      const std::string port(c.count);
      const Block* counter = net->blockByName(port.substr(0, port.find('.')));
      ASSERT_TRUE(counter) << c.net;
      EXPECT_EQ(number(*counter, port.substr(port.find('.') + 1).c_str()), c.objects) << c.net;
    }
    std::cout << c.net << ": " << 100 * share << " % foreground\n";
  }
}

// A sub-net mapped over the objects found: one mean colour per sweet, each the mean of the
// sweet's own pixels, and the sweets' colours are the many colours of smarties.png.
TEST(DemoNets, ObjectColoursGivesOneColourPerObject) {
  auto net = demo("object-colours.inet");
  runOnce(*net);
  const auto& rects = net->blockByName("boxes")->output("rects").get<Rects>();
  const cv::Mat& mask = net->blockByName("despeckle")->output("image").get<cv::Mat>();
  const cv::Mat image = cv::imread(kData + "/smarties.png");
  const std::vector<Value> colours = elementsOf(net->blockByName("colours")->output("colour"));
  ASSERT_EQ(rects.size(), 13u);
  ASSERT_EQ(colours.size(), rects.size());
  std::set<int> hues;
  for (std::size_t i = 0; i < rects.size(); ++i) {
    const cv::Scalar want = cv::mean(image(rects[i]), mask(rects[i]));
    const auto& got = colours[i].get<Numbers>();
    ASSERT_EQ(got.size(), 3u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[static_cast<std::size_t>(c)], want[c], 1e-9) << "sweet " << i;
    // Not the white table: a saturated colour.
    EXPECT_GT(*std::max_element(got.begin(), got.end()) - *std::min_element(got.begin(), got.end()), 30) << "sweet " << i;
    cv::Mat px(1, 1, CV_8UC3, cv::Scalar(got[0], got[1], got[2])), hsv;
    cv::cvtColor(px, hsv, cv::COLOR_BGR2HSV);
    hues.insert(hsv.at<cv::Vec3b>(0, 0)[0] / 15);  // 30-degree bins of OpenCV's 0..180 hue
  }
  EXPECT_GE(hues.size(), 4u) << "the sweets come in several colours";
}

TEST(DemoNets, EveryDemoNetRunsWithInetRun) {
  // A copy of nets/ in a temporary folder: nets write their files to ../out/, which is then
  // the temporary folder's out/ and not the source tree's.
  TempDir t;
  const auto nets = t.path / "nets";
  std::filesystem::copy(sourceDir() + "/nets", nets, std::filesystem::copy_options::recursive);
  std::filesystem::create_directories(t.path / "out");
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(nets)) {
    if (e.path().extension() != ".inet") continue;
    std::string cmd = std::string(INET_RUN) + " " + e.path().string() + " --frames 3 --quiet";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ++count;
  }
  EXPECT_GE(count, 7);
}
