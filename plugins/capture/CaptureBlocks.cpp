#include "CaptureBlocks.h"

#include "logicnet/CameraFile.h"
#include "logicnet/DataPath.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <thread>

namespace fs = std::filesystem;

namespace inet::capture {

ParamSpec Calibration::param() {
  return ParamSpec::path("calibration", "", "Camera models (*.yml *.yaml *.xml *.json)")
      .withDoc("A camera model file (as Calibration/SaveCamera writes): output 'camera' carries it with every "
               "frame; empty = no model. Relative to the net's folder");
}

void Calibration::output(ProcessContext& ctx, int port, const std::string& baseDir, const std::string& path,
                         cv::Size frame) {
  if (path.empty()) return;
  const std::string file = resolvePath(baseDir, path);
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(file, ec);
  if (model_.empty() || file != file_ || (!ec && time != time_)) {
    CameraModel cam = readCameraModel(file);  // throws, naming the file
    size_ = cam.imageSize;
    model_ = Value::make<CameraModel>(type::Camera, std::move(cam));
    file_ = file;
    time_ = ec ? std::filesystem::file_time_type{} : time;
  }
  if (frame != size_)
    throw Error("the calibration '" + file_ + "' is for " + std::to_string(size_.width) + "x" +
                std::to_string(size_.height) + " frames, the source delivers " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height));
  ctx.setOutput(port, model_);
}

void releaseWithin2s(std::shared_ptr<void> device) {
  if (!device) return;
  auto stopped = std::make_shared<std::promise<void>>();
  std::future<void> done = stopped->get_future();
  std::thread([device = std::move(device), stopped]() mutable {
    device.reset();
    stopped->set_value();
  }).detach();
  done.wait_for(std::chrono::seconds(2));
}

// ---- IO/VideoFile -------------------------------------------------------------------------

BlockInfo VideoFile::describe() {
  return BlockInfo("IO/VideoFile",
                   "Reads a video file (AVI, MP4, MKV, ... as the system's FFmpeg reads them): one frame per "
                   "pass, stamped with its time in the file. The stream ends with the last frame unless 'loop' "
                   "is on.")
      .out(kImage, type::Image, "The current frame, 8-bit BGR")
      .out(kIndex, type::Int, "The frame number, from 0")
      .out(kFps, type::Double, "Frames per second stored in the file (0 when unknown)")
      .out(kCamera, type::Camera, "The camera model of 'calibration'; no value when it is not set")
      .param(ParamSpec::path("path", "", "Videos (*.avi *.mp4 *.mkv *.mov *.webm)")
                 .withDoc("The video file; a relative path is looked for in the net's folder, then on the data "
                          "search path (INET_DATA_PATH, the installed data, OpenCV's sample data)"))
      .param(ParamSpec::boolean("loop", false).withDoc("Start again after the last frame instead of ending the stream"))
      .param(Calibration::param())
      .flag(Source | Stream);
}

void VideoFile::paramChanged(std::string_view name) {
  if (name == "path") reset();
}

void VideoFile::reset() {
  cap_.release();
  ahead_.release();
  index_ = 0;
  opened_ = false;
}

void VideoFile::open() {
  const std::string given = param<std::string>("path");
  if (given.empty()) throw Error("parameter 'path' is empty: choose a video file");
  const std::string file = findDataFile(baseDir(), given);
  if (file.empty()) throw Error("video file " + dataNotFound(baseDir(), given));
  if (!cap_.open(file, cv::CAP_FFMPEG))
    throw Error("'" + file + "' cannot be opened as a video");
  if (!cap_.read(ahead_) || ahead_.empty()) throw Error("'" + file + "' has no frames");
  aheadNs_ = positionNs();
  index_ = 0;
  offsetNs_ = 0;
  lastNs_ = 0;
  opened_ = true;
}

std::int64_t VideoFile::positionNs() const {
  // The time of the frame just read, from the start of the file (its presentation time).
  const double ms = cap_.get(cv::CAP_PROP_POS_MSEC);
  if (std::isfinite(ms) && ms >= 0) return static_cast<std::int64_t>(std::llround(ms * 1e6));
  const double fps = cap_.get(cv::CAP_PROP_FPS);
  return fps > 0 ? static_cast<std::int64_t>(std::llround(static_cast<double>(index_) * 1e9 / fps)) : 0;
}

void VideoFile::process(ProcessContext& ctx) {
  if (!opened_) open();
  if (ahead_.empty()) {  // a run after the end of the stream: start over
    reset();
    open();
  }
  cv::Mat frame = ahead_;
  // A looped file goes on in time: its second round starts a frame after the first one ended.
  const Stamp stamp{offsetNs_ + aheadNs_, static_cast<std::uint64_t>(index_)};
  lastNs_ = stamp.ns;
  ahead_ = cv::Mat();  // the next read must not overwrite the frame handed on
  if (cap_.read(ahead_) && !ahead_.empty()) {
    aheadNs_ = positionNs();
  } else {
    ahead_ = cv::Mat();
    if (param<bool>("loop")) {
      cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (!cap_.read(ahead_)) ahead_ = cv::Mat();
      const double fps = cap_.get(cv::CAP_PROP_FPS);
      const std::int64_t period = fps > 0 ? static_cast<std::int64_t>(std::llround(1e9 / fps)) : 1;
      aheadNs_ = positionNs();
      offsetNs_ = lastNs_ + period - aheadNs_;
    }
  }
  ctx.setStamp(stamp);
  calibration_.output(ctx, kCamera, baseDir(), param<std::string>("calibration"), frame.size());
  ctx.out(kImage, frame);
  ctx.out<std::int64_t>(kIndex, index_++);
  ctx.out(kFps, cap_.get(cv::CAP_PROP_FPS));
  if (ahead_.empty()) ctx.endOfStream();
}

// ---- IO/Camera ----------------------------------------------------------------------------

BlockInfo Camera::describe() {
  return BlockInfo("IO/Camera",
                   "Grabs frames from a camera through Video4Linux2 (/dev/videoN): one frame per pass, for as "
                   "long as the net runs, stamped with the time it arrived (system clock).")
      .out(kImage, type::Image, "The current frame, 8-bit BGR")
      .out(kIndex, type::Int, "The frame number, from 0")
      .out(kCamera, type::Camera, "The camera model of 'calibration'; no value when it is not set")
      .param(ParamSpec::integer("device", 0, 0, 63).withDoc("The camera number N of /dev/videoN"))
      .param(ParamSpec::integer("width", 640, 0, 8192).withDoc("Requested frame width in pixels; 0 = the camera's default"))
      .param(ParamSpec::integer("height", 480, 0, 8192).withDoc("Requested frame height in pixels; 0 = the camera's default"))
      .param(ParamSpec::real("fps", 30, 0, 1000, 1).withDoc("Requested frames per second; 0 = the camera's default"))
      .param(Calibration::param())
      .flag(Source | Stream | Hardware);
}

void Camera::paramChanged(std::string_view name) {
  if (name != "calibration") reset();  // a new model needs no reopening
}

void Camera::reset() {
  cap_.release();
  index_ = 0;
}

void Camera::process(ProcessContext& ctx) {
  int dev = param<int>("device");
  std::string node = "/dev/video" + std::to_string(dev);
  if (!cap_.isOpened()) {
    std::error_code ec;
    if (!fs::exists(node, ec)) throw Error("no camera: " + node + " does not exist (is the camera connected?)");
    if (!cap_.open(dev, cv::CAP_V4L2)) throw Error("camera " + node + " cannot be opened (in use, or no permission?)");
    if (param<int>("width") > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, param<double>("width"));
    if (param<int>("height") > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, param<double>("height"));
    if (param<double>("fps") > 0) cap_.set(cv::CAP_PROP_FPS, param<double>("fps"));
  }
  cv::Mat frame;
  if (!cap_.read(frame) || frame.empty()) {
    cap_.release();
    throw Error("camera " + node + " delivered no frame");
  }
  ctx.setStamp(Stamp{wallClockNs(), static_cast<std::uint64_t>(index_)});
  calibration_.output(ctx, kCamera, baseDir(), param<std::string>("calibration"), frame.size());
  ctx.out(kImage, std::move(frame));
  ctx.out<std::int64_t>(kIndex, index_++);
}

// ---- IO/WriteVideo ------------------------------------------------------------------------

BlockInfo WriteVideo::describe() {
  return BlockInfo("IO/WriteVideo",
                   "Appends its input to a video file, one frame per pass; the file is complete when the run "
                   "ends (or the block is reset). All frames must have the size and type of the first. A "
                   "missing folder is created.")
      .in(kImage, type::Image, "8-bit frame, gray or BGR")
      .out(kFrames, type::Int, "Frames written so far")
      .param(ParamSpec::path("path", "out.avi", "Videos (*.avi *.mkv *.mp4)").withDoc("The file to write; relative to the net's folder"))
      .param(ParamSpec::real("fps", 25, 0.1, 1000, 1).withDoc("Frames per second stored in the file"))
      .param(ParamSpec::choice("codec", {"MJPG", "FFV1", "XVID", "mp4v"})
                 .withDoc("Video codec")
                 .withChoiceDocs({"Motion JPEG (lossy, fast, .avi)", "FFV1 (lossless, .avi or .mkv)",
                                  "MPEG-4 Part 2 (lossy, .avi)", "MPEG-4 Part 2 (lossy, .mp4)"}));
}

void WriteVideo::paramChanged(std::string_view) { reset(); }

void WriteVideo::reset() {
  writer_.release();
  type_ = -1;
  frames_ = 0;
}

void WriteVideo::process(ProcessContext& ctx) {
  const cv::Mat& img = ctx.in<cv::Mat>(kImage);
  if (img.empty()) throw Error("input 'image' is empty");
  if (img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3))
    throw Error("input 'image' must be 8-bit gray or BGR, got " + cv::typeToString(img.type()));
  if (!writer_.isOpened()) {
    std::string file = resolveOutputPath(baseDir(), param<std::string>("path"));
    std::string c = param<std::string>("codec");
    int fourcc = cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]);
    if (!writer_.open(file, cv::CAP_FFMPEG, fourcc, param<double>("fps"), img.size(), img.channels() == 3))
      throw Error("cannot write the video '" + file + "' with codec " + c + " (is the folder writable?)");
    size_ = img.size();
    type_ = img.type();
  } else if (img.size() != size_ || img.type() != type_) {
    throw Error("frame " + std::to_string(frames_) + " is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                " " + cv::typeToString(img.type()) + ", the video is " + std::to_string(size_.width) + "x" +
                std::to_string(size_.height) + " " + cv::typeToString(type_));
  }
  writer_.write(img);
  ctx.out(kFrames, ++frames_);
}

}  // namespace inet::capture
