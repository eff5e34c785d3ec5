#include "CaptureThread.h"

#include <exception>

namespace inet::capture {

struct CaptureThread::Shared {
  std::mutex m;
  std::condition_variable cv;
  bool requested = false, ready = false, stop = false;
  Result result = Result::Failed;
  cv::Mat frame;
  std::int64_t ns = 0;
  std::string error;
};

namespace {
std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

CaptureThread::CaptureThread(Open open, Read read, Close close) : shared_(std::make_shared<Shared>()) {
  // The thread owns a reference to the shared state and to the device functions, so a detached
  // thread that wakes up late touches nothing of the block's.
  thread_ = std::thread([s = shared_, open = std::move(open), read = std::move(read), close = std::move(close)] {
    bool opened = false;
    std::unique_lock lock(s->m);
    for (;;) {
      s->cv.wait(lock, [&] { return s->requested || s->stop; });
      if (s->stop) break;
      s->requested = false;
      lock.unlock();
      Result result = Result::Frame;
      std::string error;
      cv::Mat frame;
      std::int64_t ns = 0;
      try {
        if (!opened) {
          error = open();
          opened = error.empty();
        }
        if (!opened) {
          result = Result::Failed;
        } else if (read(frame, ns) && !frame.empty()) {
          if (ns == 0) ns = nowNs();
        } else {
          result = Result::End;
        }
      } catch (const std::exception& e) {
        result = Result::Failed;
        error = e.what();
      }
      lock.lock();
      s->result = result;
      s->error = std::move(error);
      s->frame = std::move(frame);
      s->ns = ns;
      s->ready = true;
      s->cv.notify_all();
      if (result == Result::Failed) break;
    }
    lock.unlock();
    try {
      close();
    } catch (const std::exception&) {
      // Releasing a device that failed: nothing is left to tell.
    }
  });
}

CaptureThread::~CaptureThread() {
  {
    std::lock_guard lock(shared_->m);
    shared_->stop = true;
  }
  shared_->cv.notify_all();
  if (stuck_)
    thread_.detach();
  else
    thread_.join();
}

CaptureThread::Result CaptureThread::next(cv::Mat& frame, std::int64_t& ns, std::chrono::milliseconds timeout,
                                          std::string& error) {
  if (stuck_) {
    error = "the capture thread is still waiting for the device";
    return Result::TimedOut;
  }
  std::unique_lock lock(shared_->m);
  shared_->ready = false;
  shared_->requested = true;
  shared_->cv.notify_all();
  if (!shared_->cv.wait_for(lock, timeout, [&] { return shared_->ready; })) {
    stuck_ = true;
    return Result::TimedOut;
  }
  frame = std::move(shared_->frame);
  ns = shared_->ns;
  error = shared_->error;
  return shared_->result;
}

}  // namespace inet::capture
