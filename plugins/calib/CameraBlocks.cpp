// Camera-model blocks: undistortion, rectification remap, camera-model files.

#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "logicnet/CameraFile.h"
#include "CalibCommon.h"
#include "CalibPlugin.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Checks.h"

namespace inet::calib {
namespace {

std::string sizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

/// Throws unless the image at input `i` has the size the camera was calibrated at (when known).
void requireCameraSize(ProcessContext& ctx, int i, const CameraModel& cam) {
  const cv::Mat& img = ctx.in<cv::Mat>(i);
  if (!cam.imageSize.empty() && img.size() != cam.imageSize)
    throw Error("input '" + inputName(ctx, i) + "' is " + sizeText(img.size()) + " but the camera was calibrated at " +
                sizeText(cam.imageSize) + "; resize the image or recalibrate");
}

ParamSpec interpolationParam() {
  return ParamSpec::choice("interpolation", {"nearest", "linear", "cubic", "lanczos4"}, "linear")
      .withDoc("How pixels between source pixels are computed")
      .withChoiceDocs({"Nearest neighbour (INTER_NEAREST)", "Bilinear (INTER_LINEAR)", "Bicubic (INTER_CUBIC)",
                       "Lanczos over 8x8 pixels (INTER_LANCZOS4)"});
}
int interpolationOf(const Block& b) {
  static const int modes[] = {cv::INTER_NEAREST, cv::INTER_LINEAR, cv::INTER_CUBIC, cv::INTER_LANCZOS4};
  return modes[b.param<int>("interpolation")];
}

class Undistort : public Block {
  static constexpr In kImageIn{0, "image"}, kCameraIn{1, "camera"};
  static constexpr Out kImageOut{0, "image"}, kCameraOut{1, "camera"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/Undistort",
                     "Removes lens distortion from an image with a calibrated camera model (cv::undistort): "
                     "straight lines in the scene become straight in the image. With alpha = -1 the camera "
                     "matrix is kept; with alpha from 0 to 1 a new one is chosen "
                     "(cv::getOptimalNewCameraMatrix) that keeps only valid pixels (0) or all source pixels (1).")
        .in(kImageIn, type::Image, "The distorted image, of the size the camera was calibrated at")
        .in(kCameraIn, type::Camera, "The calibrated camera")
        .out(kImageOut, type::Image, "The undistorted image, same size and type")
        .out(kCameraOut, type::Camera, "The camera of the undistorted image: the new K, no distortion, same pose")
        .param(ParamSpec::real("alpha", -1.0, -1.0, 1.0, 0.1)
                   .withDoc("-1 keeps K; 0 to 1: free scaling, 0 = only valid pixels, 1 = every source pixel"));
  }
  void process(ProcessContext& ctx) override {
    const cv::Mat& img = requireImage(ctx, kImageIn);
    const auto& cam = ctx.in<CameraModel>(kCameraIn);
    requireCamera(cam, "camera");
    requireCameraSize(ctx, kImageIn, cam);
    const cv::Mat K(cam.K), D = distortionOf(cam);
    const double alpha = param<double>("alpha");
    cv::Mat newK = alpha < 0 ? K.clone() : cv::getOptimalNewCameraMatrix(K, D, img.size(), alpha, img.size());
    cv::Mat out;
    cv::undistort(img, out, K, D, newK);
    CameraModel nc = cam;
    nc.K = cv::Matx33d(newK);
    nc.distortion = cv::Mat();
    nc.imageSize = img.size();
    ctx.out(kImageOut, std::move(out));
    ctx.out(kCameraOut, std::move(nc));
  }
};

class RectifyImage : public Block {
  static constexpr In kImageIn{0, "image"}, kCamera{1, "camera"}, kR{2, "R"}, kP{3, "P"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/RectifyImage",
                     "Undistorts and rectifies an image (cv::initUndistortRectifyMap, then cv::remap): the "
                     "rotation R and projection P of Calibration/StereoRectify turn each view of a stereo pair "
                     "so that matching points lie on the same row. Without R the image is only undistorted; "
                     "without P the camera matrix is kept.")
        .in(kImageIn, type::Image, "The view, of the size the camera was calibrated at")
        .in(kCamera, type::Camera, "The calibrated camera of this view")
        .in(kR, type::Matrix, "Optional rectifying rotation, 3x3 (R1 or R2 of StereoRectify)", true)
        .in(kP, type::Matrix, "Optional new projection matrix, 3x3 or 3x4 (P1 or P2 of StereoRectify)", true)
        .out(kImageOut, type::Image, "The rectified image, same size and type")
        .param(interpolationParam());
  }
  void process(ProcessContext& ctx) override {
    const cv::Mat& img = requireImage(ctx, kImageIn);
    const auto& cam = ctx.in<CameraModel>(kCamera);
    requireCamera(cam, "camera");
    requireCameraSize(ctx, kImageIn, cam);
    cv::Mat R, P;
    if (ctx.has(kR)) {
      R = ctx.in<cv::Mat>(kR);
      if (R.rows != 3 || R.cols != 3 || R.channels() != 1)
        throw Error("input 'R' must be a 3x3 rotation, got " + describeMat(R));
    }
    if (ctx.has(kP)) {
      P = ctx.in<cv::Mat>(kP);
      if (P.rows != 3 || (P.cols != 3 && P.cols != 4) || P.channels() != 1)
        throw Error("input 'P' must be a 3x3 or 3x4 projection matrix, got " + describeMat(P));
      P = P.colRange(0, 3);
    } else {
      P = cv::Mat(cam.K);
    }
    cv::Mat map1, map2, out;
    cv::initUndistortRectifyMap(cv::Mat(cam.K), distortionOf(cam), R, P, img.size(), CV_16SC2, map1, map2);
    cv::remap(img, out, map1, map2, interpolationOf(*this), cv::BORDER_CONSTANT);
    ctx.out(kImageOut, std::move(out));
  }
};

class SaveCamera : public Block {
  static constexpr In kCamera{0, "camera"}, kRms{1, "rms"};
  static constexpr Out kPath{0, "path"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/SaveCamera",
                     "Writes a camera model to a file with cv::FileStorage (YAML, XML or JSON by the "
                     "extension), with the keys OpenCV's calibration sample writes: image_width, image_height, "
                     "camera_matrix, distortion_coefficients, avg_reprojection_error (when 'rms' is linked), "
                     "and camera_pose (4x4, camera-to-world). OpenCV programs and Calibration/LoadCamera read it.")
        .in(kCamera, type::Camera, "The camera model to write")
        .in(kRms, type::Double,
            "Optional: the calibration's RMS reprojection error in pixels, written as avg_reprojection_error", true)
        .out(kPath, type::String, "The file written")
        .param(ParamSpec::path("path", "camera.yml", "Camera models (*.yml *.yaml *.xml *.json)")
                   .withDoc("The file to write; a relative path is relative to the net's folder; missing folders "
                            "are created"));
  }
  void process(ProcessContext& ctx) override {
    const auto& cam = ctx.in<CameraModel>(kCamera);
    if (param<std::string>("path").empty()) throw Error("parameter 'path' is empty: choose a file to write");
    const std::string file = resolveOutputPath(baseDir(), param<std::string>("path"));
    try {
      cv::FileStorage fs(file, cv::FileStorage::WRITE);
      if (!fs.isOpened()) throw Error("cannot write camera file '" + file + "' (is the folder there and writable?)");
      fs << "image_width" << cam.imageSize.width;
      fs << "image_height" << cam.imageSize.height;
      fs << "camera_matrix" << cv::Mat(cam.K);
      fs << "distortion_coefficients" << distortionOf(cam).reshape(1, static_cast<int>(distortionOf(cam).total()));
      if (ctx.has(kRms)) fs << "avg_reprojection_error" << ctx.number(kRms);
      cv::Mat pose(4, 4, CV_64F);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) pose.at<double>(r, c) = cam.pose.matrix()(r, c);
      fs << "camera_pose" << pose;
      fs.release();
    } catch (const cv::Exception& e) {
      throw Error("cannot write camera file '" + file + "': " + e.err);
    }
    ctx.out(kPath, file);
  }
};

class LoadCamera : public Block {
  static constexpr Out kCamera{0, "camera"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/LoadCamera",
                     "Reads a camera model from a cv::FileStorage file (YAML, XML or JSON) with the keys of "
                     "OpenCV's calibration sample: camera_matrix (3x3), distortion_coefficients (4, 5, 8, 12 "
                     "or 14 values), image_width and image_height; camera_pose (4x4) when present. A missing "
                     "or malformed file, or a missing key, fails with a message naming the file.")
        .out(kCamera, type::Camera, "The camera model")
        .param(ParamSpec::path("path", "camera.yml", "Camera models (*.yml *.yaml *.xml *.json)")
                   .withDoc("The file to read; a relative path is relative to the net's folder"))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override {
    if (param<std::string>("path").empty()) throw Error("parameter 'path' is empty: choose a camera file");
    ctx.out(kCamera, readCameraModel(resolvePath(baseDir(), param<std::string>("path"))));
  }

};

}  // namespace

void registerCameraBlocks(BlockRegistry& r) {
  r.add<Undistort>();
  r.add<RectifyImage>();
  r.add<SaveCamera>();
  r.add<LoadCamera>();
}

}  // namespace inet::calib
