#pragma once
// The one place that includes ROS 1's headers: bag files written and read with rosbag's
// storage library, messages made from and turned into OpenCV, Eigen and PCL types. ROS 1's
// message headers do not compile as C++20 (std::allocator<void>::rebind), so this file and
// RosBag.cpp are C++17 and include no header of the project's. Errors are std::runtime_error
// with rosbag's reason.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace inet::bag::ros1 {

/// A message header's stamp: `stamped` false for a value that had none.
struct StampInfo {
  bool stamped = false;
  std::int64_t ns = 0;
  std::uint64_t seq = 0;
};

enum class Kind { Image, Camera, Pose, Cloud, Joints, Numbers, Float64, Int64, Bool, String };

/// One message, whichever kind (only the fields of its kind are set).
struct Message {
  std::string topic;
  std::string datatype;        ///< ROS type, e.g. sensor_msgs/Image
  std::int64_t timeNs = 0;     ///< bag time
  StampInfo stamp;             ///< header stamp (headerless kinds: not stamped)
  Kind kind = Kind::Image;
  cv::Mat image;               ///< Image (BGR for colour)
  cv::Matx33d K;               ///< Camera
  cv::Mat distortion;          ///< Camera: 1 x N CV_64F, may be empty
  cv::Size size;               ///< Camera
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  std::vector<std::string> names;  ///< Joints
  std::vector<double> numbers;     ///< Joints (positions), Numbers
  double real = 0;
  std::int64_t integer = 0;
  bool boolean = false;
  std::string text;
};

/// True for the kinds whose message has a std_msgs/Header (a stamp); the std_msgs have none.
inline bool hasHeader(Kind k) {
  return k == Kind::Image || k == Kind::Camera || k == Kind::Pose || k == Kind::Cloud || k == Kind::Joints;
}

/// The ROS type a message of `kind` is written as.
const char* datatypeOf(Kind kind);
/// The kind of a ROS type; false when it is not supported.
bool kindOf(const std::string& datatype, Kind& kind);

class Writer {
 public:
  enum class Compression { None, LZ4, BZ2 };
  Writer(const std::string& path, Compression c);
  ~Writer();
  /// Writes `m` on m.topic at m.timeNs (at least 1 ns); `frame` is the header's frame_id.
  void write(const Message& m, const std::string& frame);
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

}  // namespace inet::bag::ros1
