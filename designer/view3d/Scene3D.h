#pragma once
// The 3D viewer's model, free of OpenGL: layers keyed by a string ("world.cloud"), each with
// the Value it shows, its visibility, its style and the CPU geometry built from the Value.
// The conversion from payloads (point clouds, poses, camera models, robot models, planes,
// boxes) to points, lines and triangles lives here, so that it is testable without a GPU.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "logicnet/Value.h"

namespace inet::designer {

/// A point or line vertex: position in the world (m) and colour (RGBA, 0..255).
struct ColorVertex {
  float x = 0, y = 0, z = 0;
  std::uint8_t r = 255, g = 255, b = 255, a = 255;
};
static_assert(sizeof(ColorVertex) == 16);

/// A triangle vertex: position (m), unit normal and colour (RGBA, 0..255).
struct MeshVertex {
  float x = 0, y = 0, z = 0;
  float nx = 0, ny = 0, nz = 1;
  std::uint8_t r = 200, g = 200, b = 200, a = 255;
};
static_assert(sizeof(MeshVertex) == 28);

/// How the points of a cloud are coloured.
enum class ColorMode {
  RGB,        ///< the points' own colours
  Depth,      ///< a colour map over the distance from the origin of the cloud's frame
  Height,     ///< a colour map over z (the world's up axis)
  Intensity,  ///< a colour map over the grey value of the points' colours
  Uniform,    ///< one colour for all (Style::color)
  Cluster,    ///< a distinct colour per cluster of a "clouds" value (one cloud: Style::color)
};
const char* toString(ColorMode m);

/// The colour maps offered for Depth, Height and Intensity (OpenCV's cv::ColormapTypes).
enum class ColorMap { Turbo, Jet, Viridis, Hot, Gray };
const char* toString(ColorMap m);

/// The look of a layer. Every field applies to the kinds of value it names; the others ignore it.
struct Style {
  float pointSize = 2.0f;         ///< points: diameter in pixels, 1..32
  ColorMode colorMode = ColorMode::RGB;
  ColorMap colorMap = ColorMap::Turbo;
  Eigen::Vector3f color{0.9f, 0.9f, 0.9f};  ///< Uniform points, frusta, boxes, planes (RGB 0..1)
  float axisLength = 0.1f;        ///< poses: length of the frame's axes in m
  float frustumDepth = 0.2f;      ///< cameras: distance of the far plane from the centre in m
  float planeSize = 1.0f;         ///< planes: edge length of the square patch in m
  float opacity = 1.0f;           ///< 0..1; planes default to 0.4 and camera images to 0.9
  bool showImage = true;          ///< cameras: texture the image on the far plane when one is set
};

/// The kind of value a layer shows.
enum class LayerKind { None, Cloud, Clouds, Points, Pose, Camera, Robot, Boxes, Plane };
const char* toString(LayerKind k);

/// An image on a quad in the world (a camera's image on its far plane).
struct TexturedQuad {
  /// World corners of the image's top-left, top-right, bottom-right and bottom-left pixel corners.
  Eigen::Vector3f corners[4];
  cv::Mat rgba;  ///< 8UC4, R G B A order, row 0 at the top
};

/// The CPU geometry of a layer, in world coordinates.
struct Geometry {
  std::vector<ColorVertex> points;
  std::vector<ColorVertex> lines;       ///< pairs of vertices
  std::vector<MeshVertex> triangles;    ///< opaque, lit; triples of vertices
  std::vector<MeshVertex> transparent;  ///< drawn after the opaque ones, blended, unlit
  bool hasQuad = false;
  TexturedQuad quad;
  Eigen::AlignedBox3f bounds;  ///< empty when there is nothing to draw
  /// Empties the geometry, keeping the vectors' memory for the next build (a new result of
  /// the same size then needs no new allocation).
  void clear() {
    points.clear();
    lines.clear();
    triangles.clear();
    transparent.clear();
    hasQuad = false;
    quad = TexturedQuad();
    bounds.setEmpty();
  }
};

/// One layer: a value shown in the viewer.
struct Layer {
  std::string key;
  Value value;  ///< the value shown
  Value shown;  ///< the value as the payload of its 3D view (Types.h: viewkind::Cloud, viewkind::Frame, ...)
  Value image;  ///< cameras: the image textured on the far plane (may be empty)
  LayerKind kind = LayerKind::None;
  bool visible = true;
  Style style;
  Geometry geometry;
  std::string note;  ///< why something of the value is not drawn ("" when all is drawn)
  /// Changes whenever the geometry is rebuilt (the view re-uploads its buffers then).
  std::uint64_t version = 0;
};

/// The layers of the 3D viewer, in the order they were added.
class Scene3D {
 public:
  /// True for the values whose type has a 3D view (Types.h) that this value can be shown as:
  /// pointcloud, clouds, pose, camera, robot, a matrix of 15 columns (oriented boxes) or 3
  /// columns (points), numbers of 4 elements (a plane), and a plug-in's types that say so.
  static bool canShow(const Value& v);
  /// The kind of layer `v` makes, LayerKind::None if it cannot be shown.
  static LayerKind kindOf(const Value& v);
  /// The kind of layer `v` makes and its payload for that kind ({None, {}} when none).
  static std::pair<LayerKind, Value> viewOf(const Value& v);
  /// True when `v`'s type is 3D whatever its value: its type's first 3D view needs no
  /// conversion (a cloud, a pose, a camera, a robot; not a matrix that may have 3 columns).
  static bool isSpatial(const Value& v);

  /// Adds layer `key`, or replaces its value keeping style and visibility. False (and nothing
  /// changes) if the value cannot be shown.
  bool setValue(const std::string& key, const Value& v);
  /// Sets the image textured on camera layer `key`; false if there is no such camera layer or
  /// the value is not an image.
  bool setImage(const std::string& key, const Value& image);
  bool remove(const std::string& key);
  void clear();

  Layer* layer(const std::string& key);
  const Layer* layer(const std::string& key) const;
  std::vector<std::string> keys() const;
  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

  void setVisible(const std::string& key, bool on);
  /// Replaces the style of a layer and rebuilds its geometry.
  void setStyle(const std::string& key, const Style& s);

  /// The bounds of the visible layers (empty if nothing is visible).
  Eigen::AlignedBox3f bounds() const;
  /// Changes with every change of any layer (added, removed, rebuilt, shown or hidden).
  std::uint64_t revision() const { return revision_; }

  /// The default style for a kind of value.
  static Style defaultStyle(LayerKind k);
  /// Builds the geometry of `layer` from its value, image and style (also sets note and bounds).
  static void build(Layer& layer);

 private:
  std::map<std::string, Layer> layers_;
  std::vector<std::string> order_;
  std::uint64_t revision_ = 0;
  std::uint64_t nextVersion_ = 1;
  void rebuild(Layer& l);
};

namespace scene3d {
/// Appends the points of a viewkind::Cloud or viewkind::Clouds payload (NaN and infinite points
/// skipped), coloured as `style` says; defined in Scene3DCloud.cpp, the one file that includes PCL.
void appendCloud(const Value& v, const Style& style, std::vector<ColorVertex>& out);

/// A 256-entry RGB lookup table for `map`.
const std::vector<cv::Vec3b>& colorTable(ColorMap map);
/// Distinct colours for clusters (golden-angle hues), index i.
cv::Vec3b clusterColor(std::size_t i);
/// Colours pts[first + i] by values[i] (NaN = keep) with `map` over the values' min..max range.
void applyColorMap(const std::vector<float>& values, ColorMap map, std::vector<ColorVertex>& pts,
                   std::size_t first = 0);

/// Geometry helpers, in world coordinates.
void appendFrame(const Eigen::Isometry3f& pose, float length, std::vector<ColorVertex>& lines);
void appendBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& extents, const Eigen::Matrix3f& axes,
               const cv::Vec3b& color, std::vector<ColorVertex>& lines);
/// The far-plane corners (top-left, top-right, bottom-right, bottom-left pixel corners of the
/// image) of a camera at `depth` m, in the camera frame; false if K or the image size is unusable.
bool frustumCorners(const cv::Matx33d& K, cv::Size size, float depth, Eigen::Vector3f out[4]);
}  // namespace scene3d

}  // namespace inet::designer
