// Sources and sinks, each against the same OpenCV calls.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/DataPath.h"
#include "logicnet/Lists.h"

using namespace inet;
using namespace inet::test;

TEST(ImageSequence, YieldsEveryMatchingFileInNameOrderThenEnds) {
  Harness h("IO/ImageSequence");
  h.set("pattern", kData + "/left*.jpg");
  std::vector<std::string> want;
  for (const auto& e : std::filesystem::directory_iterator(kData)) {
    std::string n = e.path().filename().string();
    if (n.rfind("left", 0) == 0 && e.path().extension() == ".jpg") want.push_back(e.path().string());
  }
  std::sort(want.begin(), want.end());
  ASSERT_GE(want.size(), 10u);
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.out<std::string>("path"), want[i]);
    EXPECT_EQ(h.number("index"), static_cast<double>(i));
    EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::imread(want[i]), cv::NORM_INF), 0);
    EXPECT_EQ(h.result().endOfStream, i + 1 == want.size()) << i;
  }
}

TEST(ImageSequence, FolderModeGrayAndLoop) {
  TempDir t;
  for (int i = 0; i < 3; ++i) cv::imwrite(t.file("f" + std::to_string(i) + ".png"), cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(i * 50)));
  t.write("notes.txt", "not an image");
  Harness h("IO/ImageSequence");
  h.set("pattern", t.path.string()).setText("mode", "gray").set("loop", true);
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.out<cv::Mat>("image").type(), CV_8UC1);
    EXPECT_EQ(h.out<cv::Mat>("image").at<uchar>(0, 0), (i % 3) * 50);
    EXPECT_FALSE(h.result().endOfStream);
    // Stamped as frames at 'fps' (25 by default), going on over the rounds of the loop.
    EXPECT_EQ(h.output("image").stamp(), (Stamp{i * 40000000LL, static_cast<std::uint64_t>(i)}));
    EXPECT_EQ(h.output("path").stamp(), h.output("image").stamp());
  }
}

TEST(ImageSequence, NoMatchIsAClearError) {
  Harness h("IO/ImageSequence");
  h.set("pattern", kData + "/nothing*.xyz");
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "no image files match")) << h.error();
  Harness e("IO/ImageSequence");
  EXPECT_FALSE(e.run());
  EXPECT_TRUE(contains(e.error(), "'pattern' is empty")) << e.error();
}

TEST(VideoFile, EveryFrameEqualsOpenCvsAndTheLastEndsTheStream) {
  std::string file = kData + "/vtest.avi";
  cv::VideoCapture ref(file);
  ASSERT_TRUE(ref.isOpened());
  Harness h("IO/VideoFile");
  h.set("path", file);
  int n = 0;
  cv::Mat want;
  while (ref.read(want)) {
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_EQ(cv::norm(h.out<cv::Mat>("image"), want, cv::NORM_INF), 0) << "frame " << n;
    EXPECT_EQ(h.number("index"), n);
    // Every output carries the frame's time in the file, as OpenCV reports it, and its number.
    const Stamp s = h.output("image").stamp();
    ASSERT_TRUE(s.valid()) << "frame " << n;
    EXPECT_EQ(s.seq, static_cast<std::uint64_t>(n));
    EXPECT_NEAR(s.seconds(), ref.get(cv::CAP_PROP_POS_MSEC) / 1000.0, 1e-6) << "frame " << n;
    EXPECT_EQ(h.output("index").stamp(), s);
    ++n;
    if (h.result().endOfStream) break;
  }
  EXPECT_FALSE(ref.read(want)) << "the stream ended before the video did";
  EXPECT_TRUE(h.result().endOfStream);
  EXPECT_GT(n, 100);
  EXPECT_GT(h.number("fps"), 0);
  // The stamps count the file's frame rate: the last frame is at (n - 1) / fps.
  EXPECT_NEAR(h.output("image").stamp().seconds(), (n - 1) / h.number("fps"), 0.5 / h.number("fps"));
}

TEST(VideoFile, ALoopedFileGoesOnInTime) {
  Harness h("IO/VideoFile");
  h.set("path", kData + "/vtest.avi").set("loop", true);
  cv::VideoCapture ref(kData + "/vtest.avi");
  const auto frames = static_cast<int>(ref.get(cv::CAP_PROP_FRAME_COUNT));
  ASSERT_GT(frames, 10);
  Stamp last;
  for (int i = 0; i < frames + 5; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    const Stamp s = h.output("image").stamp();
    ASSERT_TRUE(s.valid());
    EXPECT_EQ(s.seq, static_cast<std::uint64_t>(i));
    if (last.valid()) {
      EXPECT_GT(s.ns, last.ns) << "frame " << i << " is not later than the one before";
    }
    last = s;
  }
  EXPECT_NEAR(last.seconds(), (frames + 4) / h.number("fps"), 1.0 / h.number("fps"));
}

// A camera model file as Calibration/SaveCamera and OpenCV's calibration sample write it.
std::string writeCameraFile(const TempDir& t, const std::string& name, cv::Size size, double f) {
  const std::string file = t.file(name);
  cv::FileStorage fs(file, cv::FileStorage::WRITE);
  fs << "camera_matrix" << cv::Mat(cv::Matx33d(f, 0, size.width / 2.0, 0, f, size.height / 2.0, 0, 0, 1));
  fs << "distortion_coefficients" << cv::Mat(cv::Matx<double, 1, 5>(-0.1, 0.01, 0, 0, 0));
  fs << "image_width" << size.width << "image_height" << size.height;
  return file;
}

TEST(VideoFile, CarriesItsCalibrationWithEveryFrame) {
  TempDir t;
  Harness h("IO/VideoFile");
  h.set("path", kData + "/vtest.avi").set("calibration", writeCameraFile(t, "cam.yml", {768, 576}, 700));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(h.run()) << h.error();
    const auto& cam = h.out<CameraModel>("camera");
    EXPECT_EQ(cam.K(0, 0), 700);
    EXPECT_EQ(cam.K(1, 2), 288);
    EXPECT_EQ(cam.imageSize, cv::Size(768, 576));
    EXPECT_EQ(cam.distortion.at<double>(0), -0.1);
    EXPECT_EQ(h.output("camera").stamp(), h.output("image").stamp()) << "the model has its frame's stamp";
  }
  // A model for another size is refused, naming both sizes; a missing file is named.
  Harness wrong("IO/VideoFile");
  wrong.set("path", kData + "/vtest.avi").set("calibration", writeCameraFile(t, "hd.yml", {1280, 720}, 900));
  EXPECT_FALSE(wrong.run());
  EXPECT_TRUE(contains(wrong.error(), "is for 1280x720 frames, the source delivers 768x576")) << wrong.error();
  Harness missing("IO/VideoFile");
  missing.set("path", kData + "/vtest.avi").set("calibration", t.file("nothing.yml"));
  EXPECT_FALSE(missing.run());
  EXPECT_TRUE(contains(missing.error(), "nothing.yml' does not exist")) << missing.error();
  // No calibration: no model, and the frames still come.
  Harness none("IO/VideoFile");
  none.set("path", kData + "/vtest.avi");
  ASSERT_TRUE(none.run()) << none.error();
  EXPECT_TRUE(none.output("camera").empty());
}

TEST(VideoFile, MissingAndBrokenFilesAreNamed) {
  TempDir t;
  Harness h("IO/VideoFile");
  h.set("path", std::string("/no/such.avi"));
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "video file '/no/such.avi' does not exist")) << h.error();
  Harness b("IO/VideoFile");
  b.set("path", t.write("junk.avi", "this is not a video"));
  EXPECT_FALSE(b.run());
  EXPECT_TRUE(contains(b.error(), "junk.avi")) << b.error();
}

TEST(Camera, AMissingDeviceIsAClearError) {
  Harness h("IO/Camera");
  h.set("device", std::int64_t{63});
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "no camera: /dev/video63 does not exist")) << h.error();
  EXPECT_TRUE(h.block().info().has(Hardware));
}

TEST(WriteVideo, WritesEveryFrameAndRefusesAChangeOfSize) {
  TempDir t;
  std::string file = t.file("out.avi");
  {
    Harness h("IO/WriteVideo");
    h.set("path", file).setText("codec", "MJPG").set("fps", 10.0);
    cv::Mat frame(120, 160, CV_8UC3);
    for (int i = 0; i < 12; ++i) {
      frame.setTo(cv::Scalar(i * 20, 100, 255 - i * 20));
      h.input("image", frame.clone());
      ASSERT_TRUE(h.run()) << h.error();
      EXPECT_EQ(h.number("frames"), i + 1);
    }
    h.input("image", cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "frame 12 is 10x10 CV_8UC3, the video is 160x120 CV_8UC3")) << h.error();
  }  // the writer closes with the block
  cv::VideoCapture back(file);
  ASSERT_TRUE(back.isOpened());
  int n = 0;
  cv::Mat f;
  while (back.read(f)) {
    EXPECT_EQ(f.size(), cv::Size(160, 120));
    // MJPG is lossy: the flat colour comes back within a few grey levels.
    cv::Scalar mean = cv::mean(f);
    EXPECT_NEAR(mean[0], n * 20, 6) << n;
    ++n;
  }
  EXPECT_EQ(n, 12);
}

TEST(WriteVideo, RefusesImagesItCannotEncode) {
  TempDir t;
  Harness h("IO/WriteVideo");
  h.set("path", t.file("x.avi"));
  h.input("image", cv::Mat(8, 8, CV_32FC1, cv::Scalar(0.5)));
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "must be 8-bit gray or BGR, got CV_32FC1")) << h.error();
}

TEST(ConstantImage, EqualsAMatOfThatValue) {
  Harness h("IO/ConstantImage");
  h.set("width", std::int64_t{33}).set("height", std::int64_t{21}).setText("type", "bgr8");
  h.set("v0", 10.0).set("v1", 20.0).set("v2", 30.0);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::Mat(21, 33, CV_8UC3, cv::Scalar(10, 20, 30)), cv::NORM_INF), 0);
  h.setText("type", "gray32f").set("v0", -1.5);
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.out<cv::Mat>("image").type(), CV_32FC1);
  EXPECT_FLOAT_EQ(h.out<cv::Mat>("image").at<float>(3, 3), -1.5f);
}

TEST(TestPattern, CheckerboardGradientAndNoise) {
  Harness h("IO/TestPattern");
  h.set("width", std::int64_t{100}).set("height", std::int64_t{60}).set("square", std::int64_t{10});
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& c = h.out<cv::Mat>("image");
  for (int r = 0; r < c.rows; ++r)
    for (int x = 0; x < c.cols; ++x) ASSERT_EQ(c.at<uchar>(r, x), ((r / 10 + x / 10) % 2) ? 255 : 0);
  h.setText("pattern", "gradient");
  ASSERT_TRUE(h.run());
  const cv::Mat& g = h.out<cv::Mat>("image");
  EXPECT_EQ(g.at<uchar>(0, 0), 0);
  EXPECT_EQ(g.at<uchar>(59, 99), 255);
  EXPECT_EQ(g.at<uchar>(30, 50), (255 * 50 + 49) / 99);
  h.setText("pattern", "noise").set("color", true);
  ASSERT_TRUE(h.run());
  cv::Mat a = h.out<cv::Mat>("image");
  ASSERT_TRUE(h.run());
  EXPECT_EQ(cv::norm(a, h.out<cv::Mat>("image"), cv::NORM_INF), 0) << "the same seed gives the same image";
  cv::Mat want(60, 100, CV_8UC3);
  cv::RNG(1).fill(want, cv::RNG::UNIFORM, 0, 256);
  EXPECT_EQ(cv::norm(a, want, cv::NORM_INF), 0);
  h.set("seed", std::int64_t{2});
  ASSERT_TRUE(h.run());
  EXPECT_GT(cv::norm(a, h.out<cv::Mat>("image"), cv::NORM_INF), 0);
}

TEST(LoadImage, ModesMatchImread) {
  for (auto [mode, flag] : {std::pair{"color", cv::IMREAD_COLOR}, {"gray", cv::IMREAD_GRAYSCALE}, {"unchanged", cv::IMREAD_UNCHANGED}}) {
    Harness h("IO/LoadImage");
    h.set("path", kData + "/opencv-logo.png").setText("mode", mode);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::imread(kData + "/opencv-logo.png", flag), cv::NORM_INF), 0) << mode;
  }
  Harness h("IO/LoadImage");
  h.set("path", kData + "/fruits.jpg").set("orientation", false);
  ASSERT_TRUE(h.run());
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::imread(kData + "/fruits.jpg", cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION),
                     cv::NORM_INF), 0);
}

TEST(LoadImage, AFileNameAtItsInputWinsOverTheParameter) {
  Harness h("IO/LoadImage");
  h.set("path", kData + "/opencv-logo.png").setText("mode", "gray").input<std::string>("path", kData + "/left03.jpg");
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::imread(kData + "/left03.jpg", cv::IMREAD_GRAYSCALE), cv::NORM_INF), 0);
  h.input<std::string>("path", "");
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'path' is an empty file name")) << h.error();
  h.input<std::string>("path", kData + "/no-such.png");
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "no-such.png' does not exist")) << h.error();
}

TEST(ListFiles, MatchingFilesSortedByPathLikeTheShellDoes) {
  TempDir t;
  for (const char* f : {"b2.png", "a1.png", "c.jpg", "notes.txt", "sub/d.png", "sub/deeper/e.png"}) {
    std::filesystem::create_directories(std::filesystem::path(t.file(f)).parent_path());
    t.write(f, "x");
  }
  Harness h("IO/ListFiles");
  EXPECT_EQ(h.block().outputs()[0].type, "string[]");
  h.set("folder", t.path.string()).set("pattern", std::string("*.png"));
  ASSERT_TRUE(h.run()) << h.error();
  auto names = [&] {
    std::vector<std::string> out;
    for (const Value& v : elementsOf(h.output("files"))) out.push_back(std::filesystem::path(v.get<std::string>()).lexically_relative(t.path).string());
    return out;
  };
  EXPECT_EQ(names(), (std::vector<std::string>{"a1.png", "b2.png"}));
  EXPECT_EQ(h.number("count"), 2);
  h.set("pattern", std::string("*.png; *.jpg"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(names(), (std::vector<std::string>{"a1.png", "b2.png", "c.jpg"}));
  h.set("pattern", std::string("[ab]?.png")).set("recursive", true);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(names(), (std::vector<std::string>{"a1.png", "b2.png"}));
  h.set("pattern", std::string("*.png"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(names(), (std::vector<std::string>{"a1.png", "b2.png", "sub/d.png", "sub/deeper/e.png"}));
  // The same as the shell's glob on OpenCV's sample data.
  h.set("folder", kData).set("pattern", std::string("left[0-9][0-9].jpg")).set("recursive", false);
  ASSERT_TRUE(h.run()) << h.error();
  std::vector<std::string> want;
  for (const auto& e : std::filesystem::directory_iterator(kData)) {
    const std::string n = e.path().filename().string();
    if (n.size() == 10 && n.rfind("left", 0) == 0 && std::isdigit(static_cast<unsigned char>(n[4])) &&
        std::isdigit(static_cast<unsigned char>(n[5])) && e.path().extension() == ".jpg")
      want.push_back(e.path().string());
  }
  std::sort(want.begin(), want.end());
  ASSERT_EQ(want.size(), 13u);
  std::vector<std::string> got;
  for (const Value& v : elementsOf(h.output("files"))) got.push_back(v.get<std::string>());
  EXPECT_EQ(got, want);
}

// A net names its data by a relative path: found beside the net, else on the data search path
// ($INET_DATA_PATH, the installed data, OpenCV's sample data), and when nowhere, every place is named.
TEST(DataPath, RelativeDataIsFoundBesideTheNetThenOnTheSearchPath) {
  TempDir net, mine;
  cv::Mat own(8, 8, CV_8UC1, cv::Scalar(7));
  cv::imwrite(mine.file("fruits.jpg"), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  Harness h("IO/LoadImage");
  h.block().setBaseDir(net.path.string());
  h.set("path", std::string("fruits.jpg"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), cv::imread(kData + "/fruits.jpg"), cv::NORM_INF), 0) << "OpenCV's sample";
  // INET_DATA_PATH comes before the installed data and OpenCV's samples.
  setenv("INET_DATA_PATH", ("/no/such/folder:" + mine.path.string()).c_str(), 1);
  EXPECT_EQ(findDataFile(net.path.string(), "fruits.jpg"), mine.file("fruits.jpg"));
  h.block().markDirty();
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<cv::Mat>("image").size(), cv::Size(8, 8));
  // Beside the net comes first of all.
  cv::imwrite(net.file("fruits.jpg"), own);
  EXPECT_EQ(findDataFile(net.path.string(), "fruits.jpg"), net.file("fruits.jpg"));
  unsetenv("INET_DATA_PATH");
  // Nowhere: the message names every place looked, in order.
  h.set("path", std::string("no-such-photo.png"));
  ASSERT_FALSE(h.run());
  const std::string e = h.error();
  EXPECT_TRUE(contains(e, "image file 'no-such-photo.png' is not in " + net.path.string() + ", ")) << e;
  EXPECT_TRUE(contains(e, "/share/imagenets/data")) << e;
  EXPECT_TRUE(contains(e, " or " + kData)) << e;
  EXPECT_EQ(findDataFile(net.path.string(), "no-such-photo.png"), "");
  EXPECT_EQ(findDataFile("", kData + "/fruits.jpg"), kData + "/fruits.jpg") << "an absolute path as it is";
  EXPECT_EQ(dataSearchPath().back(), kData);
}

TEST(ListFiles, AMissingFolderOrNoMatchSaysWhere) {
  TempDir t;
  Harness h("IO/ListFiles");
  h.set("pattern", std::string("no-such-file-*.jpg"));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "no file matches 'no-such-file-*.jpg' in the net's folder or on the data search path")) << h.error();
  EXPECT_TRUE(contains(h.error(), kData)) << "every place looked: " << h.error();
  h.set("folder", t.file("nowhere"));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "folder '" + t.file("nowhere") + "' does not exist")) << h.error();
  h.set("folder", std::string("nowhere-relative"));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "folder 'nowhere-relative' is not in ")) << h.error();
  EXPECT_TRUE(contains(h.error(), kData)) << h.error();
  h.set("folder", t.write("plain", "x"));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "is not a folder")) << h.error();
  h.set("folder", t.path.string()).set("pattern", std::string("*.png"));
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "no file in '" + t.path.string() + "' matches '*.png'")) << h.error();
}

TEST(SaveImage, WritesLosslesslyAndReportsUnwritablePaths) {
  TempDir t;
  cv::Mat img = cv::imread(kData + "/baboon.jpg");
  Harness h("IO/SaveImage");
  h.set("path", t.file("b.png")).input("image", img);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::string>("path"), t.file("b.png"));
  EXPECT_EQ(cv::norm(cv::imread(t.file("b.png")), img, cv::NORM_INF), 0);
  // Missing folders are created.
  h.set("path", t.file("new/folder/c.png"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(cv::imread(t.file("new/folder/c.png")), img, cv::NORM_INF), 0);
  // A folder that cannot be made (a file is in the way): a clear message, even for root.
  const std::string blocked = t.write("plain-file", "x") + "/folder/b.png";
  h.set("path", blocked);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "cannot write '" + blocked + "'")) << h.error();
}
