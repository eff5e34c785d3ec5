// The features blocks, each checked against the same calls to plain OpenCV.

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {

cv::Mat load(const std::string& name, int mode = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, mode);
  EXPECT_FALSE(m.empty()) << name;
  return m;
}

void expectSameKeypoints(const KeyPoints& a, const KeyPoints& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pt, b[i].pt) << i;
    EXPECT_EQ(a[i].size, b[i].size) << i;
    EXPECT_EQ(a[i].angle, b[i].angle) << i;
    EXPECT_EQ(a[i].response, b[i].response) << i;
    EXPECT_EQ(a[i].octave, b[i].octave) << i;
  }
}

void expectSameMatches(const Matches& a, const Matches& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].queryIdx, b[i].queryIdx) << i;
    EXPECT_EQ(a[i].trainIdx, b[i].trainIdx) << i;
    EXPECT_EQ(a[i].distance, b[i].distance) << i;
  }
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

}  // namespace

TEST(Features, HarrisCornersMatchOpenCv) {
  cv::Mat gray = load("sudoku.png", cv::IMREAD_GRAYSCALE);
  for (bool localMaxima : {true, false}) {
    Harness h("Features/HarrisCorners");
    h.set("blockSize", std::int64_t{3}).set("ksize", std::int64_t{5}).set("k", 0.05).set("threshold", 0.02);
    h.set("localMaxima", localMaxima).input("image", gray);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat response, dilated;
    cv::cornerHarris(gray, response, 3, 5, 0.05);
    double maxVal = 0;
    cv::minMaxLoc(response, nullptr, &maxVal);
    cv::dilate(response, dilated, cv::Mat());
    Points2D want;
    for (int y = 0; y < response.rows; ++y)
      for (int x = 0; x < response.cols; ++x) {
        float r = response.at<float>(y, x);
        if (r > static_cast<float>(0.02 * maxVal) && (!localMaxima || r >= dilated.at<float>(y, x)))
          want.emplace_back(static_cast<float>(x), static_cast<float>(y));
      }
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("response"), response));
    EXPECT_EQ(h.out<Points2D>("points"), want);
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
    EXPECT_GT(want.size(), 10u);
  }
}

TEST(Features, HarrisRefusesEvenKsize) {
  Harness h("Features/HarrisCorners");
  EXPECT_THROW(h.set("ksize", std::int64_t{4}), ParamError);
  EXPECT_THROW(h.set("ksize", std::int64_t{9}), ParamError);
}

TEST(Features, ShiTomasiMatchesGoodFeaturesToTrack) {
  cv::Mat gray = load("building.jpg", cv::IMREAD_GRAYSCALE);
  cv::Mat mask = cv::Mat::zeros(gray.size(), CV_8UC1);
  mask(cv::Rect(0, 0, gray.cols / 2, gray.rows)) = 255;
  for (bool withMask : {false, true}) {
    Harness h("Features/ShiTomasiCorners");
    h.set("maxCorners", std::int64_t{200}).set("quality", 0.02).set("minDistance", 7.0).input("image", gray);
    if (withMask) h.input("mask", mask);
    ASSERT_TRUE(h.run()) << h.error();
    Points2D want;
    cv::goodFeaturesToTrack(gray, want, 200, 0.02, 7.0, withMask ? mask : cv::Mat(), 3, false, 0.04);
    EXPECT_EQ(h.out<Points2D>("points"), want);
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
    EXPECT_FALSE(want.empty());
  }
}

TEST(Features, OrbMatchesOpenCvOnBox) {
  cv::Mat box = load("box.png", cv::IMREAD_GRAYSCALE);
  Harness h("Features/ORB");
  h.set("nfeatures", std::int64_t{700}).set("scaleFactor", 1.3).set("fastThreshold", std::int64_t{15});
  h.input("image", box);
  ASSERT_TRUE(h.run()) << h.error();
  KeyPoints want;
  cv::Mat wantDesc;
  cv::ORB::create(700, 1.3f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 15)
      ->detectAndCompute(box, cv::noArray(), want, wantDesc);
  expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("descriptors"), wantDesc));
  EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  EXPECT_GT(want.size(), 100u);
}

TEST(Features, AkazeMatchesOpenCvForBinaryAndFloatDescriptors) {
  cv::Mat box = load("box.png");
  for (auto [name, kind] : {std::pair{"mldb", cv::AKAZE::DESCRIPTOR_MLDB}, {"kaze", cv::AKAZE::DESCRIPTOR_KAZE}}) {
    Harness h("Features/AKAZE");
    h.setText("descriptor", name).set("threshold", 0.002).input("image", box);
    ASSERT_TRUE(h.run()) << h.error();
    KeyPoints want;
    cv::Mat wantDesc;
    cv::AKAZE::create(kind, 0, 3, 0.002f, 4, 4, cv::KAZE::DIFF_PM_G2)
        ->detectAndCompute(box, cv::noArray(), want, wantDesc);
    expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("descriptors"), wantDesc)) << name;
    EXPECT_GT(want.size(), 50u);
  }
}

TEST(Features, AkazeRefusesDescriptorTooLongForItsChannels) {
  Harness h("Features/AKAZE");
  h.set("descriptorSize", std::int64_t{200}).set("descriptorChannels", std::int64_t{1});
  h.input("image", load("box.png", cv::IMREAD_GRAYSCALE));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "at most 162 bits")) << h.error();
}

TEST(Features, SiftMatchesOpenCv) {
  cv::Mat box = load("box.png", cv::IMREAD_GRAYSCALE);
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  mask(cv::Rect(20, 20, box.cols - 40, box.rows - 40)) = 1;
  Harness h("Features/SIFT");
  h.set("nfeatures", std::int64_t{300}).set("contrastThreshold", 0.03).input("image", box).input("mask", mask);
  ASSERT_TRUE(h.run()) << h.error();
  KeyPoints want;
  cv::Mat wantDesc;
  cv::SIFT::create(300, 3, 0.03, 10, 1.6)->detectAndCompute(box, mask, want, wantDesc);
  expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("descriptors"), wantDesc));
  EXPECT_EQ(wantDesc.type(), CV_32FC1);
}

namespace {
struct Views {
  KeyPoints kp1, kp2;
  cv::Mat d1, d2;
};
Views orbViews() {
  Views v;
  auto orb = cv::ORB::create(1000);
  orb->detectAndCompute(load("box.png", cv::IMREAD_GRAYSCALE), cv::noArray(), v.kp1, v.d1);
  orb->detectAndCompute(load("box_in_scene.png", cv::IMREAD_GRAYSCALE), cv::noArray(), v.kp2, v.d2);
  return v;
}
}  // namespace

TEST(Features, MatchDescriptorsMatchesBFMatcher) {
  Views v = orbViews();
  {  // ratio test, norm chosen from the 8-bit descriptors: Hamming
    Harness h("Features/MatchDescriptors");
    h.set("ratio", 0.8).input("query", v.d1).input("train", v.d2);
    ASSERT_TRUE(h.run()) << h.error();
    std::vector<Matches> knn;
    cv::BFMatcher(cv::NORM_HAMMING).knnMatch(v.d1, v.d2, knn, 2);
    Matches want;
    for (const auto& p : knn)
      if (p.size() == 2 && p[0].distance < 0.8 * p[1].distance) want.push_back(p[0]);
    expectSameMatches(h.out<Matches>("matches"), want);
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
    EXPECT_GT(want.size(), 20u);
  }
  {  // cross check
    Harness h("Features/MatchDescriptors");
    h.set("ratio", 0.0).set("crossCheck", true).input("query", v.d1).input("train", v.d2);
    ASSERT_TRUE(h.run()) << h.error();
    Matches want;
    cv::BFMatcher(cv::NORM_HAMMING, true).match(v.d1, v.d2, want);
    expectSameMatches(h.out<Matches>("matches"), want);
  }
  {  // float descriptors: L2
    KeyPoints k1, k2;
    cv::Mat f1, f2;
    auto sift = cv::SIFT::create(300);
    sift->detectAndCompute(load("box.png", cv::IMREAD_GRAYSCALE), cv::noArray(), k1, f1);
    sift->detectAndCompute(load("box_in_scene.png", cv::IMREAD_GRAYSCALE), cv::noArray(), k2, f2);
    Harness h("Features/MatchDescriptors");
    h.set("ratio", 0.0).input("query", f1).input("train", f2);
    ASSERT_TRUE(h.run()) << h.error();
    Matches want;
    cv::BFMatcher(cv::NORM_L2).match(f1, f2, want);
    expectSameMatches(h.out<Matches>("matches"), want);
  }
}

TEST(Features, MatchDescriptorsRefusesWrongNormAndMixedTypes) {
  Views v = orbViews();
  cv::Mat f(10, 32, CV_32FC1, cv::Scalar(1));
  struct Case {
    const char* norm;
    cv::Mat query, train;
    bool cross;
    const char* message;
  } cases[] = {
      {"l2", v.d1, v.d2, false, "l1 and l2 norms need float descriptors"},
      {"hamming", f, f, false, "Hamming norms need 8-bit descriptors"},
      {"auto", v.d1, f, false, "same type and width"},
      {"auto", v.d1, v.d2, true, "crossCheck needs ratio 0"},
  };
  for (const auto& c : cases) {
    Harness h("Features/MatchDescriptors");
    h.setText("norm", c.norm).set("crossCheck", c.cross).input("query", c.query).input("train", c.train);
    ASSERT_FALSE(h.run()) << c.message;
    EXPECT_TRUE(contains(h.error(), c.message)) << h.error();
  }
  Harness h("Features/MatchDescriptors");
  h.input("query", cv::Mat()).input("train", v.d2);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("count"), 0);
}

TEST(Features, FindHomographyMatchesOpenCvOnBoxInScene) {
  Views v = orbViews();
  std::vector<Matches> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(v.d1, v.d2, knn, 2);
  Matches good;
  for (const auto& p : knn)
    if (p.size() == 2 && p[0].distance < 0.8 * p[1].distance) good.push_back(p[0]);
  ASSERT_GE(good.size(), 4u);

  Harness h("Features/FindHomography");
  h.set("threshold", 4.0).input("keypoints1", v.kp1).input("keypoints2", v.kp2).input("matches", good);
  ASSERT_TRUE(h.run()) << h.error();

  std::vector<cv::Point2f> from, to;
  for (const auto& m : good) {
    from.push_back(v.kp1[static_cast<std::size_t>(m.queryIdx)].pt);
    to.push_back(v.kp2[static_cast<std::size_t>(m.trainIdx)].pt);
  }
  std::vector<unsigned char> mask;
  // RANSAC in OpenCV seeds its generator with a fixed value, so the result is reproducible exactly.
  cv::Mat want = cv::findHomography(from, to, cv::RANSAC, 4.0, mask, 2000, 0.995);
  Matches inliers;
  for (std::size_t i = 0; i < good.size(); ++i)
    if (mask[i]) inliers.push_back(good[i]);
  const cv::Mat& got = h.out<cv::Mat>("homography");
  ASSERT_EQ(got.size(), cv::Size(3, 3));
  EXPECT_TRUE(sameMat(got, want));
  EXPECT_EQ(h.number("inliers"), static_cast<double>(inliers.size()));
  expectSameMatches(h.out<Matches>("inlierMatches"), inliers);
  EXPECT_GE(inliers.size(), 10u);
}

TEST(Features, FindHomographyNeedsFourMatches) {
  KeyPoints kp(5, cv::KeyPoint(1, 2, 3));
  Harness h("Features/FindHomography");
  h.input("keypoints1", kp).input("keypoints2", kp).input("matches", Matches{{0, 0, 1.f}, {1, 1, 1.f}, {2, 2, 1.f}});
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "needs at least 4 matches to estimate a homography, got 3")) << h.error();

  Harness bad("Features/FindHomography");
  bad.input("keypoints1", kp).input("keypoints2", kp);
  bad.input("matches", Matches{{0, 0, 1.f}, {1, 1, 1.f}, {2, 2, 1.f}, {3, 9, 1.f}});
  ASSERT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "refers to a keypoint that does not exist")) << bad.error();
}

TEST(Features, MatchTemplateMatchesOpenCvForEveryMethod) {
  cv::Mat image = load("messi5.jpg");
  cv::Rect where(210, 90, 60, 70);
  cv::Mat templ = image(where).clone();
  const char* names[] = {"sqdiff", "sqdiff_normed", "ccorr", "ccorr_normed", "ccoeff", "ccoeff_normed"};
  for (int method = 0; method < 6; ++method) {
    Harness h("Features/MatchTemplate");
    h.setText("method", names[method]).input("image", image).input("template", templ);
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want;
    cv::matchTemplate(image, templ, want, method);
    double minV, maxV;
    cv::Point minL, maxL;
    cv::minMaxLoc(want, &minV, &maxV, &minL, &maxL);
    bool low = method == cv::TM_SQDIFF || method == cv::TM_SQDIFF_NORMED;
    cv::Point best = low ? minL : maxL;
    EXPECT_TRUE(sameMat(h.out<cv::Mat>("result"), want)) << names[method];
    EXPECT_EQ(h.out<Points2D>("location"), (Points2D{cv::Point2f(best)})) << names[method];
    EXPECT_EQ(h.out<Rects>("rect"), (Rects{cv::Rect(best, templ.size())}));
    EXPECT_EQ(h.number("score"), low ? minV : maxV);
    if (method != cv::TM_CCORR) {
      EXPECT_EQ(best, where.tl()) << names[method];
    }
  }
}

TEST(Features, FastMatchesOpenCvForEveryType) {
  cv::Mat gray = load("building.jpg", cv::IMREAD_GRAYSCALE);
  cv::Mat mask = cv::Mat::zeros(gray.size(), CV_8UC1);
  mask(cv::Rect(gray.cols / 4, 0, gray.cols / 2, gray.rows)) = 255;
  const char* names[] = {"9_16", "7_12", "5_8"};
  const cv::FastFeatureDetector::DetectorType types[] = {
      cv::FastFeatureDetector::TYPE_9_16, cv::FastFeatureDetector::TYPE_7_12, cv::FastFeatureDetector::TYPE_5_8};
  for (int t = 0; t < 3; ++t) {
    Harness h("Features/FAST");
    h.set("threshold", std::int64_t{25}).setText("type", names[t]).input("image", gray).input("mask", mask);
    ASSERT_TRUE(h.run()) << h.error();
    KeyPoints want;
    cv::FastFeatureDetector::create(25, true, types[t])->detect(gray, want, mask);
    expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
    EXPECT_TRUE(t == 2 || want.size() > 50u) << names[t];  // 5_8 finds nothing at this threshold
  }
}

TEST(Features, BriskMatchesOpenCv) {
  cv::Mat box = load("box.png");
  Harness h("Features/BRISK");
  h.set("threshold", std::int64_t{40}).set("octaves", std::int64_t{4}).input("image", box);
  ASSERT_TRUE(h.run()) << h.error();
  KeyPoints want;
  cv::Mat wantDesc;
  cv::BRISK::create(40, 4, 1.0f)->detectAndCompute(box, cv::noArray(), want, wantDesc);
  expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("descriptors"), wantDesc));
  EXPECT_GT(want.size(), 50u);
}

TEST(Features, TransformPointsMatchesPerspectiveTransform) {
  cv::Mat hm = (cv::Mat_<double>(3, 3) << 0.9, 0.1, 30, -0.05, 1.1, 12, 0.0002, -0.0001, 1);
  Points2D pts{{0, 0}, {10.5f, 3}, {320, 240}, {-4, 17}};
  Harness h("Features/TransformPoints");
  h.input("points", pts).input("matrix", hm);
  ASSERT_TRUE(h.run()) << h.error();
  Points2D want;
  cv::perspectiveTransform(pts, want, hm);
  EXPECT_EQ(h.out<Points2D>("points"), want);

  cv::Mat box = load("box.png");
  Harness corners("Features/TransformPoints");
  corners.input("image", box).input("matrix", hm);
  ASSERT_TRUE(corners.run()) << corners.error();
  auto w = static_cast<float>(box.cols), ht = static_cast<float>(box.rows);
  cv::perspectiveTransform(Points2D{{0, 0}, {w, 0}, {w, ht}, {0, ht}}, want, hm);
  EXPECT_EQ(corners.out<Points2D>("points"), want);

  Harness bad("Features/TransformPoints");
  bad.input("points", pts).input("matrix", cv::Mat(cv::Mat::eye(2, 3, CV_64F)));
  ASSERT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "input 'matrix' must be a 3x3 single-channel float matrix")) << bad.error();
  Harness none("Features/TransformPoints");
  none.input("matrix", hm);
  ASSERT_FALSE(none.run());
  EXPECT_TRUE(contains(none.error(), "link 'points' or 'image'")) << none.error();
}

TEST(Features, DocumentedImageKindsAreAccepted) {
  cv::Mat bgr = load("box.png"), bgra, gray16;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  load("box.png", cv::IMREAD_GRAYSCALE).convertTo(gray16, CV_16U, 257);
  for (const char* type : {"Features/ORB", "Features/AKAZE", "Features/SIFT", "Features/BRISK"}) {
    Harness h(type);
    h.input("image", bgra);
    ASSERT_TRUE(h.run()) << type << ": " << h.error();
    EXPECT_GT(h.number("count"), 10) << type;
  }
  Harness h("Features/AKAZE");
  h.input("image", gray16);
  ASSERT_TRUE(h.run()) << h.error();
  KeyPoints want;
  cv::Mat wantDesc;
  cv::AKAZE::create()->detectAndCompute(gray16, cv::noArray(), want, wantDesc);
  expectSameKeypoints(h.out<KeyPoints>("keypoints"), want);
  EXPECT_TRUE(sameMat(h.out<cv::Mat>("descriptors"), wantDesc));
}

// Every block refuses bad images with a message that names the port and says what it expected.
TEST(Features, BadImagesAreRefusedWithClearMessages) {
  cv::Mat gray(64, 64, CV_8UC1, cv::Scalar(9));
  cv::Mat colour(64, 64, CV_8UC3, cv::Scalar(9));
  cv::Mat f64(64, 64, CV_64FC1, cv::Scalar(9));
  cv::Mat big(100, 100, CV_8UC1, cv::Scalar(9));
  cv::Mat smallMask(10, 10, CV_8UC1, cv::Scalar(1));
  struct Case {
    const char* type;
    std::vector<std::pair<std::string, cv::Mat>> inputs;
    const char* message;
  } cases[] = {
      {"Features/HarrisCorners", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Features/HarrisCorners", {{"image", colour}}, "input 'image' must be 8-bit or 32-bit float single-channel"},
      {"Features/ShiTomasiCorners", {{"image", f64}}, "input 'image' must be 8-bit or 32-bit float single-channel"},
      {"Features/ShiTomasiCorners", {{"image", gray}, {"mask", smallMask}}, "input 'mask' must have the size"},
      {"Features/ShiTomasiCorners", {{"image", gray}, {"mask", colour}}, "input 'mask' must be an 8-bit single"},
      {"Features/ORB", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Features/ORB", {{"image", f64}}, "input 'image' must be 8-bit with 1, 3 or 4 channels"},
      {"Features/ORB", {{"image", gray}, {"mask", smallMask}}, "input 'mask' must have the size"},
      {"Features/AKAZE", {{"image", f64}}, "input 'image' must be 8-bit, 16-bit or 32-bit float"},
      {"Features/SIFT", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Features/SIFT", {{"image", f64}}, "input 'image' must be 8-bit"},
      {"Features/MatchDescriptors", {{"query", colour}, {"train", colour}}, "input 'query' must be an 8-bit or"},
      {"Features/MatchTemplate", {{"image", cv::Mat()}, {"template", gray}}, "input 'image' is empty"},
      {"Features/MatchTemplate", {{"image", gray}, {"template", colour}}, "input 'template' must have the type"},
      {"Features/MatchTemplate", {{"image", gray}, {"template", big}}, "must not be larger than the image"},
      {"Features/MatchTemplate", {{"image", f64}, {"template", f64}}, "input 'image' must be 8-bit or 32-bit float"},
      {"Features/FAST", {{"image", cv::Mat()}}, "input 'image' is empty"},
      {"Features/FAST", {{"image", colour}}, "input 'image' must be 8-bit single-channel"},
      {"Features/FAST", {{"image", gray}, {"mask", smallMask}}, "input 'mask' must have the size"},
      {"Features/BRISK", {{"image", f64}}, "input 'image' must be 8-bit with 1, 3 or 4 channels"},
      {"Features/TransformPoints",
       {{"image", cv::Mat()}, {"matrix", cv::Mat::eye(3, 3, CV_64F)}},
       "input 'image' is empty"},
  };
  for (const auto& c : cases) {
    Harness h(c.type);
    for (const auto& [port, m] : c.inputs) h.input(port, m);
    ASSERT_FALSE(h.run()) << c.type << ": " << c.message;
    EXPECT_TRUE(contains(h.error(), c.message)) << c.type << ": " << h.error();
  }
}

// Tiny images (smaller than any kernel or window) give a result or a clear error, never a crash.
TEST(Features, TinyImagesNeverCrash) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(2, 3), cv::Size(7, 5), cv::Size(16, 16)}) {
    cv::Mat gray(size, CV_8UC1, cv::Scalar(0)), bgr(size, CV_8UC3, cv::Scalar(0));
    cv::randu(gray, 0, 255);
    cv::randu(bgr, 0, 255);
    for (const char* type : {"Features/HarrisCorners", "Features/ShiTomasiCorners", "Features/FAST", "Features/ORB",
                             "Features/AKAZE", "Features/SIFT", "Features/BRISK"}) {
      Harness h(type);
      h.input("image", gray);
      bool ok = h.run();
      EXPECT_TRUE(ok || !h.error().empty()) << type << " " << size;
      EXPECT_FALSE(contains(h.error(), "OpenCV(")) << type << " " << size << ": a bare OpenCV error: " << h.error();
      if (std::string(type) == "Features/HarrisCorners" && ok) {
        EXPECT_EQ(h.out<cv::Mat>("response").size(), size);
      }
    }
    Harness t("Features/MatchTemplate");
    t.input("image", bgr).input("template", bgr);
    ASSERT_TRUE(t.run()) << t.error();
    EXPECT_EQ(t.out<cv::Mat>("result").size(), cv::Size(1, 1));
  }
}
