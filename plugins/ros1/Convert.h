#pragma once
// Messages to and from their ROS 1 types. Includes ROS 1's message headers, which do not
// compile as C++20 (std::allocator<void>::rebind): only C++17 files include it, and they
// include no header of the project's. Errors are std::runtime_error saying what is wrong with
// the message (the callers add the topic or the file).

#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/Int64.h>
#include <std_msgs/String.h>

#include "Message.h"

namespace inet::ros1 {

ros::Time rosTime(std::int64_t ns);
std::int64_t nanoseconds(const ros::Time& t);

/// Calls f(static_cast<M*>(nullptr)) with M the ROS type of `kind`: one place that maps kinds
/// to types, for every writer, reader, publisher and subscriber.
template <class F>
decltype(auto) withType(Kind kind, F&& f) {
  switch (kind) {
    case Kind::Image: return f(static_cast<sensor_msgs::Image*>(nullptr));
    case Kind::Compressed: return f(static_cast<sensor_msgs::CompressedImage*>(nullptr));
    case Kind::Camera: return f(static_cast<sensor_msgs::CameraInfo*>(nullptr));
    case Kind::Pose: return f(static_cast<geometry_msgs::PoseStamped*>(nullptr));
    case Kind::Cloud: return f(static_cast<sensor_msgs::PointCloud2*>(nullptr));
    case Kind::Joints: return f(static_cast<sensor_msgs::JointState*>(nullptr));
    case Kind::Numbers: return f(static_cast<std_msgs::Float64MultiArray*>(nullptr));
    case Kind::Float64: return f(static_cast<std_msgs::Float64*>(nullptr));
    case Kind::Int64: return f(static_cast<std_msgs::Int64*>(nullptr));
    case Kind::Bool: return f(static_cast<std_msgs::Bool*>(nullptr));
    case Kind::String: break;
  }
  return f(static_cast<std_msgs::String*>(nullptr));
}

/// `m` as a ROS message (its header from m.stamp and m.frame).
void encode(const Message& m, sensor_msgs::Image& out);
void encode(const Message& m, sensor_msgs::CompressedImage& out);
void encode(const Message& m, sensor_msgs::CameraInfo& out);
void encode(const Message& m, geometry_msgs::PoseStamped& out);
void encode(const Message& m, sensor_msgs::PointCloud2& out);
void encode(const Message& m, sensor_msgs::JointState& out);
void encode(const Message& m, std_msgs::Float64MultiArray& out);
void encode(const Message& m, std_msgs::Float64& out);
void encode(const Message& m, std_msgs::Int64& out);
void encode(const Message& m, std_msgs::Bool& out);
void encode(const Message& m, std_msgs::String& out);

/// A ROS message into `m` (its kind's fields, stamp and frame); throws for a message that
/// cannot be what it says (an unknown encoding, data shorter than its size, fields outside the
/// points), checked before anything of the size it claims is allocated. An image goes into
/// `reuse` when that has the image's size and type and no one else holds it.
void decode(const sensor_msgs::Image& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const sensor_msgs::CompressedImage& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const sensor_msgs::CameraInfo& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const geometry_msgs::PoseStamped& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const sensor_msgs::PointCloud2& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const sensor_msgs::JointState& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const std_msgs::Float64MultiArray& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const std_msgs::Float64& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const std_msgs::Int64& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const std_msgs::Bool& in, Message& m, cv::Mat* reuse = nullptr);
void decode(const std_msgs::String& in, Message& m, cv::Mat* reuse = nullptr);

}  // namespace inet::ros1
