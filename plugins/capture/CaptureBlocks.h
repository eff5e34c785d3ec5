#pragma once
// Video files, cameras and the video writer (OpenCV's videoio): their own plug-in, so that a
// net that reads only image files never loads the video back-ends.

#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>

#include "logicnet/Block.h"
#include "logicnet/Clock.h"

namespace inet::capture {

/// Drops a device handle (its destructor stops the device), waiting at most two seconds: a
/// device blocked in the operating system (a FIFO nobody writes) or in its control timeouts (a
/// camera that is gone) is left to stop on a thread of its own, so that no net waits for it.
void releaseWithin2s(std::shared_ptr<void> device);

/// The camera model a camera source hands on with every frame (its 'calibration' parameter), so
/// that the blocks after it and the 3D view get the intrinsics with the image.
class Calibration {
 public:
  /// The 'calibration' parameter of a source's description.
  static ParamSpec param();
  /// Sets output `port` to the model in `path` (read once, and again when the file changes),
  /// after checking that it was made for frames of `frame`'s size; leaves the port without a
  /// value when `path` is empty.
  void output(ProcessContext& ctx, int port, const std::string& baseDir, const std::string& path, cv::Size frame);

 private:
  std::string file_;
  std::filesystem::file_time_type time_{};
  Value model_;
  cv::Size size_;
};

/// IO/VideoFile: the frames of a video file, one per pass.
class VideoFile : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kFps{2, "fps"}, kCamera{3, "camera"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  void open();
  std::int64_t positionNs() const;
  cv::VideoCapture cap_;
  cv::Mat ahead_;  // the next frame, read one pass early so the last pass can say so
  std::int64_t aheadNs_ = 0;   // its time in the file
  std::int64_t offsetNs_ = 0;  // added to the file's times (later rounds of a looped file)
  std::int64_t lastNs_ = 0;    // the stamp of the frame handed on last
  std::int64_t index_ = 0;
  Calibration calibration_;
  bool opened_ = false;
};

/// IO/Camera: frames from a camera (V4L2), one per pass.
class Camera : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kCamera{2, "camera"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  cv::VideoCapture cap_;
  std::int64_t index_ = 0;
  Calibration calibration_;
};

/// IO/WriteVideo: appends each pass's image to a video file.
class WriteVideo : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kFrames{0, "frames"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  cv::VideoWriter writer_;
  cv::Size size_;
  int type_ = -1;
  std::int64_t frames_ = 0;
};

}  // namespace inet::capture
