// The detection blocks, each checked against the same calls to plain OpenCV.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/wechat_qrcode.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

namespace {

const std::string kFaceCascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

// detectMultiScale collects candidates from several threads, so the order of the grouped rectangles is not
// fixed: compare them sorted.
Rects sorted(Rects r) {
  std::sort(r.begin(), r.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::tie(a.x, a.y, a.width, a.height) < std::tie(b.x, b.y, b.width, b.height);
  });
  return r;
}

}  // namespace

TEST(Detect, CascadeFindsMessisFaceLikeOpenCv) {
  cv::Mat messi = cv::imread(kData + "/messi5.jpg");
  ASSERT_FALSE(messi.empty());
  Harness h("Detect/CascadeDetect");
  h.input("image", messi);
  ASSERT_TRUE(h.run()) << h.error();
  cv::CascadeClassifier cc(kFaceCascade);
  ASSERT_FALSE(cc.empty());
  Rects want;
  cc.detectMultiScale(messi, want, 1.1, 3, 0, cv::Size(30, 30), cv::Size());
  EXPECT_EQ(sorted(h.out<Rects>("rects")), sorted(want));
  EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  ASSERT_GE(want.size(), 1u);

  // A second pass reuses the loaded cascade and gives the same.
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(sorted(h.out<Rects>("rects")), sorted(want));
}

TEST(Detect, CascadeBundledLbpChoiceMatchesOpenCv) {
  cv::Mat messi = cv::imread(kData + "/messi5.jpg", cv::IMREAD_GRAYSCALE);
  Harness h("Detect/CascadeDetect");
  h.setText("cascade", "lbp_frontalface_improved").set("scaleFactor", 1.05).set("minNeighbors", std::int64_t{4});
  h.set("minSize", std::int64_t{20}).set("maxSize", std::int64_t{200}).input("image", messi);
  ASSERT_TRUE(h.run()) << h.error();
  cv::CascadeClassifier cc("/usr/share/opencv4/lbpcascades/lbpcascade_frontalface_improved.xml");
  ASSERT_FALSE(cc.empty());
  Rects want;
  cc.detectMultiScale(messi, want, 1.05, 4, 0, cv::Size(20, 20), cv::Size(200, 200));
  EXPECT_EQ(sorted(h.out<Rects>("rects")), sorted(want));
}

TEST(Detect, CascadeNamesTheFileItCannotLoad) {
  TempDir t;
  std::string junk = t.write("junk.xml", "<?xml version=\"1.0\"?><opencv_storage></opencv_storage>");
  cv::Mat img(100, 100, CV_8UC1, cv::Scalar(0));
  for (auto [path, message] : {std::pair{std::string("/no/such/cascade.xml"),
                                         std::string("cascade file '/no/such/cascade.xml' does not exist")},
                               {junk, "cannot load cascade file '" + junk + "'"}}) {
    Harness h("Detect/CascadeDetect");
    h.set("file", path).input("image", img);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), message)) << h.error();
  }
  Harness h("Detect/CascadeDetect");
  h.set("minSize", std::int64_t{50}).set("maxSize", std::int64_t{40}).input("image", img);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "maxSize 40 is smaller than minSize 50")) << h.error();
}

TEST(Detect, HogPeopleMatchesOpenCvOnVtest) {
  cv::VideoCapture cap(kData + "/vtest.avi", cv::CAP_FFMPEG);
  if (!cap.isOpened()) cap.open(kData + "/vtest.avi");
  ASSERT_TRUE(cap.isOpened());
  cv::Mat frame;
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(cap.read(frame));
  Harness h("Detect/HOGPeople");
  h.set("scale", 1.1).input("image", frame);
  ASSERT_TRUE(h.run()) << h.error();
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  Rects want;
  std::vector<double> weights;
  hog.detectMultiScale(frame, want, weights, 0, cv::Size(8, 8), cv::Size(), 1.1, 2);
  // The windows are collected from several threads: compare (box, score) pairs sorted.
  auto pairs = [](const Rects& r, const Numbers& w) {
    std::vector<std::pair<std::array<int, 4>, double>> p;
    for (std::size_t i = 0; i < r.size(); ++i) p.push_back({{r[i].x, r[i].y, r[i].width, r[i].height}, w[i]});
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto& got = h.out<Rects>("rects");
  ASSERT_EQ(h.out<Numbers>("weights").size(), got.size());
  ASSERT_EQ(weights.size(), want.size());
  EXPECT_EQ(pairs(got, h.out<Numbers>("weights")), pairs(want, Numbers(weights)));
  EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  EXPECT_GE(want.size(), 1u);  // people walk through vtest.avi

  // An image smaller than the 64x128 window holds nobody.
  for (cv::Size size : {cv::Size(30, 40), cv::Size(63, 300), cv::Size(300, 127), cv::Size(64, 128)}) {
    h.input("image", cv::Mat(size, CV_8UC1, cv::Scalar(100)));
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("count"), 0) << size;
  }
}

TEST(Detect, QrCodeIsDecodedLikeOpenCv) {
  const std::string message = "ImageNets QRDetect 0.1";
  cv::Mat code;
  cv::QRCodeEncoder::create()->encode(message, code);
  ASSERT_FALSE(code.empty());
  cv::Mat big, image;
  cv::resize(code, big, cv::Size(), 8, 8, cv::INTER_NEAREST);
  cv::copyMakeBorder(big, image, 40, 40, 60, 60, cv::BORDER_CONSTANT, 255);
  cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);

  Harness h("Detect/QRDetect");
  h.input("image", image);
  ASSERT_TRUE(h.run()) << h.error();
  // The corners are those of cv::QRCodeDetector; the text must be the encoded one.
  Points2D corners;
  ASSERT_TRUE(cv::QRCodeDetector().detect(image, corners));
  EXPECT_EQ(h.out<std::string>("text"), message);
  EXPECT_EQ(h.out<Points2D>("corners"), corners);
  ASSERT_EQ(corners.size(), 4u);
  // The encoder leaves a 2-module quiet zone: the code starts 16 pixels inside the scaled image.
  EXPECT_LE(cv::norm(corners[0] - cv::Point2f(60 + 16, 40 + 16)), 2.0) << corners[0];
  EXPECT_TRUE(h.out<bool>("found"));
  // The same decoder on the same region gives the same text.
  std::vector<std::string> texts = cv::wechat_qrcode::WeChatQRCode().detectAndDecode(image);
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0], message);

  h.input("image", cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(255)));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::string>("text"), "");
  EXPECT_TRUE(h.out<Points2D>("corners").empty());
  EXPECT_FALSE(h.out<bool>("found"));
}

TEST(Detect, ArucoMarkerEqualsDrawMarker) {
  Harness h("Detect/ArucoMarker");
  h.setText("dictionary", "6x6_250").set("id", std::int64_t{23}).set("size", std::int64_t{240});
  h.set("borderBits", std::int64_t{2});
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat want;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250), 23, 240, want, 2);
  const cv::Mat& got = h.out<cv::Mat>("image");
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0);

  h.set("margin", std::int64_t{30});
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& framed = h.out<cv::Mat>("image");
  ASSERT_EQ(framed.size(), cv::Size(300, 300));
  EXPECT_EQ(cv::norm(framed(cv::Rect(30, 30, 240, 240)), want, cv::NORM_INF), 0);
  EXPECT_EQ(cv::countNonZero(framed == 255) - cv::countNonZero(want == 255), 300 * 300 - 240 * 240);
}

TEST(Detect, ArucoMarkerRefusesIdsAndSizesOutsideTheDictionary) {
  Harness h("Detect/ArucoMarker");
  h.setText("dictionary", "4x4_50").set("id", std::int64_t{50});
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "id 50 is not in dictionary 4x4_50 (ids 0 to 49)")) << h.error();
  h.set("id", std::int64_t{3}).set("size", std::int64_t{7}).set("borderBits", std::int64_t{2});
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "at least 8 pixels")) << h.error();
}

TEST(Detect, ArucoDetectFindsTheDrawnMarkerLikeOpenCv) {
  for (auto [dict, cvDict, id] : {std::tuple{"6x6_250", cv::aruco::DICT_6X6_250, 23},
                                  {"4x4_50", cv::aruco::DICT_4X4_50, 7},
                                  {"apriltag_36h11", cv::aruco::DICT_APRILTAG_36h11, 100}}) {
    Harness m("Detect/ArucoMarker");
    m.setText("dictionary", dict).set("id", std::int64_t{id}).set("size", std::int64_t{160});
    ASSERT_TRUE(m.run()) << m.error();
    cv::Mat canvas(480, 640, CV_8UC1, cv::Scalar(255));
    m.out<cv::Mat>("image").copyTo(canvas(cv::Rect(200, 120, 160, 160)));

    Harness h("Detect/ArucoDetect");
    h.setText("dictionary", dict).input("image", canvas);
    ASSERT_TRUE(h.run()) << h.error();
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(canvas, cv::aruco::getPredefinedDictionary(cvDict), corners, ids);
    ASSERT_EQ(ids, std::vector<int>{id}) << dict;
    EXPECT_EQ(h.out<Numbers>("ids"), Numbers{static_cast<double>(id)});
    EXPECT_EQ(h.out<Points2D>("corners"), corners[0]);
    EXPECT_EQ(h.number("count"), 1);
    // The top-left corner is where the marker was placed, within a pixel.
    EXPECT_LE(cv::norm(corners[0][0] - cv::Point2f(200, 120)), 1.0) << corners[0][0];
  }
}

TEST(Detect, ArucoDetectSubpixRefinementMatchesOpenCv) {
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100), 42, 120, marker);
  cv::Mat canvas(300, 400, CV_8UC1, cv::Scalar(255));
  marker.copyTo(canvas(cv::Rect(90, 70, 120, 120)));
  cv::GaussianBlur(canvas, canvas, cv::Size(5, 5), 1.0);
  Harness h("Detect/ArucoDetect");
  h.setText("dictionary", "5x5_100").setText("refinement", "subpix").input("image", canvas);
  ASSERT_TRUE(h.run()) << h.error();
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(canvas, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100), corners, ids, params);
  ASSERT_EQ(ids, std::vector<int>{42});
  EXPECT_EQ(h.out<Points2D>("corners"), corners[0]);
}

TEST(Detect, DrawMarkersEqualsDrawDetectedMarkers) {
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), 9, 100, marker);
  cv::Mat canvas(240, 320, CV_8UC1, cv::Scalar(255));
  marker.copyTo(canvas(cv::Rect(50, 60, 100, 100)));
  marker.copyTo(canvas(cv::Rect(180, 100, 100, 100)));
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(canvas, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  ASSERT_EQ(ids.size(), 2u);
  Points2D flat;
  for (const auto& c : corners) flat.insert(flat.end(), c.begin(), c.end());
  for (bool withIds : {true, false}) {
    Harness h("Detect/DrawMarkers");
    h.setText("colour", "red").input("image", canvas).input("corners", flat);
    if (withIds) h.input("ids", Numbers(ids.begin(), ids.end()));
    ASSERT_TRUE(h.run()) << h.error();
    cv::Mat want;
    cv::cvtColor(canvas, want, cv::COLOR_GRAY2BGR);
    cv::aruco::drawDetectedMarkers(want, corners, withIds ? ids : std::vector<int>{}, cv::Scalar(0, 0, 255));
    const cv::Mat& got = h.out<cv::Mat>("image");
    ASSERT_EQ(got.size(), want.size());
    EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0);
  }
  Harness bad("Detect/DrawMarkers");
  bad.input("image", canvas).input("corners", Points2D(flat.begin(), flat.begin() + 5));
  ASSERT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "four points per marker, got 5")) << bad.error();
  Harness badIds("Detect/DrawMarkers");
  badIds.input("image", canvas).input("corners", flat).input("ids", Numbers{1});
  ASSERT_FALSE(badIds.run());
  EXPECT_TRUE(contains(badIds.error(), "one id per marker (2), got 1")) << badIds.error();
}

// Every block refuses bad images with a message that names the port and says what it expected.
TEST(Detect, BadImagesAreRefusedWithClearMessages) {
  cv::Mat f(64, 64, CV_32FC1, cv::Scalar(1));
  cv::Mat two(64, 64, CV_8UC2, cv::Scalar(1));
  cv::Mat four(64, 64, CV_8UC4, cv::Scalar(1));
  struct Case {
    const char* type;
    cv::Mat image;
    const char* message;
  } cases[] = {
      {"Detect/CascadeDetect", cv::Mat(), "input 'image' is empty"},
      {"Detect/CascadeDetect", f, "input 'image' must be 8-bit with 1, 3 or 4 channels, got CV_32FC1"},
      {"Detect/CascadeDetect", two, "input 'image' must be 8-bit with 1, 3 or 4 channels, got CV_8UC2"},
      {"Detect/QRDetect", cv::Mat(), "input 'image' is empty"},
      {"Detect/QRDetect", f, "input 'image' must be 8-bit with 1, 3 or 4 channels, got CV_32FC1"},
      {"Detect/ArucoDetect", cv::Mat(), "input 'image' is empty"},
      {"Detect/ArucoDetect", two, "input 'image' must be 8-bit with 1, 3 or 4 channels, got CV_8UC2"},
      {"Detect/HOGPeople", cv::Mat(), "input 'image' is empty"},
      {"Detect/HOGPeople", f, "input 'image' must be 8-bit gray or BGR, got CV_32FC1"},
      {"Detect/HOGPeople", four, "input 'image' must be 8-bit gray or BGR, got CV_8UC4"},
      {"Detect/DrawMarkers", cv::Mat(), "input 'image' is empty"},
      {"Detect/DrawMarkers", f, "input 'image' must be 8-bit gray or BGR, got CV_32FC1"},
  };
  for (const auto& c : cases) {
    Harness h(c.type);
    h.input("image", c.image);
    if (std::string(c.type) == "Detect/DrawMarkers") h.input("corners", Points2D{});
    ASSERT_FALSE(h.run()) << c.type << ": " << c.message;
    EXPECT_TRUE(contains(h.error(), c.message)) << c.type << ": " << h.error();
  }
  // BGRA is accepted where the message says so.
  for (const char* type : {"Detect/CascadeDetect", "Detect/QRDetect", "Detect/ArucoDetect"}) {
    Harness h(type);
    h.input("image", four);
    EXPECT_TRUE(h.run()) << type << ": " << h.error();
  }
}

// Tiny images give a result or a clear error, never a crash.
TEST(Detect, TinyImagesNeverCrash) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(2, 3), cv::Size(7, 5), cv::Size(16, 16)}) {
    cv::Mat gray(size, CV_8UC1);
    cv::randu(gray, 0, 255);
    for (const char* type : {"Detect/CascadeDetect", "Detect/QRDetect", "Detect/ArucoDetect", "Detect/HOGPeople"}) {
      Harness h(type);
      h.input("image", gray);
      bool ok = h.run();
      EXPECT_TRUE(ok || !h.error().empty()) << type << " " << size;
      EXPECT_FALSE(contains(h.error(), "OpenCV(")) << type << " " << size << ": a bare OpenCV error: " << h.error();
    }
  }
}
