#pragma once
// A capture device read on a thread of its own. Devices can block forever (a GStreamer
// pipeline that never starts, a camera that stops sending, a network camera that is gone), and
// OpenCV's own timeouts do not hold for every back-end: the block waits for each frame at most
// its timeout and fails with a message; a thread that stays stuck is left behind, never joined,
// so nothing the net does waits for it.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

namespace inet::capture {

class CaptureThread {
 public:
  /// Runs on the capture thread: opens the device; returns "" or why it cannot be opened.
  using Open = std::function<std::string()>;
  /// Runs on the capture thread: the next frame; false at the end of the stream. `ns` may be set
  /// to the device's own capture time (nanoseconds from the Unix epoch); left 0, the frame is
  /// stamped with the time it arrived.
  using Read = std::function<bool(cv::Mat& frame, std::int64_t& ns)>;
  /// Runs on the capture thread when it ends (releases the device).
  using Close = std::function<void()>;

  enum class Result { Frame, End, Failed, TimedOut };

  CaptureThread(Open open, Read read, Close close);
  /// Stops and joins the thread; a thread stuck in the device is detached instead (it ends, and
  /// releases the device, if the device ever returns).
  ~CaptureThread();
  CaptureThread(const CaptureThread&) = delete;
  CaptureThread& operator=(const CaptureThread&) = delete;

  /// Asks for the next frame and waits at most `timeout` (the first call also opens the device).
  /// Frame: `frame` and `ns` (when it arrived, nanoseconds of the system clock from the Unix
  /// epoch) are set. Failed: `error` says why. TimedOut: the device did not answer; the thread is
  /// stuck and this object gives no more frames.
  Result next(cv::Mat& frame, std::int64_t& ns, std::chrono::milliseconds timeout, std::string& error);
  bool stuck() const { return stuck_; }
  /// Lets the thread finish by itself (a device that failed may take long to release): the
  /// destructor then detaches it instead of waiting.
  void abandon() { stuck_ = true; }

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
  bool stuck_ = false;
};

}  // namespace inet::capture
