#include "logicnet/Types.h"

#include <algorithm>
#include <deque>
#include <unordered_set>

namespace inet {

TypeRegistry& TypeRegistry::instance() {
  static TypeRegistry r;
  return r;
}

TypeRegistry::TypeRegistry() {
  types_ = {
      {type::Any, "Any", "#9e9e9e", "any value; the block checks the type when it reads it", {}},
      {type::Image, "Image", "#2e7dd7", "cv::Mat image, 1 to 4 channels, any depth", {type::Matrix}},
      {type::Int, "Integer", "#43a047", "64-bit integer", {type::Bool}},
      {type::Double, "Double", "#7cb342", "double-precision number", {type::Int, type::Bool}},
      {type::Bool, "Boolean", "#c0ca33", "true or false", {}},
      {type::String, "String", "#8d6e63", "text", {}},
      {type::Points2D, "2D points", "#f4511e", "list of cv::Point2f", {}},
      {type::Matrix, "Matrix", "#8e24aa", "numeric cv::Mat", {type::Image}},
      {type::Histogram, "Histogram", "#fb8c00", "1-D histogram with range", {}},
      {type::Camera, "Camera model", "#00897b", "intrinsics, distortion, image size and pose", {}},
      {type::Pose, "Pose", "#3949ab", "rigid 3-D transform (Eigen::Isometry3d)", {}},
      {type::PointCloud, "Point cloud", "#d81b60", "pcl::PointCloud<pcl::PointXYZRGB>", {}},
      {type::KeyPoints, "Keypoints", "#ff7043", "feature keypoints (position, size, angle, response)", {}},
      {type::Matches, "Matches", "#ab47bc", "descriptor matches (query, train, distance)", {}},
      {type::Contours, "Contours", "#26a69a", "lists of integer points, one list per contour", {}},
      {type::Rects, "Rectangles", "#5c6bc0", "axis-aligned rectangles", {}},
      {type::RotatedRects, "Rotated rectangles", "#7e57c2", "rectangles with centre, size and angle", {}},
      {type::Segments, "Line segments", "#ec407a", "segments x1 y1 x2 y2", {}},
      {type::Circles, "Circles", "#29b6f6", "circles x y radius", {}},
      {type::Numbers, "Numbers", "#9ccc65", "a list of numbers", {}},
  };
}

bool TypeRegistry::add(TypeInfo info) {
  if (info.id.empty()) return false;
  std::lock_guard lock(mutex_);
  auto it = std::find_if(types_.begin(), types_.end(), [&](const TypeInfo& t) { return t.id == info.id; });
  if (it != types_.end())
    *it = std::move(info);
  else
    types_.push_back(std::move(info));
  return true;
}

bool TypeRegistry::contains(std::string_view id) const {
  std::lock_guard lock(mutex_);
  return std::any_of(types_.begin(), types_.end(), [&](const TypeInfo& t) { return t.id == id; });
}

TypeInfo TypeRegistry::info(std::string_view id) const {
  std::lock_guard lock(mutex_);
  for (const auto& t : types_)
    if (t.id == id) return t;
  TypeInfo unknown;
  unknown.id = std::string(id);
  unknown.name = std::string(id);
  unknown.color = "#616161";
  return unknown;
}

std::vector<TypeInfo> TypeRegistry::all() const {
  std::lock_guard lock(mutex_);
  return types_;
}

bool TypeRegistry::accepts(std::string_view to, std::string_view from) const {
  if (to == from || to == type::Any || from == type::Any) return true;
  std::lock_guard lock(mutex_);
  for (const auto& t : types_)
    if (t.id == to) return std::find(t.accepts.begin(), t.accepts.end(), from) != t.accepts.end();
  return false;
}

const char* TypeRegistry::intern(std::string_view id) {
  static std::mutex m;
  static std::unordered_set<std::string> pool;
  std::lock_guard lock(m);
  return pool.emplace(id).first->c_str();  // node-based: c_str() stays valid
}

}  // namespace inet
