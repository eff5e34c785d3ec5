#pragma once
// Port data types: the registry of what can flow along a link.

#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace inet {

/// Ids of the built-in data types. Plug-ins may register more.
namespace type {
inline constexpr const char* Any = "any";          ///< accepts every type; checked when the block reads it
inline constexpr const char* Image = "image";      ///< cv::Mat, 1..4 channels, any depth
inline constexpr const char* Int = "int";          ///< std::int64_t
inline constexpr const char* Double = "double";    ///< double
inline constexpr const char* Bool = "bool";        ///< bool
inline constexpr const char* String = "string";    ///< std::string
inline constexpr const char* Points2D = "points2d";  ///< std::vector<cv::Point2f>
inline constexpr const char* Matrix = "matrix";    ///< cv::Mat used as a numeric matrix
inline constexpr const char* Histogram = "histogram";  ///< inet::Histogram
inline constexpr const char* Camera = "camera";    ///< inet::CameraModel
inline constexpr const char* Pose = "pose";        ///< inet::Pose (Eigen::Isometry3d)
inline constexpr const char* PointCloud = "pointcloud";  ///< pcl::PointCloud<pcl::PointXYZRGB>
inline constexpr const char* KeyPoints = "keypoints";  ///< inet::KeyPoints (std::vector<cv::KeyPoint>)
inline constexpr const char* Matches = "matches";      ///< inet::Matches (std::vector<cv::DMatch>)
inline constexpr const char* Contours = "contours";    ///< inet::Contours (std::vector<std::vector<cv::Point>>)
inline constexpr const char* Rects = "rects";          ///< inet::Rects (std::vector<cv::Rect>)
inline constexpr const char* RotatedRects = "rotatedrects";  ///< inet::RotatedRects
inline constexpr const char* Segments = "segments";    ///< inet::Segments (std::vector<cv::Vec4f>: x1 y1 x2 y2)
inline constexpr const char* Circles = "circles";      ///< inet::Circles (std::vector<cv::Vec3f>: x y radius)
inline constexpr const char* Numbers = "numbers";      ///< inet::Numbers (std::vector<double>)
}  // namespace type

/// What the Designer and the inspector know about a data type.
struct TypeInfo {
  std::string id;           ///< stable id used in .inet files and port specs, e.g. "image"
  std::string name;         ///< display name, e.g. "Image"
  std::string color;        ///< "#rrggbb", the colour of its ports and links
  std::string description;  ///< one line for the legend and the docs
  std::vector<std::string> accepts;  ///< other type ids a port of this type accepts
};

/// Registry of data types. Thread-safe; one per process (see instance()).
///
///   TypeRegistry::instance().add({"depth", "Depth map", "#806040", "float depth", {"image"}});
///   bool ok = TypeRegistry::instance().accepts("double", "int");   // true
class TypeRegistry {
 public:
  static TypeRegistry& instance();

  /// Adds or replaces a type. Returns false if the id is empty.
  bool add(TypeInfo info);
  bool contains(std::string_view id) const;
  /// A copy of the type's info, or an info with only the id set when it is unknown.
  TypeInfo info(std::string_view id) const;
  std::vector<TypeInfo> all() const;

  /// True when a value of type `from` may flow into an input of type `to`.
  bool accepts(std::string_view to, std::string_view from) const;

  /// A pointer to a process-lifetime copy of `id`; equal ids give equal pointers. Values
  /// carry such pointers, so they stay valid after the block that made them is gone.
  static const char* intern(std::string_view id);

 private:
  TypeRegistry();
  mutable std::mutex mutex_;
  std::vector<TypeInfo> types_;
};

}  // namespace inet
