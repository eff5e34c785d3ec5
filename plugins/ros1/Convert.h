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

#include <ros/serialization.h>

#include "Message.h"

namespace inet::ros1 {

/// An image that travels as sensor_msgs/Image (the same type name, checksum and definition on
/// the wire) but is a cv::Mat in memory: published without copying the pixels into a message
/// (they are written straight into roscpp's buffer), read from the wire straight into a
/// cv::Mat, and between publisher and subscriber of one process handed over as it is (roscpp
/// passes the pointer): no copy at all. An image whose encoding the direct path does not know,
/// or whose data is shorter than its size says, is kept as received in `raw` for decode() to
/// convert or refuse.
struct ImageValue {
  std_msgs::Header header;
  cv::Mat image;         ///< the pixels in the message's encoding (rgb8 not yet made BGR)
  std::string encoding;
  std::uint32_t width = 0, height = 0, step = 0;  ///< (as received)
  std::uint8_t bigendian = 0;
  std::vector<std::uint8_t> raw;  ///< when `image` is empty: the data as received
  typedef boost::shared_ptr<ImageValue> Ptr;
  typedef boost::shared_ptr<const ImageValue> ConstPtr;
};

/// While it lives, the ImageValue read on this thread goes into `image` when that has the
/// message's size and type and no one else holds it (a replay lends the frame the net has let
/// go of: no allocation per frame). nullptr lends nothing.
class ImageLoan {
 public:
  explicit ImageLoan(cv::Mat* image);
  ~ImageLoan();
  ImageLoan(const ImageLoan&) = delete;
  ImageLoan& operator=(const ImageLoan&) = delete;
};

std::uint32_t serializedLength(const ImageValue& m);
void write(ros::serialization::OStream& stream, const ImageValue& m);
void read(ros::serialization::IStream& stream, ImageValue& m);

ros::Time rosTime(std::int64_t ns);
std::int64_t nanoseconds(const ros::Time& t);

/// Calls f(static_cast<M*>(nullptr)) with M the ROS type of `kind` (images: ImageValue): one
/// place that maps kinds to types, for every writer, reader, publisher and subscriber.
template <class F>
decltype(auto) withType(Kind kind, F&& f) {
  switch (kind) {
    case Kind::Image: return f(static_cast<ImageValue*>(nullptr));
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
void encode(const Message& m, ImageValue& out);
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
/// points), checked before anything of the size it claims is allocated.
void decode(const ImageValue& in, Message& m);
void decode(const sensor_msgs::CompressedImage& in, Message& m);
void decode(const sensor_msgs::CameraInfo& in, Message& m);
void decode(const geometry_msgs::PoseStamped& in, Message& m);
void decode(const sensor_msgs::PointCloud2& in, Message& m);
void decode(const sensor_msgs::JointState& in, Message& m);
void decode(const std_msgs::Float64MultiArray& in, Message& m);
void decode(const std_msgs::Float64& in, Message& m);
void decode(const std_msgs::Int64& in, Message& m);
void decode(const std_msgs::Bool& in, Message& m);
void decode(const std_msgs::String& in, Message& m);

}  // namespace inet::ros1

namespace ros {
namespace message_traits {
template <>
struct IsMessage<inet::ros1::ImageValue> : TrueType {};
template <>
struct IsMessage<const inet::ros1::ImageValue> : TrueType {};
template <>
struct HasHeader<inet::ros1::ImageValue> : TrueType {};
template <>
struct HasHeader<const inet::ros1::ImageValue> : TrueType {};
template <>
struct MD5Sum<inet::ros1::ImageValue> {
  static const char* value() { return MD5Sum<sensor_msgs::Image>::value(); }
  static const char* value(const inet::ros1::ImageValue&) { return value(); }
};
template <>
struct DataType<inet::ros1::ImageValue> {
  static const char* value() { return DataType<sensor_msgs::Image>::value(); }
  static const char* value(const inet::ros1::ImageValue&) { return value(); }
};
template <>
struct Definition<inet::ros1::ImageValue> {
  static const char* value() { return Definition<sensor_msgs::Image>::value(); }
  static const char* value(const inet::ros1::ImageValue&) { return value(); }
};
template <>
struct Header<inet::ros1::ImageValue> {
  static std_msgs::Header* pointer(inet::ros1::ImageValue& m) { return &m.header; }
  static const std_msgs::Header* pointer(const inet::ros1::ImageValue& m) { return &m.header; }
};
}  // namespace message_traits

namespace serialization {
template <>
struct Serializer<inet::ros1::ImageValue> {
  static void write(OStream& stream, const inet::ros1::ImageValue& m) { inet::ros1::write(stream, m); }
  static void read(IStream& stream, inet::ros1::ImageValue& m) { inet::ros1::read(stream, m); }
  static std::uint32_t serializedLength(const inet::ros1::ImageValue& m) { return inet::ros1::serializedLength(m); }
};
}  // namespace serialization
}  // namespace ros
