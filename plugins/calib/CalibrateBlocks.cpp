// Calibration from many views: intrinsic, stereo, rectification, board pose, hand-eye.

#include <cfloat>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "CalibCommon.h"
#include "CalibPlugin.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Checks.h"
#include "logicnet/Lists.h"
#include "logicnet/Payloads.h"

namespace inet::calib {
namespace {

std::string sizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

ParamSpec viewsParam(std::int64_t def, const std::string& what) {
  return ParamSpec::integer("views", def, 1, 500).withDoc("Number of views, 1 to 500: " + what);
}
ParamSpec viewsOrListParam(std::int64_t def, const std::string& what) {
  return ParamSpec::integer("views", def, 0, 500)
      .withDoc("Number of views given one by one, 0 to 500: " + what + "; 0 when the views come as lists");
}
ParamSpec minViewsParam() {
  return ParamSpec::integer("min-views", 3, 1, 500)
      .withDoc("Fewest views with a board for a calibration, 1 to 500; with fewer the block fails and says how many had one");
}
ParamSpec widthParam() {
  return ParamSpec::integer("image-width", 0, 0, 100000)
      .withDoc("Image width in pixels, used when no image input is linked; 0 = take it from the images");
}
ParamSpec heightParam() {
  return ParamSpec::integer("image-height", 0, 0, 100000)
      .withDoc("Image height in pixels, used when no image input is linked; 0 = take it from the images");
}

/// A view's value and its name in messages: an input ("corners3") or a list's element ("view-corners[3]").
struct Named {
  Value value;
  std::string name;
};
Named named(const ProcessContext& ctx, int i) { return {ctx.has(i) ? ctx.value(i) : Value(), inputName(ctx, i)}; }
/// The elements of list input `i` (none when it is not linked), named after it.
void appendElements(const ProcessContext& ctx, int i, std::vector<Named>& to) {
  if (!ctx.has(i)) return;
  const std::vector<Value> items = elementsOf(ctx.value(i));
  for (std::size_t k = 0; k < items.size(); ++k) to.push_back({items[k], inputName(ctx, i) + "[" + std::to_string(k) + "]"});
}

/// The image size: from the images given (which must all agree), else from the parameters.
cv::Size viewSize(const Block& b, const std::vector<Named>& images) {
  cv::Size size;
  const Named* first = nullptr;
  for (const Named& i : images) {
    if (i.value.empty()) continue;
    if (!i.value.is<cv::Mat>() || i.value.get<cv::Mat>().empty())
      throw Error("input '" + i.name + "' is not an image (" + i.value.describe() + ")");
    const cv::Mat& img = i.value.get<cv::Mat>();
    if (!first) {
      size = img.size();
      first = &i;
    } else if (img.size() != size) {
      throw Error("views of different sizes: input '" + i.name + "' is " + sizeText(img.size()) + " but '" + first->name +
                  "' is " + sizeText(size) + "; calibrate each camera resolution separately");
    }
  }
  if (first) return size;
  size = cv::Size(b.param<int>("image-width"), b.param<int>("image-height"));
  if (size.width <= 0 || size.height <= 0)
    throw Error("the image size is unknown: link an image input or set 'image-width' and 'image-height'");
  return size;
}

/// The points of a view: empty (no board), or exactly the board's count, inside the image.
const Points2D& viewPoints(const Named& view, std::size_t expected, const cv::Size& size) {
  if (!view.value.is<Points2D>())
    throw Error("input '" + view.name + "' holds no board points (" + view.value.describe() + ")");
  const auto& pts = view.value.get<Points2D>();
  if (pts.empty()) return pts;
  if (pts.size() != expected)
    throw Error("input '" + view.name + "' has " + std::to_string(pts.size()) + " points but the board has " +
                std::to_string(expected) + ": check 'columns', 'rows' and 'pattern'");
  for (const auto& p : pts)
    if (p.x < 0 || p.y < 0 || p.x > static_cast<float>(size.width) || p.y > static_cast<float>(size.height))
      throw Error("input '" + view.name + "' has a point at (" + formatParam(double(p.x)) + ", " +
                  formatParam(double(p.y)) + "), outside the " + sizeText(size) + " image: is the image size right?");
  return pts;
}

std::string listText(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s.empty() ? "none" : s;
}

CameraModel modelOf(const cv::Mat& K, const cv::Mat& D, cv::Size size) {
  CameraModel c;
  cv::Mat k64;
  K.convertTo(k64, CV_64F);
  c.K = cv::Matx33d(k64);
  D.reshape(1, 1).convertTo(c.distortion, CV_64F);
  c.imageSize = size;
  return c;
}

// ---- Calibration/CalibrateCamera ------------------------------------------------------------

class CalibrateCamera : public Block {
  static constexpr In kViewCorners{0, "view-corners"}, kViewImages{1, "view-images"};
  static constexpr InGroup kCorners{0, "corners"}, kImages{1, "image"};
  static constexpr Out kCamera{0, "camera"}, kRms{1, "rms"}, kViewErrors{2, "view-errors"}, kPoses{3, "poses"},
                       kViewsUsed{4, "views-used"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/CalibrateCamera",
                     "Computes a camera's intrinsics (focal lengths, principal point) and lens distortion from "
                     "many views of a flat calibration board (cv::calibrateCamera, Zhang's method). Give the "
                     "views' detected points as one list ('view-corners', from a Net/ForEach over the image files) "
                     "or one by one ('corners0' .. 'corners<views-1>'), or both (the list's views come after); "
                     "views with empty points (board not found) are skipped and listed in the log. Give the views' "
                     "images the same way ('view-images', 'image0' ..; only their size is used, and all must "
                     "agree), or set the image size as parameters. The RMS reprojection error in pixels says how well the model fits: below 0.5 "
                     "is a good calibration.")
        .in(kViewCorners, listTypeOf(type::Points2D),
            "Optional: the board points of many views, one element per view (empty: no board, skipped)", true)
        .in(kViewImages, listTypeOf(type::Image), "Optional: the views' images, only their size is used", true)
        .repeatedIn(kCorners, type::Points2D, "Board points found in view {} (empty: no board, the view is skipped)",
                    "views")
        .repeatedIn(kImages, type::Image, "Optional: view {}'s image, only its size is used", "views", true)
        .out(kCamera, type::Camera, "The camera model: K, distortion (k1 k2 p1 p2 k3 [k4 k5 k6]) and image size")
        .out(kRms, type::Double, "RMS reprojection error over all used views, in pixels")
        .out(kViewErrors, type::Numbers, "RMS reprojection error of each used view in pixels, in input order")
        .out(kPoses, type::Matrix,
             "One row per used view: rvec (Rodrigues, radians) then tvec (mm), board-to-camera; N x 6 CV_64F")
        .out(kViewsUsed, type::Int, "How many views had a board and went into the calibration")
        .param(viewsOrListParam(3, "inputs corners0 .. corners<views-1> and image0 .. image<views-1>"))
        .param(patternParam())
        .param(columnsParam())
        .param(rowsParam())
        .param(squareParam())
        .param(minViewsParam())
        .param(widthParam())
        .param(heightParam())
        .param(ParamSpec::boolean("fix-aspect-ratio", false)
                   .withDoc("Keep fx / fy = 1 (CALIB_FIX_ASPECT_RATIO): square pixels"))
        .param(ParamSpec::boolean("zero-tangent", false)
                   .withDoc("Assume no tangential distortion: p1 = p2 = 0 (CALIB_ZERO_TANGENT_DIST)"))
        .param(ParamSpec::boolean("fix-principal-point", false)
                   .withDoc("Keep the principal point at the image centre (CALIB_FIX_PRINCIPAL_POINT)"))
        .param(ParamSpec::boolean("fix-k3", false).withDoc("Keep k3 = 0 (CALIB_FIX_K3); wise for narrow lenses"))
        .param(ParamSpec::boolean("rational", false)
                   .withDoc("The rational model with k4 k5 k6 (CALIB_RATIONAL_MODEL): 8 coefficients, for wide lenses"))
        .param(ParamSpec::integer("iterations", 30, 1, 10000).withDoc("Most Levenberg-Marquardt iterations, 1 to 10000"))
        .param(ParamSpec::real("epsilon", DBL_EPSILON, 0.0, 1.0, 1e-6)
                   .withDoc("Stop when the parameters change by less than this (relative), 0 to 1"));
  }

  void process(ProcessContext& ctx) override {
    std::vector<Named> views, images;
    for (int i = 0; i < ctx.count(kCorners); ++i) views.push_back(named(ctx, ctx.index(kCorners[i])));
    appendElements(ctx, kViewCorners, views);
    for (int i = 0; i < ctx.count(kImages); ++i) images.push_back(named(ctx, ctx.index(kImages[i])));
    appendElements(ctx, kViewImages, images);
    const int n = static_cast<int>(views.size());
    if (n == 0) throw Error("no views: link a list to 'view-corners', or set 'views' and link corners0 ..");
    const cv::Size size = viewSize(*this, images);
    const auto board = boardPointsOf(*this);
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<Points2D> imagePoints;
    std::vector<int> used, skipped;
    for (int i = 0; i < n; ++i) {
      const Named& view = views[static_cast<std::size_t>(i)];
      const auto& pts = viewPoints(view, board.size(), size);
      if (pts.empty()) {
        skipped.push_back(i);
        ctx.log(LogLevel::Warning, "view " + std::to_string(i) + " (input '" + view.name + "') has no board: skipped");
        continue;
      }
      used.push_back(i);
      objectPoints.push_back(board);
      imagePoints.push_back(pts);
    }
    const int minViews = param<int>("min-views");
    if (static_cast<int>(used.size()) < minViews)
      throw Error("only " + std::to_string(used.size()) + " of " + std::to_string(n) +
                  " views had a board (views " + listText(used) + "); a calibration needs at least " +
                  std::to_string(minViews));
    int flags = 0;
    if (param<bool>("fix-aspect-ratio")) flags |= cv::CALIB_FIX_ASPECT_RATIO;
    if (param<bool>("zero-tangent")) flags |= cv::CALIB_ZERO_TANGENT_DIST;
    if (param<bool>("fix-principal-point")) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
    if (param<bool>("fix-k3")) flags |= cv::CALIB_FIX_K3;
    if (param<bool>("rational")) flags |= cv::CALIB_RATIONAL_MODEL;
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat stdIn, stdEx, perView;
    const double rms = cv::calibrateCamera(
        objectPoints, imagePoints, size, K, D, rvecs, tvecs, stdIn, stdEx, perView, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, param<int>("iterations"),
                         param<double>("epsilon")));
    if (!skipped.empty())
      ctx.log(LogLevel::Info, "calibrated from " + std::to_string(used.size()) + " of " + std::to_string(n) +
                                  " views (skipped: " + listText(skipped) + "), RMS " + formatParam(rms) + " px");
    cv::Mat poses(static_cast<int>(rvecs.size()), 6, CV_64F);
    for (int v = 0; v < poses.rows; ++v)
      for (int k = 0; k < 3; ++k) {
        poses.at<double>(v, k) = rvecs[static_cast<std::size_t>(v)].at<double>(k);
        poses.at<double>(v, 3 + k) = tvecs[static_cast<std::size_t>(v)].at<double>(k);
      }
    Numbers errors;
    for (int v = 0; v < static_cast<int>(perView.total()); ++v) errors.push_back(perView.at<double>(v));
    ctx.out(kCamera, modelOf(K, D, size));
    ctx.out(kRms, rms);
    ctx.out(kViewErrors, std::move(errors));
    ctx.out(kPoses, poses);
    ctx.out(kViewsUsed, static_cast<std::int64_t>(used.size()));
  }
};

// ---- Calibration/StereoCalibrate -----------------------------------------------------------

class StereoCalibrate : public Block {
  static constexpr In kImage{0, "image"}, kCameraLeftIn{1, "camera-left"}, kCameraRightIn{2, "camera-right"};
  static constexpr InGroup kLeft{0, "left"}, kRight{1, "right"};
  static constexpr Out kCameraLeftOut{0, "camera-left"}, kCameraRightOut{1, "camera-right"}, kPose{2, "pose"},
                       kR{3, "R"}, kT{4, "T"}, kE{5, "E"}, kF{6, "F"}, kRms{7, "rms"}, kViewsUsed{8, "views-used"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/StereoCalibrate",
                     "Calibrates a stereo pair from views of a board seen by both cameras at once "
                     "(cv::stereoCalibrate): the rotation R and translation T from the left camera to the "
                     "right one, the essential and fundamental matrices, and both cameras' intrinsics. Link "
                     "the left views' points to 'left0' ..., the right views' to 'right0' ...; a pair in which "
                     "either board was not found is skipped and listed in the log. With 'intrinsics' = sample, "
                     "the intrinsics start from cv::initCameraMatrix2D and are refined with the flags of "
                     "OpenCV's stereo_calib sample; with guess or fixed they come from the camera inputs.")
        .in(kImage, type::Image, "Optional: a view's image, only its size is used (both cameras have the same size)",
            true)
        .in(kCameraLeftIn, type::Camera, "The left camera's intrinsics, for 'intrinsics' = guess or fixed", true)
        .in(kCameraRightIn, type::Camera, "The right camera's intrinsics, for 'intrinsics' = guess or fixed", true)
        .repeatedIn(kLeft, type::Points2D, "Board points in the left view of pair {} (empty: the pair is skipped)",
                    "views")
        .repeatedIn(kRight, type::Points2D, "Board points in the right view of pair {} (empty: the pair is skipped)",
                    "views")
        .out(kCameraLeftOut, type::Camera,
             "The left camera; its pose is the identity (the left camera is the reference)")
        .out(kCameraRightOut, type::Camera,
             "The right camera; its pose is the right camera in the left camera's frame (mm)")
        .out(kPose, type::Pose, "[R|T]: maps a point from the left camera's frame into the right camera's (mm)")
        .out(kR, type::Matrix, "Rotation from the left to the right camera frame, 3x3 CV_64F")
        .out(kT, type::Matrix, "Translation from the left to the right camera frame in mm, 3x1 CV_64F")
        .out(kE, type::Matrix, "Essential matrix, 3x3 CV_64F")
        .out(kF, type::Matrix, "Fundamental matrix (pixels), 3x3 CV_64F")
        .out(kRms, type::Double, "RMS reprojection error over both cameras and all used pairs, in pixels")
        .out(kViewsUsed, type::Int, "How many pairs had a board in both views")
        .param(viewsParam(3, "inputs left0 .. left<views-1> and right0 .. right<views-1>"))
        .param(patternParam())
        .param(columnsParam())
        .param(rowsParam())
        .param(squareParam())
        .param(minViewsParam())
        .param(widthParam())
        .param(heightParam())
        .param(ParamSpec::choice("intrinsics", {"sample", "guess", "fixed"}, "sample")
                   .withDoc("Where the cameras' intrinsics come from")
                   .withChoiceDocs({"Start from cv::initCameraMatrix2D and refine with OpenCV's stereo_calib flags "
                                    "(same focal length, square pixels, no tangential distortion, rational model with k3 k4 k5 fixed)",
                                    "Start from the camera inputs and refine them (CALIB_USE_INTRINSIC_GUESS)",
                                    "Keep the camera inputs as they are (CALIB_FIX_INTRINSIC): only R and T are estimated"}))
        .param(ParamSpec::integer("iterations", 100, 1, 10000).withDoc("Most Levenberg-Marquardt iterations, 1 to 10000"))
        .param(ParamSpec::real("epsilon", 1e-5, 0.0, 1.0, 1e-6)
                   .withDoc("Stop when the parameters change by less than this (relative), 0 to 1"));
  }

  void process(ProcessContext& ctx) override {
    const int n = ctx.count(kLeft);
    const cv::Size size = viewSize(*this, {named(ctx, kImage)});
    const auto board = boardPointsOf(*this);
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<Points2D> left, right;
    std::vector<int> used, skipped;
    for (int i = 0; i < n; ++i) {
      const auto& l = viewPoints(named(ctx, ctx.index(kLeft[i])), board.size(), size);
      const auto& r = viewPoints(named(ctx, ctx.index(kRight[i])), board.size(), size);
      if (l.empty() || r.empty()) {
        skipped.push_back(i);
        ctx.log(LogLevel::Warning, "pair " + std::to_string(i) + ": no board in the " +
                                       (l.empty() && r.empty() ? "left and right views" : l.empty() ? "left view" : "right view") +
                                       ": skipped");
        continue;
      }
      used.push_back(i);
      objectPoints.push_back(board);
      left.push_back(l);
      right.push_back(r);
    }
    const int minViews = param<int>("min-views");
    if (static_cast<int>(used.size()) < minViews)
      throw Error("only " + std::to_string(used.size()) + " of " + std::to_string(n) +
                  " pairs had a board in both views (pairs " + listText(used) + "); a stereo calibration needs at least " +
                  std::to_string(minViews));
    cv::Mat K1, D1, K2, D2;
    int flags = 0;
    const int mode = param<int>("intrinsics");
    if (mode == 0) {
      K1 = cv::initCameraMatrix2D(objectPoints, left, size, 0);
      K2 = cv::initCameraMatrix2D(objectPoints, right, size, 0);
      flags = cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS |
              cv::CALIB_SAME_FOCAL_LENGTH | cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 | cv::CALIB_FIX_K4 |
              cv::CALIB_FIX_K5;
    } else {
      for (In c : {kCameraLeftIn, kCameraRightIn})
        if (!ctx.has(c))
          throw Error("'intrinsics' is " + std::string(mode == 1 ? "guess" : "fixed") + " but input '" +
                      inputName(ctx, c) + "' is not linked");
      const auto& l = ctx.in<CameraModel>(kCameraLeftIn);
      const auto& r = ctx.in<CameraModel>(kCameraRightIn);
      requireCamera(l, "camera-left");
      requireCamera(r, "camera-right");
      for (const auto* c : {&l, &r})
        if (!c->imageSize.empty() && c->imageSize != size)
          throw Error("input '" + std::string(c == &l ? "camera-left" : "camera-right") + "' was calibrated at " +
                      sizeText(c->imageSize) + " but the views are " + sizeText(size));
      K1 = cv::Mat(l.K).clone();
      K2 = cv::Mat(r.K).clone();
      D1 = distortionOf(l);
      D2 = distortionOf(r);
      flags = mode == 1 ? cv::CALIB_USE_INTRINSIC_GUESS : cv::CALIB_FIX_INTRINSIC;
    }
    cv::Mat R, T, E, F;
    const double rms = cv::stereoCalibrate(
        objectPoints, left, right, K1, D1, K2, D2, size, R, T, E, F, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, param<int>("iterations"),
                         param<double>("epsilon")));
    if (!skipped.empty())
      ctx.log(LogLevel::Info, "stereo calibration from " + std::to_string(used.size()) + " of " +
                                  std::to_string(n) + " pairs (skipped: " + listText(skipped) + ")");
    R.convertTo(R, CV_64F);
    T.convertTo(T, CV_64F);
    const Pose leftToRight = poseFromRt(R, T);
    CameraModel cl = modelOf(K1, D1, size), cr = modelOf(K2, D2, size);
    cr.pose = leftToRight.inverse();
    ctx.out(kCameraLeftOut, std::move(cl));
    ctx.out(kCameraRightOut, std::move(cr));
    ctx.out(kPose, leftToRight);
    ctx.out(kR, R);
    ctx.out(kT, T);
    ctx.out(kE, E);
    ctx.out(kF, F);
    ctx.out(kRms, rms);
    ctx.out(kViewsUsed, static_cast<std::int64_t>(used.size()));
  }
};

// ---- Calibration/StereoRectify -------------------------------------------------------------

class StereoRectify : public Block {
  static constexpr In kCameraLeft{0, "camera-left"}, kCameraRight{1, "camera-right"}, kPose{2, "pose"};
  static constexpr Out kR1{0, "R1"}, kR2{1, "R2"}, kP1{2, "P1"}, kP2{3, "P2"}, kQ{4, "Q"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/StereoRectify",
                     "Computes the rectification of a calibrated stereo pair (cv::stereoRectify, Bouguet's "
                     "method): rotations that make both image planes coplanar with their rows aligned, so that "
                     "a scene point appears on the same row in both rectified images, and new projection "
                     "matrices. Feed R1/P1 and R2/P2 to Calibration/RectifyImage; Q maps (x, y, disparity) to 3-D.")
        .in(kCameraLeft, type::Camera, "The left camera (intrinsics, distortion, image size)")
        .in(kCameraRight, type::Camera, "The right camera")
        .in(kPose, type::Pose, "[R|T] from the left to the right camera frame, as Calibration/StereoCalibrate gives it")
        .out(kR1, type::Matrix, "Rectifying rotation of the left camera, 3x3 CV_64F")
        .out(kR2, type::Matrix, "Rectifying rotation of the right camera, 3x3 CV_64F")
        .out(kP1, type::Matrix, "Projection matrix of the rectified left camera, 3x4 CV_64F (pixels)")
        .out(kP2, type::Matrix, "Projection matrix of the rectified right camera, 3x4 CV_64F; P2(0,3) = -f * baseline")
        .out(kQ, type::Matrix, "Disparity-to-depth matrix, 4x4 CV_64F: [x y d 1] -> homogeneous 3-D point (mm)")
        .param(ParamSpec::real("alpha", -1.0, -1.0, 1.0, 0.1)
                   .withDoc("Scaling, -1 to 1: 0 keeps only valid pixels, 1 keeps every source pixel, -1 = OpenCV's default"))
        .param(ParamSpec::boolean("zero-disparity", true)
                   .withDoc("Give both rectified views the same principal point (CALIB_ZERO_DISPARITY)"));
  }
  void process(ProcessContext& ctx) override {
    const auto& l = ctx.in<CameraModel>(kCameraLeft);
    const auto& r = ctx.in<CameraModel>(kCameraRight);
    requireCamera(l, "camera-left");
    requireCamera(r, "camera-right");
    if (l.imageSize.empty()) throw Error("input 'camera-left' has no image size");
    if (r.imageSize != l.imageSize)
      throw Error("input 'camera-right' is " + sizeText(r.imageSize) + " but 'camera-left' is " + sizeText(l.imageSize) +
                  "; both cameras of a rectified pair must have the same image size");
    const Pose& pose = ctx.in<Pose>(kPose);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(cv::Mat(l.K), distortionOf(l), cv::Mat(r.K), distortionOf(r), l.imageSize, rotationOf(pose),
                      translationOf(pose), R1, R2, P1, P2, Q, param<bool>("zero-disparity") ? cv::CALIB_ZERO_DISPARITY : 0,
                      param<double>("alpha"));
    ctx.out(kR1, R1);
    ctx.out(kR2, R2);
    ctx.out(kP1, P1);
    ctx.out(kP2, P2);
    ctx.out(kQ, Q);
  }
};

// ---- Calibration/BoardPose -----------------------------------------------------------------

class BoardPose : public Block {
  static constexpr In kCorners{0, "corners"}, kCamera{1, "camera"};
  static constexpr Out kPose{0, "pose"}, kError{1, "error"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/BoardPose",
                     "Finds where a known board is in front of a calibrated camera (cv::solvePnP): the pose "
                     "of the board in the camera's frame, from the board points found in one view, and the "
                     "RMS reprojection error that says how well it fits.")
        .in(kCorners, type::Points2D, "The board points found in the view, as a detector gives them")
        .in(kCamera, type::Camera, "The calibrated camera")
        .out(kPose, type::Pose, "Board-to-camera transform: maps board coordinates (mm) into the camera frame (mm)")
        .out(kError, type::Double, "RMS reprojection error of the board points in pixels")
        .param(patternParam())
        .param(columnsParam())
        .param(rowsParam())
        .param(squareParam())
        .param(ParamSpec::choice("method", {"iterative", "epnp", "sqpnp", "ippe"}, "iterative")
                   .withDoc("The PnP solver")
                   .withChoiceDocs({"Levenberg-Marquardt from a homography start (SOLVEPNP_ITERATIVE)",
                                    "Efficient PnP (SOLVEPNP_EPNP)", "Globally optimal SQPnP (SOLVEPNP_SQPNP)",
                                    "Planar targets: infinitesimal plane-based (SOLVEPNP_IPPE)"}));
  }
  void process(ProcessContext& ctx) override {
    const auto& pts = ctx.in<Points2D>(kCorners);
    const auto& cam = ctx.in<CameraModel>(kCamera);
    requireCamera(cam, "camera");
    const auto board = boardPointsOf(*this);
    if (pts.empty()) throw Error("input 'corners' is empty: no board was found in the view");
    if (pts.size() != board.size())
      throw Error("input 'corners' has " + std::to_string(pts.size()) + " points but the board has " +
                  std::to_string(board.size()) + ": check 'columns', 'rows' and 'pattern'");
    static const int methods[] = {cv::SOLVEPNP_ITERATIVE, cv::SOLVEPNP_EPNP, cv::SOLVEPNP_SQPNP, cv::SOLVEPNP_IPPE};
    cv::Mat rvec, tvec, D = distortionOf(cam);
    if (!cv::solvePnP(board, pts, cv::Mat(cam.K), D, rvec, tvec, false, methods[param<int>("method")]))
      throw Error("cv::solvePnP found no pose for the board");
    Points2D proj;
    cv::projectPoints(board, rvec, tvec, cv::Mat(cam.K), D, proj);
    double sum = 0;
    for (std::size_t i = 0; i < proj.size(); ++i) {
      const cv::Point2f d = proj[i] - pts[i];
      sum += d.dot(d);
    }
    ctx.out(kPose, poseFrom(rvec, tvec));
    ctx.out(kError, std::sqrt(sum / static_cast<double>(proj.size())));
  }
};

// ---- Calibration/HandEye -------------------------------------------------------------------

class HandEye : public Block {
  static constexpr InGroup kGrippers{0, "gripper"}, kTargets{1, "target"};
  static constexpr Out kCameraToGripper{0, "camera-to-gripper"}, kTargetToBase{1, "target-to-base"},
                       kSpread{2, "spread"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/HandEye",
                     "Hand-eye calibration for a camera mounted on a robot's gripper (cv::calibrateHandEye): "
                     "from N robot stations, each with the gripper's pose in the robot base frame (from the "
                     "robot controller) and the calibration target's pose in the camera frame (from "
                     "Calibration/BoardPose), it finds the fixed transform from the camera to the gripper. "
                     "Use at least 3 stations whose rotations differ about non-parallel axes.")
        .repeatedIn(kGrippers, type::Pose, "Station {}: gripper-to-base pose from the robot (mm)", "views")
        .repeatedIn(kTargets, type::Pose, "Station {}: target-to-camera pose, e.g. from Calibration/BoardPose (mm)",
                    "views")
        .out(kCameraToGripper, type::Pose, "Maps camera coordinates into the gripper frame (the sought X; mm)")
        .out(kTargetToBase, type::Pose, "Where the target stands in the robot base frame, averaged over the stations")
        .out(kSpread, type::Double,
             "RMS distance (mm) between the stations' estimates of the target's position in the base frame: small "
             "when the data agree")
        .param(viewsParam(3, "inputs gripper0 .. gripper<views-1> and target0 .. target<views-1>"))
        .param(ParamSpec::choice("method", {"tsai", "park", "horaud", "andreff", "daniilidis"}, "tsai")
                   .withDoc("The solver (cv::HandEyeCalibrationMethod)")
                   .withChoiceDocs({"Tsai-Lenz 1989", "Park-Martin 1994", "Horaud-Dornaika 1995",
                                    "Andreff et al. 1999", "Daniilidis 1999 (dual quaternions)"}));
  }

  void process(ProcessContext& ctx) override {
    const int n = ctx.count(kGrippers);
    if (n < 3) throw Error("parameter 'views' is " + std::to_string(n) + ": hand-eye calibration needs at least 3 stations");
    std::vector<cv::Mat> Rg, tg, Rt, tt;
    for (int i = 0; i < n; ++i) {
      const Pose& g = ctx.in<Pose>(kGrippers[i]);
      const Pose& t = ctx.in<Pose>(kTargets[i]);
      Rg.push_back(rotationOf(g));
      tg.push_back(translationOf(g));
      Rt.push_back(rotationOf(t));
      tt.push_back(translationOf(t));
    }
    cv::Mat R, t;
    static const cv::HandEyeCalibrationMethod methods[] = {cv::CALIB_HAND_EYE_TSAI, cv::CALIB_HAND_EYE_PARK,
                                                            cv::CALIB_HAND_EYE_HORAUD, cv::CALIB_HAND_EYE_ANDREFF,
                                                            cv::CALIB_HAND_EYE_DANIILIDIS};
    cv::calibrateHandEye(Rg, tg, Rt, tt, R, t, methods[param<int>("method")]);
    if (R.empty() || cv::countNonZero(R != R) > 0)
      throw Error("cv::calibrateHandEye found no solution: the stations' rotations are too alike");
    const Pose X = poseFromRt(R, t);
    // The target in the base frame, seen from each station: gripper * X * target.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rsum = Eigen::Matrix3d::Zero();
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < n; ++i) {
      Pose b = ctx.in<Pose>(kGrippers[i]) * X * ctx.in<Pose>(kTargets[i]);
      positions.push_back(b.translation());
      mean += b.translation();
      rsum += b.rotation();
    }
    mean /= n;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(rsum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d rot = svd.matrixU() * svd.matrixV().transpose();
    if (rot.determinant() < 0) {
      Eigen::Matrix3d u = svd.matrixU();
      u.col(2) *= -1;
      rot = u * svd.matrixV().transpose();
    }
    double spread = 0;
    for (const auto& p : positions) spread += (p - mean).squaredNorm();
    Pose target = Pose::Identity();
    target.linear() = rot;
    target.translation() = mean;
    ctx.out(kCameraToGripper, X);
    ctx.out(kTargetToBase, target);
    ctx.out(kSpread, std::sqrt(spread / n));
  }
};

}  // namespace

void registerCalibrateBlocks(BlockRegistry& r) {
  r.add<CalibrateCamera>();
  r.add<StereoCalibrate>();
  r.add<StereoRectify>();
  r.add<BoardPose>();
  r.add<HandEye>();
}

}  // namespace inet::calib
