#pragma once
// Port data types: the registry of what can flow along a link.

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Value.h"

namespace inet {

/// Ids of the built-in data types. The engine registers any, int, double, bool, string, numbers
/// and table; the others are the vocabularies' (LogicNetVision: image ... circles; LogicNetPointCloud:
/// pointcloud, clouds; the robot plug-in: robot), registered when their library is loaded.
/// Plug-ins may register more.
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
inline constexpr const char* Table = "table";          ///< inet::Table (named columns of numbers)
}  // namespace type

/// A table of numbers with named columns: the payload of type::Table and of viewkind::Table.
/// A row shorter than the others leaves its last cells blank.
struct Table {
  std::vector<std::string> columns;       ///< column headers; missing ones are numbered from 0
  std::vector<std::string> rowNames;      ///< row headers; missing ones are numbered from `firstRow`
  std::vector<std::vector<double>> rows;  ///< the cells, row by row
  int firstRow = 0;                       ///< the number of the first unnamed row
  std::size_t totalRows = 0;              ///< rows in the source when only the first ones are here (0: all are)
  std::size_t totalColumns = 0;           ///< the same for columns
  int plotColumn = -1;                    ///< a column worth plotting under the table (-1: none)
  std::string note;                       ///< one line shown under the table
};

/// The ways the Designer shows a value (ValueView::kind). Each names the payload its
/// conversion gives; the 2D viewer shows the first 2D kind a value has, the 3D view the
/// first 3D kind.
namespace viewkind {
// 2D viewer
inline constexpr const char* Text = "text";            ///< std::string, shown as text
inline constexpr const char* Scalar = "scalar";        ///< a value with Value::toDouble(): big, and plotted run by run
inline constexpr const char* Table = "table";          ///< inet::Table
inline constexpr const char* Plot = "plot";            ///< inet::Numbers, plotted against their index
inline constexpr const char* Histogram = "histogram";  ///< inet::Histogram (logicnet/Payloads.h), as bars
inline constexpr const char* Image = "image";          ///< cv::Mat with 1..4 channels
inline constexpr const char* Shapes = "shapes";        ///< inet::Overlay (logicnet/Payloads.h), over the nearest image upstream
// 3D view
inline constexpr const char* Cloud = "cloud";          ///< inet::PointCloud (logicnet/PointCloud.h)
inline constexpr const char* Clouds = "clouds";        ///< inet::Clouds, one colour per cloud
inline constexpr const char* Points3D = "points3d";    ///< cv::Mat N x 3, CV_32F or CV_64F: x y z per row
inline constexpr const char* Frame = "frame";          ///< inet::Pose, drawn as axes
inline constexpr const char* Camera = "camera";        ///< inet::CameraModel, drawn as a frustum
inline constexpr const char* Robot = "robot";          ///< inet::RobotModel (logicnet/RobotModel.h)
inline constexpr const char* Boxes = "boxes";          ///< cv::Mat N x 15 (ClusterBoxes' rows)
inline constexpr const char* Plane = "plane";          ///< inet::Numbers a b c d of a x + b y + c z + d = 0
}  // namespace viewkind

/// Writes a value to a file: "" on success, otherwise the reason (without the path); `warning`
/// may receive a note, such as that the format is lossy.
using ValueWriteFn = std::function<std::string(const Value& v, const std::string& path, std::string& warning)>;

/// A file format a type can be written in.
struct FileFormat {
  std::vector<std::string> extensions;  ///< lower case with the dot (".png"); "*" takes any extension
  std::string name;                     ///< "PNG image (lossless)"
  ValueWriteFn write;
};

/// One way of showing a type's values: a view kind and the conversion to that kind's payload.
struct ValueView {
  std::string kind;  ///< a viewkind:: kind
  /// The value as the kind's payload; an empty Value when this value cannot be shown so (a
  /// matrix of 4 columns as 3-D points). No function: the value is that payload already.
  std::function<Value(const Value&)> convert;
};

/// What the engine, the tools and the Designer know about a data type. The first five fields
/// are its identity on the canvas; the others are what it can do, brought by the library or
/// plug-in that defines it, so that no code outside it needs to know its payload.
struct TypeInfo {
  std::string id;           ///< stable id used in .inet files and port specs, e.g. "image"
  std::string name;         ///< display name, e.g. "Image"
  std::string color;        ///< "#rrggbb", the colour of its ports and links
  std::string description;  ///< one line for the legend and the docs
  std::vector<std::string> accepts;  ///< other type ids a port of this type accepts
  /// One line about a value: "image 640x480 CV_8UC3", "12 contours". Without one: "<id> value".
  std::function<std::string(const Value&)> describe = {};
  std::vector<FileFormat> formats = {};  ///< what inet-run --save and the Designer can write it as
  std::vector<ValueView> views = {};     ///< how the Designer shows it, the preferred first
  /// A type whose description, formats and views this one uses where it brings none of its own
  /// (a "depth" type with cv::Mat payloads: like "image").
  std::string like = {};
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
  /// Adds file formats and views to a type, after its own (a library that writes a type defined
  /// elsewhere). A type not registered yet is registered with only its id; a later add() of it
  /// keeps what was extended. Returns false if the id is empty.
  bool extend(std::string_view id, std::vector<FileFormat> formats, std::vector<ValueView> views = {});
  bool contains(std::string_view id) const;
  /// A copy of the type's info, or an info with only the id set when it is unknown.
  TypeInfo info(std::string_view id) const;
  /// The type's info, shared (cheap to call per value), or null when it is unknown.
  std::shared_ptr<const TypeInfo> find(std::string_view id) const;
  std::vector<TypeInfo> all() const;

  /// True when a value of type `from` may flow into an input of type `to`.
  bool accepts(std::string_view to, std::string_view from) const;

  /// A pointer to a process-lifetime copy of `id`; equal ids give equal pointers. Values
  /// carry such pointers, so they stay valid after the block that made them is gone.
  static const char* intern(std::string_view id);

 private:
  TypeRegistry();
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const TypeInfo>> types_;
  // What extend() added, per type id, so that an add() after it keeps it.
  std::vector<std::pair<std::string, std::pair<std::vector<FileFormat>, std::vector<ValueView>>>> extensions_;
};

/// The view kinds `v` can be shown as, the preferred first (its type's, then those of the type
/// it is like). Empty for an empty value.
std::vector<std::string> viewKinds(const Value& v);
/// `v` as the payload of view `kind`, or an empty Value when it cannot be shown so.
Value viewAs(const Value& v, std::string_view kind);
/// The first of `kinds` that `v` can be shown as (in the type's order of preference), with the
/// converted payload; {"", {}} when none.
std::pair<std::string, Value> firstView(const Value& v, const std::vector<std::string_view>& kinds);

/// The formats `type` can be written in (its own, else those of the type it is like).
std::vector<FileFormat> fileFormats(std::string_view type);
/// Writes `v` to `path` in the format its type registers for the path's extension. Returns ""
/// on success, otherwise the reason ("cannot tell an image format from '.foo': use .png, ...");
/// `warning` receives a note such as that the format is lossy.
std::string writeValue(const Value& v, const std::string& path, std::string& warning);

}  // namespace inet
