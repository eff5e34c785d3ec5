#pragma once
// Helpers of the remote engine tests: a collector of what a watch stream delivers, and the
// Table 4 net with its plain-OpenCV reference.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "logicnet/RemoteClient.h"

namespace inet::test {

/// Everything a watch stream delivered, with a wait for a condition on it.
struct Collector {
  std::mutex m;
  std::condition_variable cv;
  std::vector<remote::RemoteValue> values;
  std::vector<remote::RemotePass> passes;
  std::vector<Event> events;
  std::vector<std::pair<std::string, std::string>> changes;
  std::uint64_t eventsDropped = 0;
  bool ended = false;
  std::string endedWhy;
  std::function<void(const remote::RemoteValue&)> onValue;  // runs on the stream's thread

  remote::WatchHandler handler() {
    remote::WatchHandler h;
    h.value = [this](const remote::RemoteValue& v) {
      if (onValue) onValue(v);
      std::lock_guard l(m);
      values.push_back(v);
      cv.notify_all();
    };
    h.pass = [this](const remote::RemotePass& p) {
      std::lock_guard l(m);
      passes.push_back(p);
      cv.notify_all();
    };
    h.event = [this](const Event& e) {
      std::lock_guard l(m);
      events.push_back(e);
      cv.notify_all();
    };
    h.eventsDropped = [this](std::uint64_t n) {
      std::lock_guard l(m);
      eventsDropped += n;
    };
    h.netChanged = [this](const std::string& what, const std::string& text) {
      std::lock_guard l(m);
      changes.emplace_back(what, text);
      cv.notify_all();
    };
    h.ended = [this](const std::string& why) {
      std::lock_guard l(m);
      ended = true;
      endedWhy = why;
      cv.notify_all();
    };
    return h;
  }

  /// Waits until `pred` (called with the lock held) holds; false after `limit`.
  bool waitFor(const std::function<bool()>& pred, std::chrono::milliseconds limit = std::chrono::seconds(20)) {
    std::unique_lock l(m);
    return cv.wait_for(l, limit, pred);
  }
  /// The last value of `port` that satisfies `pred`, waiting for one.
  bool waitForValue(const std::string& port, const std::function<bool(const remote::RemoteValue&)>& pred,
                    remote::RemoteValue* out = nullptr, std::chrono::milliseconds limit = std::chrono::seconds(20)) {
    return waitFor(
        [&] {
          for (auto it = values.rbegin(); it != values.rend(); ++it)
            if (it->port == port && pred(*it)) {
              if (out) *out = *it;
              return true;
            }
          return false;
        },
        limit);
  }
};

inline const std::string kFruits = "/usr/share/doc/opencv-doc/examples/data/fruits.jpg";

/// nets/gray-threshold.inet done by hand: gray, then a binary threshold at `level`.
inline cv::Mat grayOfFruits() {
  cv::Mat gray;
  cv::cvtColor(cv::imread(kFruits, cv::IMREAD_COLOR), gray, cv::COLOR_BGR2GRAY);
  return gray;
}
inline cv::Mat thresholdOfFruits(double level) {
  cv::Mat out;
  cv::threshold(grayOfFruits(), out, level, 255, cv::THRESH_BINARY);
  return out;
}

inline bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

inline cv::Mat imageOf(const remote::RemoteValue& v) {
  Value img = v.view("image");
  return img.empty() ? cv::Mat() : img.get<cv::Mat>();
}

/// The kind of error Client::net() throws (Other when it throws none).
inline remote::RemoteError::Kind kindThrownByNet(remote::Client& c) {
  try {
    c.net();
  } catch (const remote::RemoteError& e) {
    return e.kind();
  }
  return remote::RemoteError::Kind::Other;
}

}  // namespace inet::test
