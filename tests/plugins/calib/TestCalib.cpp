// The calib plug-in's blocks, each checked against the same calls in plain OpenCV on the same
// data, or against a known ground truth; and their refusals of bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>

#include "BlockHarness.h"
#include "CalibTestData.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Pose.h"

using namespace inet;
using namespace inet::test;

namespace {

bool hasEvent(const EventLog& log, LogLevel level, const std::string& part) {
  for (const auto& e : log.events())
    if (e.level == level && contains(e.text, part)) return true;
  return false;
}

cv::Mat matOf(const cv::Matx33d& m) { return cv::Mat(m).clone(); }

/// The plain OpenCV calibration of the left views (flags 0, the block's default criteria).
struct Reference {
  cv::Mat K, D, perView;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0;
};
Reference calibrate(const std::vector<Points2D>& views, cv::Size size, int flags = 0) {
  Reference r;
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<Points2D> img;
  for (const auto& v : views)
    if (!v.empty()) {
      obj.push_back(board96());
      img.push_back(v);
    }
  r.K = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat si, se;
  r.rms = cv::calibrateCamera(obj, img, size, r.K, r.D, r.rvecs, r.tvecs, si, se, r.perView, flags,
                              cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, DBL_EPSILON));
  return r;
}

CameraModel leftCamera() {
  static CameraModel cam = [] {
    Reference r = calibrate(referenceViews("left"), cv::Size(640, 480));
    CameraModel c;
    c.K = cv::Matx33d(r.K);
    c.distortion = r.D.reshape(1, 1).clone();
    c.imageSize = cv::Size(640, 480);
    return c;
  }();
  return cam;
}

void feedViews(Harness& h, const std::vector<Points2D>& views, const char* prefix = "corners") {
  for (std::size_t i = 0; i < views.size(); ++i) h.input(prefix + std::to_string(i), views[i]);
}

Pose randomPose(cv::RNG& rng, double angle, double dist) {
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << rng.uniform(-angle, angle), rng.uniform(-angle, angle), rng.uniform(-angle, angle));
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.matrix()(r, c) = R.at<double>(r, c);
  p.translation() = Eigen::Vector3d(rng.uniform(-dist, dist), rng.uniform(-dist, dist), rng.uniform(-dist, dist));
  return p;
}

double rotationErrorDeg(const Pose& a, const Pose& b) {
  Eigen::AngleAxisd d((a.rotation().transpose() * b.rotation()));
  return std::abs(d.angle()) * 180.0 / CV_PI;
}

}  // namespace

// ---- detection ------------------------------------------------------------------------------

TEST(Calib, FindChessboardEqualsOpenCV) {
  for (const std::string name : {"left01.jpg", "left07.jpg", "right12.jpg"}) {
    cv::Mat gray = grayView(name);
    ASSERT_FALSE(gray.empty()) << name;
    bool found = false;
    Points2D want = referenceCorners(gray, &found);
    ASSERT_TRUE(found) << name;
    Harness h("Calibration/FindChessboard");
    h.input("image", gray);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(h.out<bool>("found"));
    const auto& got = h.out<Points2D>("corners");
    ASSERT_EQ(got.size(), 54u);
    EXPECT_EQ(cv::norm(cv::Mat(got), cv::Mat(want), cv::NORM_INF), 0.0) << name;

    // A BGR view gives the corners of its gray conversion.
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    Harness c("Calibration/FindChessboard");
    c.input("image", bgr);
    ASSERT_TRUE(c.run()) << c.error();
    EXPECT_EQ(cv::norm(cv::Mat(c.out<Points2D>("corners")), cv::Mat(want), cv::NORM_INF), 0.0) << name;
  }
}

TEST(Calib, FindChessboardWithoutRefinementGivesTheRawCorners) {
  cv::Mat gray = grayView("left03.jpg");
  Points2D raw;
  ASSERT_TRUE(cv::findChessboardCorners(gray, cv::Size(9, 6), raw, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE));
  Harness h("Calibration/FindChessboard");
  h.set("refine", false).input("image", gray);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(cv::Mat(h.out<Points2D>("corners")), cv::Mat(raw), cv::NORM_INF), 0.0);
  // And the refined ones moved, by less than the window.
  Points2D ref = referenceCorners(gray);
  double moved = cv::norm(cv::Mat(ref), cv::Mat(raw), cv::NORM_INF);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 11.0);
}

TEST(Calib, FindChessboardWithoutABoardWarnsAndGoesOn) {
  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness h("Calibration/FindChessboard", o);
  h.input("image", cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_FALSE(h.out<bool>("found"));
  EXPECT_TRUE(h.out<Points2D>("corners").empty());
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "view 'block': no 9x6 chessboard found")) << log.size();

  // A board of another size is not found either.
  Harness w("Calibration/FindChessboard");
  w.set("columns", std::int64_t{7}).set("rows", std::int64_t{5}).input("image", grayView("left01.jpg"));
  ASSERT_TRUE(w.run()) << w.error();
  EXPECT_FALSE(w.out<bool>("found"));
}

TEST(Calib, FindChessboardRefusesBadImages) {
  Harness h("Calibration/FindChessboard");
  h.input("image", cv::Mat(48, 64, CV_16UC1, cv::Scalar(0)));
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'image' must be 8-bit")) << h.error();
  Harness e("Calibration/FindChessboard");
  e.input("image", cv::Mat());
  EXPECT_FALSE(e.run());
  EXPECT_TRUE(contains(e.error(), "'image'")) << e.error();
  Harness t("Calibration/FindChessboard");
  EXPECT_THROW(t.set("columns", std::int64_t{1}), ParamError);
}

namespace {
/// White board with black discs at known centres: symmetric (cols x rows, step px) or asymmetric.
cv::Mat circleBoard(int cols, int rows, bool asymmetric, Points2D& centres) {
  const int step = 40, r = 12;
  cv::Mat img(rows * step + 2 * step, (2 * cols + 2) * step, CV_8UC1, cv::Scalar(255));
  centres.clear();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double x = asymmetric ? (2 * j + i % 2) * step : 2 * j * step;
      const cv::Point2f c(float(x + 1.5 * step), float(i * step + 1.5 * step));
      centres.push_back(c);
      // Anti-aliased disc, drawn with 4 fractional bits so that the centre is exact.
      cv::circle(img, cv::Point(cvRound(c.x * 16), cvRound(c.y * 16)), r * 16, cv::Scalar(0), cv::FILLED, cv::LINE_AA, 4);
    }
  return img;
}
}  // namespace

TEST(Calib, FindCircleGridEqualsOpenCVAndTheDrawnCentres) {
  for (bool asym : {false, true}) {
    Points2D truth;
    const int cols = asym ? 4 : 6, rows = asym ? 11 : 5;
    cv::Mat img = circleBoard(cols, rows, asym, truth);
    Points2D want;
    ASSERT_TRUE(cv::findCirclesGrid(img, cv::Size(cols, rows), want,
                                    asym ? cv::CALIB_CB_ASYMMETRIC_GRID : cv::CALIB_CB_SYMMETRIC_GRID));
    Harness h("Calibration/FindCircleGrid");
    h.set("grid", std::string(asym ? "asymmetric" : "symmetric"))
        .set("columns", std::int64_t{cols})
        .set("rows", std::int64_t{rows})
        .input("image", img);
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_TRUE(h.out<bool>("found"));
    const auto& got = h.out<Points2D>("centers");
    ASSERT_EQ(got.size(), truth.size());
    EXPECT_EQ(cv::norm(cv::Mat(got), cv::Mat(want), cv::NORM_INF), 0.0);
    // Every drawn centre is found within a tenth of a pixel (in some order of the grid).
    double worst = 0;
    for (const auto& t : truth) {
      double best = 1e9;
      for (const auto& g : got) best = std::min(best, double(cv::norm(g - t)));
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 0.1) << (asym ? "asymmetric" : "symmetric");
  }
  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness none("Calibration/FindCircleGrid", o);
  none.input("image", cv::Mat(200, 300, CV_8UC3, cv::Scalar(255, 255, 255)));
  ASSERT_TRUE(none.run()) << none.error();
  EXPECT_FALSE(none.out<bool>("found"));
  EXPECT_TRUE(none.out<Points2D>("centers").empty());
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "no 4x11 circle grid found"));
}

TEST(Calib, FindCharucoEqualsOpenCVOnADrawnBoard) {
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  auto board = cv::aruco::CharucoBoard::create(5, 7, 40.f, 20.f, dict);
  cv::Mat img;
  board->draw(cv::Size(520, 720), img, 10, 1);  // 100 px squares inside a 10 px margin
  std::vector<std::vector<cv::Point2f>> mc;
  std::vector<int> mids;
  cv::aruco::detectMarkers(img, dict, mc, mids);
  Points2D want;
  std::vector<int> wantIds;
  cv::aruco::interpolateCornersCharuco(mc, mids, img, board, want, wantIds);
  ASSERT_EQ(want.size(), 24u);

  Harness h("Calibration/FindCharuco");
  h.input("image", img);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(h.out<bool>("found"));
  EXPECT_EQ(h.number("markers"), double(mids.size()));
  EXPECT_EQ(mids.size(), 17u) << "a 5x7 ChArUco board has 17 markers";
  const auto& got = h.out<Points2D>("corners");
  const auto& ids = h.out<Numbers>("ids");
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(ids.size(), wantIds.size());
  EXPECT_EQ(cv::norm(cv::Mat(got), cv::Mat(want), cv::NORM_INF), 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], wantIds[i]);
  // Ground truth: the board's corners sit on the 100 px square grid of the drawing.
  for (std::size_t i = 0; i < got.size(); ++i) {
    const cv::Point3f& o = board->chessboardCorners[static_cast<std::size_t>(ids[i])];
    cv::Point2f expect(10.f + o.x * 2.5f, 10.f + o.y * 2.5f);
    EXPECT_LT(cv::norm(got[i] - expect), 1.0) << "corner " << ids[i];
  }

  // Half the board hidden: the visible corners are still found, with their ids.
  cv::Mat half = img.clone();
  half(cv::Rect(0, 0, half.cols, half.rows / 2)).setTo(255);
  Harness p("Calibration/FindCharuco");
  p.input("image", half);
  ASSERT_TRUE(p.run()) << p.error();
  EXPECT_GT(p.out<Points2D>("corners").size(), 4u);
  EXPECT_LT(p.out<Points2D>("corners").size(), 24u);

  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness none("Calibration/FindCharuco", o);
  none.input("image", cv::Mat(300, 300, CV_8UC1, cv::Scalar(255)));
  ASSERT_TRUE(none.run()) << none.error();
  EXPECT_FALSE(none.out<bool>("found"));
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "no ChArUco corner found"));

  Harness bad("Calibration/FindCharuco");
  bad.set("marker-length", 50.0).input("image", img);
  EXPECT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "'marker-length'")) << bad.error();
}

// ---- intrinsic calibration ------------------------------------------------------------------

TEST(Calib, CalibrateCameraEqualsOpenCV) {
  const auto& views = referenceViews("left");
  const int n = static_cast<int>(views.size());
  for (const auto& v : views) ASSERT_EQ(v.size(), 54u);
  Reference want = calibrate(views, cv::Size(640, 480));

  Harness h("Calibration/CalibrateCamera");
  h.set("views", std::int64_t{n});
  feedViews(h, views);
  for (int i = 0; i < n; ++i) h.input("image" + std::to_string(i), grayView("left" + calibViews()[static_cast<std::size_t>(i)] + ".jpg"));
  ASSERT_TRUE(h.run()) << h.error();
  const auto& cam = h.out<CameraModel>("camera");
  EXPECT_LT(relDiff(matOf(cam.K), want.K), 1e-9) << cv::Mat(cam.K) << "\n" << want.K;
  EXPECT_LT(relDiff(cam.distortion, want.D.reshape(1, 1)), 1e-9);
  EXPECT_EQ(cam.imageSize, cv::Size(640, 480));
  EXPECT_NEAR(h.number("rms"), want.rms, 1e-12);
  EXPECT_LT(want.rms, 0.5) << "the sample's views give a good calibration";
  EXPECT_EQ(h.number("views-used"), n);
  const auto& errs = h.out<Numbers>("view-errors");
  ASSERT_EQ(errs.size(), views.size());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(errs[static_cast<std::size_t>(i)], want.perView.at<double>(i), 1e-12);
  const auto& poses = h.out<cv::Mat>("poses");
  ASSERT_EQ(poses.rows, n);
  ASSERT_EQ(poses.cols, 6);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(poses.at<double>(i, k), want.rvecs[static_cast<std::size_t>(i)].at<double>(k), 1e-9);
      EXPECT_NEAR(poses.at<double>(i, 3 + k), want.tvecs[static_cast<std::size_t>(i)].at<double>(k), 1e-6);
    }
  // Plausible physics: focal length near OpenCV's sample result (536 px), centre near the middle.
  EXPECT_NEAR(cam.K(0, 0), 536, 15);
  EXPECT_NEAR(cam.K(0, 2), 320, 40);

  // The image size given as parameters gives the same camera.
  Harness p("Calibration/CalibrateCamera");
  p.set("views", std::int64_t{n}).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
  feedViews(p, views);
  ASSERT_TRUE(p.run()) << p.error();
  EXPECT_EQ(cv::norm(matOf(p.out<CameraModel>("camera").K), matOf(cam.K), cv::NORM_INF), 0.0);
}

TEST(Calib, CalibrateCameraFlagsEqualOpenCV) {
  const auto& views = referenceViews("left");
  const int flags = cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  Reference want = calibrate(views, cv::Size(640, 480), flags);
  Harness h("Calibration/CalibrateCamera");
  h.set("views", std::int64_t(views.size())).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
  h.set("fix-aspect-ratio", true).set("zero-tangent", true).set("fix-k3", true);
  feedViews(h, views);
  ASSERT_TRUE(h.run()) << h.error();
  const auto& cam = h.out<CameraModel>("camera");
  EXPECT_LT(relDiff(matOf(cam.K), want.K), 1e-9);
  EXPECT_EQ(cam.K(0, 0), cam.K(1, 1));
  EXPECT_EQ(cam.distortion.at<double>(2), 0.0);
  EXPECT_EQ(cam.distortion.at<double>(4), 0.0);
  EXPECT_NEAR(h.number("rms"), want.rms, 1e-12);
}

TEST(Calib, CalibrateCameraSkipsViewsWithoutABoard) {
  auto views = referenceViews("left");
  views[2].clear();
  views[5].clear();
  Reference want = calibrate(views, cv::Size(640, 480));
  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness h("Calibration/CalibrateCamera", o);
  h.set("views", std::int64_t(views.size())).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
  feedViews(h, views);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("views-used"), double(views.size() - 2));
  EXPECT_EQ(h.out<Numbers>("view-errors").size(), views.size() - 2);
  EXPECT_EQ(h.out<cv::Mat>("poses").rows, int(views.size() - 2));
  EXPECT_LT(relDiff(matOf(h.out<CameraModel>("camera").K), want.K), 1e-9);
  EXPECT_NEAR(h.number("rms"), want.rms, 1e-12);
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "view 2 (input 'corners2') has no board: skipped"));
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "view 5 (input 'corners5') has no board: skipped"));
}

TEST(Calib, CalibrateCameraRefusesBadInput) {
  auto views = referenceViews("left");
  auto make = [&](const std::vector<Points2D>& v) {
    auto h = std::make_unique<Harness>("Calibration/CalibrateCamera");
    h->set("views", std::int64_t(v.size()));
    feedViews(*h, v);
    return h;
  };
  {  // too few views with a board
    std::vector<Points2D> v(views.size());
    v[0] = views[0];
    v[4] = views[4];
    auto h = make(v);
    h->set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
    EXPECT_FALSE(h->run());
    EXPECT_TRUE(contains(h->error(), "only 2 of 13 views had a board (views 0, 4); a calibration needs at least 3"))
        << h->error();
  }
  {  // no image size
    auto h = make(views);
    EXPECT_FALSE(h->run());
    EXPECT_TRUE(contains(h->error(), "image size is unknown")) << h->error();
  }
  {  // views of different sizes
    auto h = make(views);
    h->input("image0", cv::Mat(480, 640, CV_8UC1, cv::Scalar(0))).input("image3", cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)));
    EXPECT_FALSE(h->run());
    EXPECT_TRUE(contains(h->error(), "views of different sizes: input 'image3' is 320x240 but 'image0' is 640x480"))
        << h->error();
  }
  {  // a view with the wrong number of points
    auto v = views;
    v[1].resize(40);
    auto h = make(v);
    h->set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
    EXPECT_FALSE(h->run());
    EXPECT_TRUE(contains(h->error(), "input 'corners1' has 40 points but the board has 54")) << h->error();
  }
  {  // points outside the stated image
    auto h = make(views);
    h->set("image-width", std::int64_t{320}).set("image-height", std::int64_t{240});
    EXPECT_FALSE(h->run());
    EXPECT_TRUE(contains(h->error(), "outside the 320x240 image")) << h->error();
  }
  {  // a value of the wrong type
    Harness h("Calibration/CalibrateCamera");
    h.set("views", std::int64_t{3}).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
    h.input("corners0", views[0]).input("corners1", views[1]).inputValue("corners2", Value::make<double>(type::Double, 1.0));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "corners2")) << h.error();
  }
}

// ---- stereo ---------------------------------------------------------------------------------

namespace {
struct StereoReference {
  cv::Mat K1, D1, K2, D2, R, T, E, F;
  double rms = 0;
};
StereoReference stereoReference(int flags, const CameraModel* l = nullptr, const CameraModel* r = nullptr) {
  const auto& L = referenceViews("left");
  const auto& Rv = referenceViews("right");
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<Points2D> a, b;
  for (std::size_t i = 0; i < L.size(); ++i)
    if (!L[i].empty() && !Rv[i].empty()) {
      obj.push_back(board96());
      a.push_back(L[i]);
      b.push_back(Rv[i]);
    }
  StereoReference s;
  const cv::Size size(640, 480);
  if (l) {
    s.K1 = matOf(l->K);
    s.D1 = l->distortion.clone();
    s.K2 = matOf(r->K);
    s.D2 = r->distortion.clone();
  } else {
    s.K1 = cv::initCameraMatrix2D(obj, a, size, 0);
    s.K2 = cv::initCameraMatrix2D(obj, b, size, 0);
  }
  s.rms = cv::stereoCalibrate(obj, a, b, s.K1, s.D1, s.K2, s.D2, size, s.R, s.T, s.E, s.F, flags,
                              cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  return s;
}
const int kSampleFlags = cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS |
                         cv::CALIB_SAME_FOCAL_LENGTH | cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 | cv::CALIB_FIX_K4 |
                         cv::CALIB_FIX_K5;

void feedStereo(Harness& h) {
  const auto& L = referenceViews("left");
  const auto& R = referenceViews("right");
  h.set("views", std::int64_t(L.size()));
  feedViews(h, L, "left");
  feedViews(h, R, "right");
  h.input("image", grayView("left01.jpg"));
}
}  // namespace

TEST(Calib, StereoCalibrateEqualsOpenCVsSample) {
  StereoReference want = stereoReference(kSampleFlags);
  Harness h("Calibration/StereoCalibrate");
  feedStereo(h);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_NEAR(h.number("rms"), want.rms, 1e-9);
  EXPECT_LT(want.rms, 1.0);
  EXPECT_EQ(h.number("views-used"), 13);
  EXPECT_LT(relDiff(h.out<cv::Mat>("R"), want.R), 1e-8);
  EXPECT_LT(relDiff(h.out<cv::Mat>("T"), want.T), 1e-8);
  EXPECT_LT(relDiff(h.out<cv::Mat>("E"), want.E), 1e-8);
  EXPECT_LT(relDiff(h.out<cv::Mat>("F"), want.F), 1e-8);
  const auto& cl = h.out<CameraModel>("camera-left");
  const auto& cr = h.out<CameraModel>("camera-right");
  EXPECT_LT(relDiff(matOf(cl.K), want.K1), 1e-8);
  EXPECT_LT(relDiff(matOf(cr.K), want.K2), 1e-8);
  EXPECT_LT(relDiff(cl.distortion, want.D1.reshape(1, 1)), 1e-8);
  EXPECT_LT(relDiff(cr.distortion, want.D2.reshape(1, 1)), 1e-8);
  // The pose output is [R|T]; the right camera's pose is its inverse.
  const Pose& pose = h.out<Pose>("pose");
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(pose.translation()(r), want.T.at<double>(r), 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pose.linear()(r, c), want.R.at<double>(r, c), 1e-9);
  }
  EXPECT_TRUE((cr.pose * pose).matrix().isIdentity(1e-9));
  EXPECT_TRUE(cl.pose.matrix().isIdentity());
  // The sample's rig: cameras side by side, about 3.3 squares (83 mm) apart along x.
  EXPECT_NEAR(std::abs(want.T.at<double>(0)), 83, 10);
}

TEST(Calib, StereoCalibrateWithFixedIntrinsicsEqualsOpenCV) {
  CameraModel left = leftCamera();
  Reference r = calibrate(referenceViews("right"), cv::Size(640, 480));
  CameraModel right;
  right.K = cv::Matx33d(r.K);
  right.distortion = r.D.reshape(1, 1).clone();
  right.imageSize = cv::Size(640, 480);
  StereoReference want = stereoReference(cv::CALIB_FIX_INTRINSIC, &left, &right);
  Harness h("Calibration/StereoCalibrate");
  h.set("intrinsics", std::string("fixed"));
  feedStereo(h);
  h.input("camera-left", left).input("camera-right", right);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_NEAR(h.number("rms"), want.rms, 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("T"), want.T), 1e-8);
  EXPECT_EQ(cv::norm(matOf(h.out<CameraModel>("camera-left").K), matOf(left.K), cv::NORM_INF), 0.0);

  Harness missing("Calibration/StereoCalibrate");
  missing.set("intrinsics", std::string("guess"));
  feedStereo(missing);
  EXPECT_FALSE(missing.run());
  EXPECT_TRUE(contains(missing.error(), "'intrinsics' is guess but input 'camera-left' is not linked")) << missing.error();

  CameraModel small = left;
  small.imageSize = cv::Size(320, 240);
  Harness sized("Calibration/StereoCalibrate");
  sized.set("intrinsics", std::string("fixed"));
  feedStereo(sized);
  sized.input("camera-left", small).input("camera-right", right);
  EXPECT_FALSE(sized.run());
  EXPECT_TRUE(contains(sized.error(), "'camera-left' was calibrated at 320x240")) << sized.error();
}

TEST(Calib, StereoRectifyAndRemapEqualOpenCVAndAlignRows) {
  StereoReference s = stereoReference(kSampleFlags);
  const cv::Size size(640, 480);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(s.K1, s.D1, s.K2, s.D2, size, s.R, s.T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1);
  CameraModel l, r;
  l.K = cv::Matx33d(s.K1);
  l.distortion = s.D1.reshape(1, 1).clone();
  l.imageSize = size;
  r.K = cv::Matx33d(s.K2);
  r.distortion = s.D2.reshape(1, 1).clone();
  r.imageSize = size;
  Pose pose = Pose::Identity();
  for (int i = 0; i < 3; ++i) {
    pose.translation()(i) = s.T.at<double>(i);
    for (int j = 0; j < 3; ++j) pose.linear()(i, j) = s.R.at<double>(i, j);
  }
  Harness h("Calibration/StereoRectify");
  h.input("camera-left", l).input("camera-right", r).input("pose", pose);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_LT(relDiff(h.out<cv::Mat>("R1"), R1), 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("R2"), R2), 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("P1"), P1), 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("P2"), P2), 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("Q"), Q), 1e-9);

  // Rectified corners of every pair lie on the same rows.
  const auto& L = referenceViews("left");
  const auto& Rv = referenceViews("right");
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < L.size(); ++i) {
    Points2D a, b;
    cv::undistortPoints(L[i], a, s.K1, s.D1, h.out<cv::Mat>("R1"), h.out<cv::Mat>("P1"));
    cv::undistortPoints(Rv[i], b, s.K2, s.D2, h.out<cv::Mat>("R2"), h.out<cv::Mat>("P2"));
    for (std::size_t k = 0; k < a.size(); ++k, ++count) sum += std::abs(a[k].y - b[k].y);
  }
  EXPECT_LT(sum / count, 1.0) << "mean row difference " << sum / count;

  // RectifyImage equals initUndistortRectifyMap + remap.
  cv::Mat img = grayView("left01.jpg"), m1, m2, want;
  cv::initUndistortRectifyMap(s.K1, s.D1, R1, P1, size, CV_16SC2, m1, m2);
  cv::remap(img, want, m1, m2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  Harness rect("Calibration/RectifyImage");
  rect.input("image", img).input("camera", l).input("R", h.out<cv::Mat>("R1")).input("P", h.out<cv::Mat>("P1"));
  ASSERT_TRUE(rect.run()) << rect.error();
  EXPECT_EQ(cv::norm(rect.out<cv::Mat>("image"), want, cv::NORM_INF), 0.0);

  Harness badR("Calibration/RectifyImage");
  badR.input("image", img).input("camera", l).input("R", cv::Mat(cv::Mat::eye(4, 4, CV_64F)));
  EXPECT_FALSE(badR.run());
  EXPECT_TRUE(contains(badR.error(), "input 'R' must be a 3x3 rotation")) << badR.error();
  Harness badSize("Calibration/RectifyImage");
  badSize.input("image", cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))).input("camera", l);
  EXPECT_FALSE(badSize.run());
  EXPECT_TRUE(contains(badSize.error(), "input 'image' is 320x240 but the camera was calibrated at 640x480")) << badSize.error();

  CameraModel other = r;
  other.imageSize = cv::Size(320, 240);
  Harness mismatch("Calibration/StereoRectify");
  mismatch.input("camera-left", l).input("camera-right", other).input("pose", pose);
  EXPECT_FALSE(mismatch.run());
  EXPECT_TRUE(contains(mismatch.error(), "input 'camera-right' is 320x240 but 'camera-left' is 640x480")) << mismatch.error();
}

// ---- undistortion, camera files ----------------------------------------------------------------

TEST(Calib, UndistortEqualsOpenCV) {
  CameraModel cam = leftCamera();
  cv::Mat img = cv::imread(kData + "/left12.jpg");
  cv::Mat want;
  cv::undistort(img, want, matOf(cam.K), cam.distortion);
  Harness h("Calibration/Undistort");
  h.input("image", img).input("camera", cam);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(cv::norm(h.out<cv::Mat>("image"), want, cv::NORM_INF), 0.0);
  EXPECT_TRUE(h.out<CameraModel>("camera").distortion.empty());

  cv::Mat newK = cv::getOptimalNewCameraMatrix(matOf(cam.K), cam.distortion, img.size(), 0.5, img.size());
  cv::undistort(img, want, matOf(cam.K), cam.distortion, newK);
  Harness a("Calibration/Undistort");
  a.set("alpha", 0.5).input("image", img).input("camera", cam);
  ASSERT_TRUE(a.run()) << a.error();
  EXPECT_EQ(cv::norm(a.out<cv::Mat>("image"), want, cv::NORM_INF), 0.0);
  EXPECT_LT(relDiff(matOf(a.out<CameraModel>("camera").K), newK), 1e-12);

  // The undistorted chessboard corners lie on straight lines: each row fits a line far better.
  Points2D corners = referenceCorners(grayView("left12.jpg"));
  cv::Mat ug;
  cv::cvtColor(h.out<cv::Mat>("image"), ug, cv::COLOR_BGR2GRAY);
  bool found = false;
  Points2D straight = referenceCorners(ug, &found);
  ASSERT_TRUE(found);
  auto bend = [](const Points2D& p) {
    double worst = 0;
    for (int row = 0; row < 6; ++row) {
      Points2D line(p.begin() + row * 9, p.begin() + row * 9 + 9);
      cv::Vec4f l;
      cv::fitLine(line, l, cv::DIST_L2, 0, 0.01, 0.01);
      for (const auto& q : line) worst = std::max(worst, double(std::abs((q.x - l[2]) * l[1] - (q.y - l[3]) * l[0])));
    }
    return worst;
  };
  EXPECT_LT(bend(straight), bend(corners) / 2) << bend(straight) << " vs " << bend(corners);

  CameraModel bad = cam;
  bad.K(0, 0) = 0;
  Harness b("Calibration/Undistort");
  b.input("image", img).input("camera", bad);
  EXPECT_FALSE(b.run());
  EXPECT_TRUE(contains(b.error(), "input 'camera' is not a calibrated camera")) << b.error();
}

TEST(Calib, SaveAndLoadCameraRoundTripInOpenCVsFormat) {
  TempDir t;
  CameraModel cam = leftCamera();
  cam.pose.translation() = Eigen::Vector3d(1, 2, 3);
  Harness s("Calibration/SaveCamera");
  s.set("path", t.file("cam.yml")).input("camera", cam).input("rms", 0.25);
  ASSERT_TRUE(s.run()) << s.error();
  EXPECT_EQ(s.out<std::string>("path"), t.file("cam.yml"));
  {  // Plain OpenCV reads it with the keys of its calibration sample.
    cv::FileStorage fs(t.file("cam.yml"), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    cv::Mat K, D;
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> D;
    EXPECT_EQ(cv::norm(K, matOf(cam.K), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(D.reshape(1, 1), cam.distortion, cv::NORM_INF), 0.0);
    EXPECT_EQ(int(fs["image_width"]), 640);
    EXPECT_EQ(int(fs["image_height"]), 480);
    EXPECT_EQ(double(fs["avg_reprojection_error"]), 0.25);
  }
  Harness l("Calibration/LoadCamera");
  l.set("path", t.file("cam.yml"));
  ASSERT_TRUE(l.run()) << l.error();
  const auto& got = l.out<CameraModel>("camera");
  EXPECT_EQ(cv::norm(matOf(got.K), matOf(cam.K), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(got.distortion, cam.distortion, cv::NORM_INF), 0.0);
  EXPECT_EQ(got.imageSize, cam.imageSize);
  EXPECT_TRUE(got.pose.isApprox(cam.pose));
}

TEST(Calib, LoadCameraReadsOpenCVsSampleOutput) {
  const std::string file = kData + "/left_intrinsics.yml";
  cv::FileStorage fs(file, cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  cv::Mat K, D;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> D;
  Harness l("Calibration/LoadCamera");
  l.set("path", file);
  ASSERT_TRUE(l.run()) << l.error();
  const auto& cam = l.out<CameraModel>("camera");
  EXPECT_EQ(cv::norm(matOf(cam.K), K, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(cam.distortion, D.reshape(1, 1), cv::NORM_INF), 0.0);
  EXPECT_EQ(cam.imageSize, cv::Size(640, 480));
  EXPECT_TRUE(cam.pose.matrix().isIdentity());
}

TEST(Calib, LoadCameraNamesTheFileOfEveryProblem) {
  TempDir t;
  auto fails = [&](const std::string& file, const std::string& part) {
    Harness l("Calibration/LoadCamera");
    l.set("path", file);
    EXPECT_FALSE(l.run());
    EXPECT_TRUE(contains(l.error(), file)) << l.error();
    EXPECT_TRUE(contains(l.error(), part)) << l.error();
  };
  fails(t.file("none.yml"), "does not exist");
  fails(t.write("broken.yml", "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   data: [ 1, 2\n"), "malformed");
  fails(t.write("nokey.yml", "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"), "'camera_matrix' is missing");
  fails(t.write("nodist.yml",
                "%YAML:1.0\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
                "   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"),
        "'distortion_coefficients' is missing");
  // Found by the fuzzer: a std::length_error out of OpenCV's YAML parser, a null pointer in its
  // XML parser, a 16 GiB matrix asked for by a 1 KB file, a YAML parser that never returns.
  for (const char* name : {"length-error.yml", "xml-nul-segv.xml", "huge-matrix.yml", "dashes-hang.yml", "dashes-hang-2.yml", "dashes-hang-3.yml", "dashes-hang-4.yml",
                           "header-hang.yml"}) {
    std::ifstream in(sourceDir() + "/tests/fuzz/regressions/fuzz_camera/" + name, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_FALSE(bytes.empty()) << name;
    const std::string ext = std::filesystem::path(name).extension().string();
    fails(t.write(std::string("found") + ext, bytes), "camera file");
  }
  Harness s("Calibration/SaveCamera");
  s.set("path", t.file("new/folder/cam.yml")).input("camera", leftCamera());
  EXPECT_TRUE(s.run()) << "missing folders are created: " << s.error();
  // A folder that cannot be made (a file is in the way): the message names the file.
  const std::string blocked = t.write("plain-file", "x") + "/folder/cam.yml";
  s.set("path", blocked);
  EXPECT_FALSE(s.run());
  EXPECT_TRUE(contains(s.error(), blocked)) << s.error();
}

// ---- poses ----------------------------------------------------------------------------------------

TEST(Calib, BoardPoseRecoversAKnownPoseAndEqualsSolvePnP) {
  CameraModel cam = leftCamera();
  const auto board = board96();
  // Ground truth: the board projected from a known pose.
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.2, -0.3, 0.1), tvec = (cv::Mat_<double>(3, 1) << -90, -60, 500);
  Points2D proj;
  cv::projectPoints(board, rvec, tvec, matOf(cam.K), cam.distortion, proj);
  Harness h("Calibration/BoardPose");
  h.input("corners", proj).input("camera", cam);
  ASSERT_TRUE(h.run()) << h.error();
  const Pose& p = h.out<Pose>("pose");
  EXPECT_NEAR(p.translation()(0), -90, 1e-3);
  EXPECT_NEAR(p.translation()(1), -60, 1e-3);
  EXPECT_NEAR(p.translation()(2), 500, 1e-3);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.linear()(r, c), R.at<double>(r, c), 1e-5);
  EXPECT_LT(h.number("error"), 1e-3);

  // Real corners: the same as solvePnP, with a sub-pixel error.
  const Points2D& real = referenceViews("left")[0];
  cv::Mat rv, tv;
  ASSERT_TRUE(cv::solvePnP(board, real, matOf(cam.K), cam.distortion, rv, tv));
  Harness r("Calibration/BoardPose");
  r.input("corners", real).input("camera", cam);
  ASSERT_TRUE(r.run()) << r.error();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.out<Pose>("pose").translation()(i), tv.at<double>(i), 1e-6);
  EXPECT_LT(r.number("error"), 1.0);
  EXPECT_GT(r.number("error"), 0.0);

  Harness e("Calibration/BoardPose");
  e.input("corners", Points2D{}).input("camera", cam);
  EXPECT_FALSE(e.run());
  EXPECT_TRUE(contains(e.error(), "input 'corners' is empty")) << e.error();
  Harness w("Calibration/BoardPose");
  w.input("corners", Points2D(real.begin(), real.begin() + 10)).input("camera", cam);
  EXPECT_FALSE(w.run());
  EXPECT_TRUE(contains(w.error(), "has 10 points but the board has 54")) << w.error();
}

TEST(Calib, HandEyeRecoversAKnownCameraToGripperTransform) {
  cv::RNG rng(42);
  Pose X = randomPose(rng, 0.5, 80);           // camera-to-gripper, the unknown
  Pose target = randomPose(rng, 0.3, 600);     // target-to-base, fixed in the cell
  const int n = 10;
  for (const std::string method : {"tsai", "park", "horaud", "andreff", "daniilidis"}) {
    for (double noise : {0.0, 0.2}) {
      cv::RNG nrng(7);
      Harness h("Calibration/HandEye");
      h.set("views", std::int64_t{n}).set("method", method);
      std::vector<cv::Mat> Rg, tg, Rt, tt;
      for (int i = 0; i < n; ++i) {
        Pose g = randomPose(rng, 0.8, 300);  // gripper-to-base
        Pose t = (g * X).inverse() * target;  // target-to-camera
        if (noise > 0) t = t * randomPose(nrng, noise * CV_PI / 180, noise);
        h.input("gripper" + std::to_string(i), g).input("target" + std::to_string(i), t);
        cv::Mat R(3, 3, CV_64F), tv(3, 1, CV_64F), R2(3, 3, CV_64F), t2(3, 1, CV_64F);
        for (int r = 0; r < 3; ++r) {
          tv.at<double>(r) = g.translation()(r);
          t2.at<double>(r) = t.translation()(r);
          for (int c = 0; c < 3; ++c) {
            R.at<double>(r, c) = g.linear()(r, c);
            R2.at<double>(r, c) = t.linear()(r, c);
          }
        }
        Rg.push_back(R);
        tg.push_back(tv);
        Rt.push_back(R2);
        tt.push_back(t2);
      }
      ASSERT_TRUE(h.run()) << h.error();
      const Pose& got = h.out<Pose>("camera-to-gripper");
      // Noise-free stations give X to rounding; with 0.2 deg / 0.2 mm of noise on every target pose,
      // within 0.5 deg and 5 mm (the linear Andreff solver is the least accurate).
      const double rotTol = noise > 0 ? 0.5 : 1e-6, posTol = noise > 0 ? 5.0 : 1e-4;
      std::cout << "hand-eye " << method << ", noise " << noise << ": rotation error " << rotationErrorDeg(got, X)
                << " deg, position error " << (got.translation() - X.translation()).norm() << " mm\n";
      EXPECT_LT(rotationErrorDeg(got, X), rotTol) << method << " noise " << noise;
      EXPECT_LT((got.translation() - X.translation()).norm(), posTol) << method << " noise " << noise;
      EXPECT_LT((h.out<Pose>("target-to-base").translation() - target.translation()).norm(), 2 * posTol + 1e-6) << method;
      EXPECT_LT(h.number("spread"), noise > 0 ? 5.0 : 1e-4) << method;
      // The same as calling OpenCV directly.
      static const std::map<std::string, cv::HandEyeCalibrationMethod> m{
          {"tsai", cv::CALIB_HAND_EYE_TSAI}, {"park", cv::CALIB_HAND_EYE_PARK}, {"horaud", cv::CALIB_HAND_EYE_HORAUD},
          {"andreff", cv::CALIB_HAND_EYE_ANDREFF}, {"daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
      cv::Mat Rx, tx;
      cv::calibrateHandEye(Rg, tg, Rt, tt, Rx, tx, m.at(method));
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(got.translation()(r), tx.at<double>(r), 1e-9) << method;
    }
  }
  Harness few("Calibration/HandEye");
  few.set("views", std::int64_t{2}).input("gripper0", X).input("gripper1", X).input("target0", X).input("target1", X);
  EXPECT_FALSE(few.run());
  EXPECT_TRUE(contains(few.error(), "needs at least 3 stations")) << few.error();
}

TEST(Calib, CalibrateCameraRecoversAKnownCameraFromCircleGrids) {
  // Ground truth: a known camera sees a grid from 6 poses; the block gets the exact projections.
  const cv::Matx33d K(800, 0, 330, 0, 790, 250, 0, 0, 1);
  const cv::Mat D = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0.001, -0.0005, 0.0);
  for (const std::string pattern : {"symmetric-circles", "asymmetric-circles"}) {
    const bool asym = pattern == "asymmetric-circles";
    const int cols = asym ? 4 : 7, rows = asym ? 11 : 5;
    const double step = 20;
    std::vector<cv::Point3f> board;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) board.emplace_back(float((asym ? 2 * j + i % 2 : j) * step), float(i * step), 0.f);
    Harness h("Calibration/CalibrateCamera");
    h.set("views", std::int64_t{6}).set("pattern", pattern).set("columns", std::int64_t{cols}).set("rows", std::int64_t{rows});
    h.set("square-size", step).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
    h.set("fix-k3", true);
    std::vector<Points2D> views;
    for (int v = 0; v < 6; ++v) {
      cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.3 * std::sin(v), 0.3 * std::cos(v), 0.1 * v - 0.25);
      cv::Mat tvec = (cv::Mat_<double>(3, 1) << -60 + 5 * v, -100, 500 + 20 * v);
      Points2D p;
      cv::projectPoints(board, rvec, tvec, cv::Mat(K), D, p);
      h.input("corners" + std::to_string(v), p);
      views.push_back(p);
    }
    ASSERT_TRUE(h.run()) << pattern << ": " << h.error();
    const auto& cam = h.out<CameraModel>("camera");
    EXPECT_LT(h.number("rms"), 1e-3) << pattern;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(cam.K(r, c), K(r, c), 1e-2) << pattern;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(cam.distortion.at<double>(k), D.at<double>(k), 1e-4) << pattern;
    // The same points taken for a chessboard of the same size lie in the wrong places: a poor fit.
    if (asym) {
      Harness wrong("Calibration/CalibrateCamera");
      wrong.set("views", std::int64_t{6}).set("columns", std::int64_t{cols}).set("rows", std::int64_t{rows});
      wrong.set("square-size", step).set("image-width", std::int64_t{640}).set("image-height", std::int64_t{480});
      for (int v = 0; v < 6; ++v) wrong.input("corners" + std::to_string(v), views[static_cast<std::size_t>(v)]);
      ASSERT_TRUE(wrong.run()) << wrong.error();
      EXPECT_GT(wrong.number("rms"), 1.0);
    }
  }
}

TEST(Calib, StereoCalibrateSkipsPairsWithoutABoard) {
  auto L = referenceViews("left");
  auto R = referenceViews("right");
  L[3].clear();
  R[7].clear();
  EventLog log;
  RunOptions o;
  o.log = &log;
  Harness h("Calibration/StereoCalibrate", o);
  h.set("views", std::int64_t(L.size()));
  feedViews(h, L, "left");
  feedViews(h, R, "right");
  h.input("image", grayView("left01.jpg"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("views-used"), double(L.size() - 2));
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "pair 3: no board in the left view: skipped"));
  EXPECT_TRUE(hasEvent(log, LogLevel::Warning, "pair 7: no board in the right view: skipped"));
  // The same as OpenCV on the 11 complete pairs.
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
  double rms = cv::stereoCalibrate(obj, a, b, K1, D1, K2, D2, size, Rm, T, E, F, kSampleFlags,
                                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  EXPECT_NEAR(h.number("rms"), rms, 1e-9);
  EXPECT_LT(relDiff(h.out<cv::Mat>("T"), T), 1e-8);

  Harness few("Calibration/StereoCalibrate");
  few.set("views", std::int64_t{3});
  few.input("left0", L[0]).input("left1", L[1]).input("left2", Points2D{});
  few.input("right0", R[0]).input("right1", Points2D{}).input("right2", R[2]);
  few.input("image", grayView("left01.jpg"));
  EXPECT_FALSE(few.run());
  EXPECT_TRUE(contains(few.error(), "only 1 of 3 pairs had a board in both views (pairs 0)")) << few.error();
}
