#pragma once
// ROS 1 messages in OpenCV, Eigen and PCL terms, shared by the bag plug-in (recordings) and
// the ros plug-in (live topics). This header includes no ROS header and no header of the
// project's: it compiles as C++17 (the files that include ROS, see Convert.h) and as C++20 (the
// blocks, see MessageValues.h).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace inet::ros1 {

/// A message header's stamp: `stamped` false for a value that had none.
struct StampInfo {
  bool stamped = false;
  std::int64_t ns = 0;
  std::uint64_t seq = 0;
};

/// The message types values travel as. `Compressed` is sensor_msgs/CompressedImage (JPEG or PNG,
/// the format image_transport's "compressed" transport publishes on TOPIC/compressed).
enum class Kind { Image, Compressed, Camera, Pose, Cloud, Joints, Numbers, Float64, Int64, Bool, String };

/// One message, whichever kind (only the fields of its kind are set).
struct Message {
  std::string topic;
  std::string datatype;        ///< ROS type, e.g. sensor_msgs/Image
  std::int64_t timeNs = 0;     ///< bag time, or when a live message arrived
  StampInfo stamp;             ///< header stamp (headerless kinds: not stamped)
  std::string frame;           ///< header frame_id
  Kind kind = Kind::Image;
  cv::Mat image;               ///< Image, Compressed (BGR for colour)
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
  std::string text;                ///< String; Compressed: "jpeg" or "png" (the format)
};

/// True for the kinds whose message has a std_msgs/Header (a stamp); the std_msgs have none.
inline bool hasHeader(Kind k) {
  return k == Kind::Image || k == Kind::Compressed || k == Kind::Camera || k == Kind::Pose || k == Kind::Cloud ||
         k == Kind::Joints;
}

/// The ROS type a message of `kind` is written as.
const char* datatypeOf(Kind kind);
/// The kind of a ROS type; false when it is not supported.
bool kindOf(const std::string& datatype, Kind& kind);
/// Every supported ROS type, in the order of Kind.
std::vector<std::string> supportedDatatypes();

}  // namespace inet::ros1
