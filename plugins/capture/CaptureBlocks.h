#pragma once
// Video files, cameras and the video writer (OpenCV's videoio): their own plug-in, so that a
// net that reads only image files never loads the video back-ends.

#include <opencv2/videoio.hpp>

#include "logicnet/Block.h"

namespace inet::capture {

/// Now by the system clock, in nanoseconds from the Unix epoch: the stamp of a live frame.
std::int64_t wallClockNs();

/// IO/VideoFile: the frames of a video file, one per pass.
class VideoFile : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kFps{2, "fps"};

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
  bool opened_ = false;
};

/// IO/Camera: frames from a camera (V4L2), one per pass.
class Camera : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  cv::VideoCapture cap_;
  std::int64_t index_ = 0;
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
