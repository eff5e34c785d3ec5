#pragma once
// Bag files written and read with rosbag's storage library, as messages (../ros1/Message.h).
// RosBag.cpp includes ROS 1's headers and is C++17 (see ../ros1/Convert.h); this header
// includes none. Errors are std::runtime_error with rosbag's reason.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Message.h"

namespace inet::ros1 {

class Writer {
 public:
  enum class Compression { None, LZ4, BZ2 };
  Writer(const std::string& path, Compression c);
  ~Writer();
  /// Writes `m` on m.topic at m.timeNs (at least 1 ns).
  void write(const Message& m);
  /// Closes the chunk being written after the next message (see IO/Record).
  void closeChunkAfterNext();
  /// Writes the index: the bag is complete.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

class Reader {
 public:
  explicit Reader(const std::string& path);
  ~Reader();
  /// Every topic with its ROS type, sorted by topic.
  std::vector<std::pair<std::string, std::string>> topics() const;
  /// Plays `topics` from `startNs` after the first of their messages; false when there is none.
  bool start(const std::vector<std::string>& topics, std::int64_t startNs);
  /// The bag time of the first message of the played topics (after start()).
  std::int64_t firstNs() const;
  bool atEnd() const;
  std::int64_t nextTimeNs() const;
  const std::string& nextTopic() const;
  /// The next message, read and converted; throws for an unsupported one or a broken bag. An
  /// image goes into `reuse` when it has the image's size and type and no one else holds it.
  Message next(cv::Mat* reuse = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace inet::ros1
