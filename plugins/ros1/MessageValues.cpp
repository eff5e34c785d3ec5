#include "MessageValues.h"

#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Pose.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"

namespace inet::ros1 {

bool toMessage(const Value& v, Message& m, bool compressed) {
  const std::string t = v.type() ? v.type() : "";
  const Stamp& s = v.stamp();
  m.stamp = StampInfo{s.valid(), s.valid() ? s.ns : 0, s.seq};
  if (v.is<cv::Mat>() && TypeRegistry::instance().accepts(type::Image, t)) {
    m.kind = compressed ? Kind::Compressed : Kind::Image;
    m.image = v.get<cv::Mat>();
    return m.image.dims <= 2;
  }
  if (v.is<CameraModel>()) {
    const CameraModel& c = v.get<CameraModel>();
    m.kind = Kind::Camera;
    m.K = c.K;
    m.distortion = c.distortion;
    m.size = c.imageSize;
    return true;
  }
  if (v.is<Pose>()) return m.kind = Kind::Pose, m.pose = v.get<Pose>(), true;
  if (v.is<PointCloud>()) return m.kind = Kind::Cloud, m.cloud = v.get<PointCloud>(), true;
  if (v.is<RobotModel>()) {
    const RobotModel& r = v.get<RobotModel>();
    m.kind = Kind::Joints;
    for (int j : r.movable) {
      m.names.push_back(r.joints[static_cast<std::size_t>(j)].name);
      m.numbers.push_back(static_cast<std::size_t>(j) < r.values.size() ? r.values[static_cast<std::size_t>(j)] : 0.0);
    }
    return true;
  }
  if (v.is<Numbers>()) return m.kind = Kind::Numbers, m.numbers = v.get<Numbers>(), true;
  if (v.is<double>()) return m.kind = Kind::Float64, m.real = v.get<double>(), true;
  if (v.is<std::int64_t>()) return m.kind = Kind::Int64, m.integer = v.get<std::int64_t>(), true;
  if (v.is<bool>()) return m.kind = Kind::Bool, m.boolean = v.get<bool>(), true;
  if (v.is<std::string>()) return m.kind = Kind::String, m.text = v.get<std::string>(), true;
  return false;
}

const char* dataTypeOf(Kind k) {
  switch (k) {
    case Kind::Image:
    case Kind::Compressed: return type::Image;
    case Kind::Camera: return type::Camera;
    case Kind::Pose: return type::Pose;
    case Kind::Cloud: return type::PointCloud;
    case Kind::Joints:
    case Kind::Numbers: return type::Numbers;
    case Kind::Float64: return type::Double;
    case Kind::Int64: return type::Int;
    case Kind::Bool: return type::Bool;
    case Kind::String: return type::String;
  }
  return type::Any;
}

Value toValue(Message&& m) {
  Value v;
  switch (m.kind) {
    case Kind::Image:
    case Kind::Compressed: v = Value::make<cv::Mat>(type::Image, std::move(m.image)); break;
    case Kind::Camera: {
      CameraModel c;
      c.K = m.K;
      c.distortion = m.distortion;
      c.imageSize = m.size;
      v = Value::make<CameraModel>(type::Camera, std::move(c));
      break;
    }
    case Kind::Pose: v = Value::make<Pose>(type::Pose, m.pose); break;
    case Kind::Cloud: v = Value::make<PointCloud>(type::PointCloud, std::move(m.cloud)); break;
    case Kind::Joints:
    case Kind::Numbers: v = Value::make<Numbers>(type::Numbers, std::move(m.numbers)); break;
    case Kind::Float64: v = Value::make<double>(type::Double, m.real); break;
    case Kind::Int64: v = Value::make<std::int64_t>(type::Int, m.integer); break;
    case Kind::Bool: v = Value::make<bool>(type::Bool, m.boolean); break;
    case Kind::String: v = Value::make<std::string>(type::String, std::move(m.text)); break;
  }
  Stamp s;
  if (!hasHeader(m.kind)) {
    s.ns = m.timeNs;
  } else {
    s.seq = m.stamp.seq;
    if (m.stamp.stamped) s.ns = m.stamp.ns;
  }
  v.setStamp(s);
  return v;
}

}  // namespace inet::ros1
