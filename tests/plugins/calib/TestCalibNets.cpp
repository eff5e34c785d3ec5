// The calibration demo nets: their results equal the same pipeline written with plain OpenCV,
// and the chessboard detections of the calibration net run in parallel.

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>
#include <opencv2/imgcodecs.hpp>

#include "CalibTestData.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Pose.h"

using namespace inet;
using namespace inet::test;

namespace {
std::unique_ptr<Net> demo(const std::string& name) { return loadNet(sourceDir() + "/nets/" + name); }

cv::Mat matOf(const cv::Matx33d& m) { return cv::Mat(m).clone(); }

bool overlap(const TraceObserver::Span& a, const TraceObserver::Span& b) { return a.start < b.end && b.start < a.end; }
}  // namespace

TEST(CalibNets, CalibrateCameraFig7EqualsOpenCVAndDetectsInParallel) {
  TempDir tmp;
  auto net = demo("calibrate-camera-fig7.inet");
  net->setParamText("save.path", tmp.file("left-camera.yml"));
  TraceObserver trace;
  RunOptions o;
  o.threads = 2;
  o.observer = &trace;
  Executor ex(*net, o);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);

  // Plain OpenCV on the same images with the same flags.
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<Points2D> img;
  for (const auto& v : calibViews()) {
    bool found = false;
    Points2D c = referenceCorners(grayView("left" + v + ".jpg"), &found);
    ASSERT_TRUE(found) << "left" << v;
    obj.push_back(board96());
    img.push_back(c);
  }
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
  std::vector<cv::Mat> rv, tv;
  const double rms = cv::calibrateCamera(obj, img, cv::Size(640, 480), K, D, rv, tv);
  const Block& cal = *net->blockByName("calibrate");
  const auto& cam = cal.output("camera").get<CameraModel>();
  EXPECT_LT(relDiff(matOf(cam.K), K), 1e-9) << cv::Mat(cam.K) << "\n" << K;
  EXPECT_LT(relDiff(cam.distortion, D.reshape(1, 1)), 1e-9);
  EXPECT_NEAR(number(cal, "rms"), rms, 1e-12);
  EXPECT_EQ(number(cal, "views-used"), 13);
  std::cout << "calibrate-camera.inet: rms " << number(cal, "rms") << " px (OpenCV " << rms << "), fx "
            << cam.K(0, 0) << " (OpenCV " << K.at<double>(0, 0) << ")\n";

  // The camera file the net wrote is the same model.
  cv::FileStorage fs(tmp.file("left-camera.yml"), cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat fk;
  fs["camera_matrix"] >> fk;
  EXPECT_EQ(cv::norm(fk, K, cv::NORM_INF), cv::norm(matOf(cam.K), K, cv::NORM_INF));

  // The 13 detections ran concurrently: with 2 threads, some pairs overlap in time. oneTBB 2021.8
  // gives a new arena its worker only some 0.1 to 0.3 s after another arena was destroyed (the
  // other tests' executors), and a machine busy with other work may leave no second core free:
  // so if the first pass did not overlap, the test waits half a second and traces up to 5 passes.
  auto overlappingPairs = [&](const TraceObserver& t) {
    std::vector<TraceObserver::Span> det;
    for (const auto& s : t.spans())
      if (net->block(s.id)->type() == "Calibration/FindChessboard") det.push_back(s);
    EXPECT_EQ(det.size(), 13u);
    int pairs = 0;
    for (std::size_t i = 0; i < det.size(); ++i)
      for (std::size_t j = i + 1; j < det.size(); ++j) pairs += overlap(det[i], det[j]);
    return pairs;
  };
  int pairs = overlappingPairs(trace), passes = 1;
  RunOptions again = o;
  again.incremental = false;
  Executor ex2(*net, again);
  if (pairs == 0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  while (pairs == 0 && passes < 6) {
    TraceObserver t;
    ex2.setObserver(&t);
    ASSERT_EQ(ex2.run().status, RunStatus::Done);
    pairs = overlappingPairs(t);
    ++passes;
  }
  EXPECT_GE(pairs, 1) << "no two chessboard detections ran at the same time in " << passes << " passes";
  std::cout << "overlapping detection pairs with 2 threads: " << pairs << " (pass " << passes << ")\n";
}

TEST(CalibNets, CalibrateCameraFig7SkipsAViewWithoutABoard) {
  auto net = demo("calibrate-camera-fig7.inet");
  // A view of something else: the board is not found there; the calibration uses the others.
  net->blockByName("left05")->setParam("path", kData + "/aloeL.jpg");
  net->removeBlock(net->blockByName("save")->id());  // no camera file from this test
  EventLog log;
  RunOptions o;
  o.log = &log;
  Executor ex(*net, o);
  RunResult r = ex.run();
  // aloeL.jpg is not 640x480: the calibration refuses views of different sizes, naming them.
  ASSERT_EQ(r.status, RunStatus::Failed);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_TRUE(contains(r.failures.front().text, "views of different sizes")) << r.failures.front().text;
  // Unlinking that view's image leaves a view without a board, which is skipped.
  net->disconnect(net->blockByName("calibrate")->id(), "image4");
  log.clear();
  r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
  EXPECT_EQ(number(*net->blockByName("calibrate"), "views-used"), 12);
  bool warnedDetect = false, warnedCal = false;
  for (const auto& e : log.events()) {
    warnedDetect |= e.level == LogLevel::Warning && e.blockName == "board05" && contains(e.text, "view 'board05'");
    warnedCal |= e.level == LogLevel::Warning && contains(e.text, "view 4 (input 'corners4') has no board: skipped");
  }
  EXPECT_TRUE(warnedDetect);
  EXPECT_TRUE(warnedCal);
}

// The folder version: IO/ListFiles -> Net/ForEach(find-board.inet) -> one calibration. The
// same camera as plain OpenCV on the same files, for either camera by one parameter.
TEST(CalibNets, CalibrateCameraFromAFolderEqualsOpenCVForEitherCamera) {
  for (const std::string side : {"left", "right"}) {
    TempDir tmp;
    auto net = demo("calibrate-camera.inet");
    net->setParamText("save.path", tmp.file(side + "-camera.yml"));
    if (side == "right") net->setParamText("views.pattern", "right[0-9][0-9].jpg");
    Executor ex(*net, {.threads = 2});
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);
    std::vector<std::vector<cv::Point3f>> obj;
    std::vector<Points2D> img;
    for (const auto& v : calibViews()) {
      bool found = false;
      img.push_back(referenceCorners(grayView(side + v + ".jpg"), &found));
      ASSERT_TRUE(found) << side << v;
      obj.push_back(board96());
    }
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
    std::vector<cv::Mat> rv, tv;
    const double rms = cv::calibrateCamera(obj, img, cv::Size(640, 480), K, D, rv, tv);
    const Block& cal = *net->blockByName("calibrate");
    const auto& cam = cal.output("camera").get<CameraModel>();
    EXPECT_LT(relDiff(matOf(cam.K), K), 1e-9) << side << "\n" << cv::Mat(cam.K) << "\n" << K;
    EXPECT_LT(relDiff(cam.distortion, D.reshape(1, 1)), 1e-9) << side;
    EXPECT_NEAR(number(cal, "rms"), rms, 1e-12) << side;
    EXPECT_EQ(number(cal, "views-used"), 13);
    // A camera worth keeping: sub-pixel fit, the principal point near the centre of the image.
    EXPECT_LT(rms, 0.5) << side;
    EXPECT_NEAR(cam.K(0, 2), 320, 40) << side;
    EXPECT_NEAR(cam.K(1, 2), 240, 40) << side;
    EXPECT_TRUE(std::filesystem::exists(tmp.file(side + "-camera.yml")));
    std::cout << side << ": rms " << rms << " px, fx " << cam.K(0, 0) << "\n";
  }
}

// A folder with a view that shows no board and a file that is no image: the view is skipped,
// the file fails its element (named by index) and, with on-failure = skip, the rest calibrate.
TEST(CalibNets, CalibrateCameraFromAFolderSkipsWhatHasNoBoard) {
  TempDir dir;
  for (const char* v : {"01", "02", "03", "04"})
    std::filesystem::copy_file(kData + "/left" + std::string(v) + ".jpg", dir.file("view" + std::string(v) + ".jpg"));
  cv::imwrite(dir.file("view05.jpg"), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));  // a gray wall
  dir.write("view06.jpg", "not a JPEG");
  auto net = demo("calibrate-camera.inet");
  net->removeBlock(net->blockByName("save")->id());
  net->setParamText("views.folder", dir.path.string());
  net->setParamText("views.pattern", "view*.jpg");
  EventLog log;
  Executor ex(*net, {.log = &log});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].blockId, net->blockByName("boards")->id());
  EXPECT_TRUE(contains(r.failures[0].text, "1 of 6 elements")) << r.failures[0].text;
  EXPECT_TRUE(contains(r.failures[0].text, "element 5: ")) << r.failures[0].text;
  EXPECT_TRUE(contains(r.failures[0].text, "view06.jpg' is not an image")) << r.failures[0].text;

  net->setParamText("boards.on-failure", "skip");
  log.clear();
  r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
  const Block& cal = *net->blockByName("calibrate");
  EXPECT_EQ(number(cal, "views-used"), 4);
  bool skipped = false;
  for (const auto& e : log.events())
    skipped |= e.level == LogLevel::Warning && contains(e.text, "view 4 (input 'view-corners[4]') has no board: skipped");
  EXPECT_TRUE(skipped);
}

TEST(CalibNets, StereoCalibrateEqualsOpenCVAndRectifiesRows) {
  TempDir tmp;
  auto net = demo("stereo-calibrate.inet");
  net->setParamText("saveLeft.path", tmp.file("rectified-left01.png"));
  net->setParamText("saveRight.path", tmp.file("rectified-right01.png"));
  net->setParamText("saveCameraLeft.path", tmp.file("stereo-left.yml"));
  net->setParamText("saveCameraRight.path", tmp.file("stereo-right.yml"));
  Executor ex(*net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);

  const auto& L = referenceViews("left");
  const auto& R = referenceViews("right");
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<Points2D> a, b;
  for (std::size_t i = 0; i < L.size(); ++i)
    if (!L[i].empty() && !R[i].empty()) {
      obj.push_back(board96());
      a.push_back(L[i]);
      b.push_back(R[i]);
    }
  const cv::Size size(640, 480);
  cv::Mat K1 = cv::initCameraMatrix2D(obj, a, size, 0), K2 = cv::initCameraMatrix2D(obj, b, size, 0), D1, D2, Rm, T, E, F;
  const double rms = cv::stereoCalibrate(
      obj, a, b, K1, D1, K2, D2, size, Rm, T, E, F,
      cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_SAME_FOCAL_LENGTH |
          cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 | cv::CALIB_FIX_K4 | cv::CALIB_FIX_K5,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  const Block& st = *net->blockByName("stereo");
  EXPECT_NEAR(number(st, "rms"), rms, 1e-9);
  EXPECT_LT(relDiff(st.output("T").get<cv::Mat>(), T), 1e-8);
  EXPECT_LT(relDiff(st.output("R").get<cv::Mat>(), Rm), 1e-8);

  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K1, D1, K2, D2, size, Rm, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1);
  const Block& rect = *net->blockByName("rectify");
  EXPECT_LT(relDiff(rect.output("P2").get<cv::Mat>(), P2), 1e-8);
  EXPECT_LT(relDiff(rect.output("Q").get<cv::Mat>(), Q), 1e-8);

  // Rows: corresponding corners after rectification, with the net's matrices and OpenCV's.
  auto rowError = [&](const cv::Mat& r1, const cv::Mat& p1, const cv::Mat& r2, const cv::Mat& p2) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      Points2D ua, ub;
      cv::undistortPoints(a[i], ua, K1, D1, r1, p1);
      cv::undistortPoints(b[i], ub, K2, D2, r2, p2);
      for (std::size_t k = 0; k < ua.size(); ++k, ++n) sum += std::abs(ua[k].y - ub[k].y);
    }
    return sum / n;
  };
  const double netRows = rowError(rect.output("R1").get<cv::Mat>(), rect.output("P1").get<cv::Mat>(),
                                  rect.output("R2").get<cv::Mat>(), rect.output("P2").get<cv::Mat>());
  const double cvRows = rowError(R1, P1, R2, P2);
  EXPECT_LT(netRows, 1.0);
  EXPECT_NEAR(netRows, cvRows, 1e-6);
  std::cout << "stereo-calibrate.inet: rms " << number(st, "rms") << " px (OpenCV " << rms
            << "), mean row difference after rectification " << netRows << " px (OpenCV " << cvRows << ")\n";

  // The rectified first pair, as written, equals OpenCV's remap; its chessboard rows line up.
  cv::Mat m1, m2, want;
  cv::initUndistortRectifyMap(K1, D1, R1, P1, size, CV_16SC2, m1, m2);
  cv::remap(grayView("left01.jpg"), want, m1, m2, cv::INTER_LINEAR);
  const cv::Mat& got = net->blockByName("rectifyLeft")->output("image").get<cv::Mat>();
  EXPECT_LE(cv::norm(got, want, cv::NORM_INF), 1.0);
  cv::Mat written = cv::imread(tmp.file("rectified-left01.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(cv::norm(written, got, cv::NORM_INF), 0.0);
  cv::Mat wr = cv::imread(tmp.file("rectified-right01.png"), cv::IMREAD_UNCHANGED);
  bool fl = false, fr = false;
  Points2D cl = referenceCorners(written, &fl), cr = referenceCorners(wr, &fr);
  ASSERT_TRUE(fl && fr);
  double rows = 0;
  for (std::size_t k = 0; k < cl.size(); ++k) rows += std::abs(cl[k].y - cr[k].y);
  EXPECT_LT(rows / cl.size(), 1.0) << "corners found in the rectified images";
}

TEST(CalibNets, DemoNetsRunWithInetRun) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path / "nets");
  std::filesystem::create_directories(tmp.path / "out");
  std::filesystem::create_directories(tmp.path / "nets" / "subnets");
  std::filesystem::copy_file(sourceDir() + "/nets/subnets/find-board.inet", tmp.path / "nets" / "subnets" / "find-board.inet");
  for (const char* n : {"calibrate-camera.inet", "calibrate-camera-fig7.inet", "stereo-calibrate.inet"}) {
    std::filesystem::copy_file(sourceDir() + "/nets/" + n, tmp.path / "nets" / n);
    std::string cmd = std::string(INET_RUN) + " " + (tmp.path / "nets" / n).string() + " --frames 3 --quiet";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "out" / "left-camera.yml"));
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "out" / "rectified-left01.png"));
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "out" / "stereo-right.yml"));
}
