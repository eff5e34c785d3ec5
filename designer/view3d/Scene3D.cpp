#include "view3d/Scene3D.h"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"

namespace inet::designer {

const char* toString(ColorMode m) {
  switch (m) {
    case ColorMode::RGB: return "RGB";
    case ColorMode::Depth: return "Depth";
    case ColorMode::Height: return "Height";
    case ColorMode::Intensity: return "Intensity";
    case ColorMode::Uniform: return "Uniform";
    case ColorMode::Cluster: return "Cluster";
  }
  return "";
}

const char* toString(ColorMap m) {
  switch (m) {
    case ColorMap::Turbo: return "Turbo";
    case ColorMap::Jet: return "Jet";
    case ColorMap::Viridis: return "Viridis";
    case ColorMap::Hot: return "Hot";
    case ColorMap::Gray: return "Gray";
  }
  return "";
}

const char* toString(LayerKind k) {
  switch (k) {
    case LayerKind::None: return "none";
    case LayerKind::Cloud: return "point cloud";
    case LayerKind::Clouds: return "clusters";
    case LayerKind::Points: return "points";
    case LayerKind::Pose: return "pose";
    case LayerKind::Camera: return "camera";
    case LayerKind::Robot: return "robot";
    case LayerKind::Boxes: return "boxes";
    case LayerKind::Plane: return "plane";
  }
  return "";
}

namespace scene3d {

const std::vector<cv::Vec3b>& colorTable(ColorMap map) {
  static const std::array<std::vector<cv::Vec3b>, 5> built = [] {
    std::array<std::vector<cv::Vec3b>, 5> t;
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    const int cvMaps[5] = {cv::COLORMAP_TURBO, cv::COLORMAP_JET, cv::COLORMAP_VIRIDIS, cv::COLORMAP_HOT, -1};
    for (int m = 0; m < 5; ++m) {
      cv::Mat bgr;
      if (cvMaps[m] < 0)
        cv::cvtColor(ramp, bgr, cv::COLOR_GRAY2BGR);
      else
        cv::applyColorMap(ramp, bgr, cvMaps[m]);
      auto& v = t[static_cast<std::size_t>(m)];
      v.resize(256);
      for (int i = 0; i < 256; ++i) {
        cv::Vec3b c = bgr.at<cv::Vec3b>(0, i);
        v[static_cast<std::size_t>(i)] = cv::Vec3b(c[2], c[1], c[0]);
      }
    }
    return t;
  }();
  return built[static_cast<std::size_t>(map)];
}

cv::Vec3b clusterColor(std::size_t i) {
  // Golden-angle hues at full saturation: neighbours differ, and any number of them can be made.
  double h = std::fmod(static_cast<double>(i) * 137.50776405, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(h / 2.0, 220, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {c[2], c[1], c[0]};
}

void applyColorMap(const std::vector<float>& values, ColorMap map, std::vector<ColorVertex>& pts, std::size_t first) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi >= lo)) return;
  const auto& table = colorTable(map);
  float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
  for (std::size_t i = 0; i < values.size() && first + i < pts.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    int k = std::clamp(static_cast<int>(std::lround((values[i] - lo) * scale)), 0, 255);
    const cv::Vec3b& c = table[static_cast<std::size_t>(k)];
    ColorVertex& p = pts[first + i];
    p.r = c[0], p.g = c[1], p.b = c[2];
  }
}

namespace {
ColorVertex cv3(const Eigen::Vector3f& p, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  ColorVertex v;
  v.x = p.x(), v.y = p.y(), v.z = p.z();
  v.r = r, v.g = g, v.b = b, v.a = a;
  return v;
}
}  // namespace

void appendFrame(const Eigen::Isometry3f& pose, float length, std::vector<ColorVertex>& lines) {
  Eigen::Vector3f o = pose.translation();
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3f tip = pose * (Eigen::Vector3f::Unit(a) * length);
    std::uint8_t r = a == 0 ? 255 : 0, g = a == 1 ? 255 : 0, b = a == 2 ? 255 : 0;
    lines.push_back(cv3(o, r, g, b));
    lines.push_back(cv3(tip, r, g, b));
  }
}

void appendBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& extents, const Eigen::Matrix3f& axes,
               const cv::Vec3b& color, std::vector<ColorVertex>& lines) {
  Eigen::Vector3f h = extents * 0.5f;
  auto corner = [&](int i) {
    Eigen::Vector3f s((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
    return Eigen::Vector3f(centre + axes * s.cwiseProduct(h));
  };
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) {
        lines.push_back(cv3(corner(i), color[0], color[1], color[2]));
        lines.push_back(cv3(corner(i | bit), color[0], color[1], color[2]));
      }
}

bool frustumCorners(const cv::Matx33d& K, cv::Size size, float depth, Eigen::Vector3f out[4]) {
  double fx = K(0, 0), fy = K(1, 1), cx = K(0, 2), cy = K(1, 2), skew = K(0, 1);
  if (!(fx > 0) || !(fy > 0) || size.width <= 0 || size.height <= 0 || !(depth > 0)) return false;
  const double us[4] = {-0.5, size.width - 0.5, size.width - 0.5, -0.5};
  const double vs[4] = {-0.5, -0.5, size.height - 0.5, size.height - 0.5};
  for (int i = 0; i < 4; ++i) {
    double y = (vs[i] - cy) / fy;
    double x = (us[i] - cx - skew * y) / fx;
    out[i] = Eigen::Vector3f(static_cast<float>(x * depth), static_cast<float>(y * depth), depth);
  }
  return true;
}

}  // namespace scene3d

using namespace scene3d;

namespace {

cv::Vec3b toByte(const Eigen::Vector3f& c) {
  auto b = [](float f) { return static_cast<std::uint8_t>(std::clamp(std::lround(f * 255.0f), 0L, 255L)); };
  return {b(c.x()), b(c.y()), b(c.z())};
}

std::uint8_t alphaByte(double a) { return static_cast<std::uint8_t>(std::clamp(std::lround(a * 255.0), 0L, 255L)); }

MeshVertex mv(const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Eigen::Vector4d& c) {
  MeshVertex v;
  v.x = p.x(), v.y = p.y(), v.z = p.z();
  v.nx = n.x(), v.ny = n.y(), v.nz = n.z();
  v.r = alphaByte(c[0]), v.g = alphaByte(c[1]), v.b = alphaByte(c[2]), v.a = alphaByte(c[3]);
  return v;
}

/// Appends a triangle (world positions, world normals) to `out`.
void tri(std::vector<MeshVertex>& out, const Eigen::Isometry3f& T, const Eigen::Vector3f p[3],
         const Eigen::Vector3f n[3], const Eigen::Vector4d& c) {
  Eigen::Matrix3f R = T.linear();
  for (int i = 0; i < 3; ++i) out.push_back(mv(T * p[i], (R * n[i]).normalized(), c));
}

void appendRobotBox(std::vector<MeshVertex>& out, const Eigen::Isometry3f& T, const Eigen::Vector3f& size,
                    const Eigen::Vector4d& c) {
  Eigen::Vector3f h = size * 0.5f;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Unit(axis) * static_cast<float>(sign);
      Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3), w = Eigen::Vector3f::Unit((axis + 2) % 3);
      if (sign < 0) std::swap(u, w);
      Eigen::Vector3f ctr = n.cwiseProduct(h);
      Eigen::Vector3f hu = u.cwiseProduct(h), hw = w.cwiseProduct(h);
      Eigen::Vector3f q[4] = {ctr - hu - hw, ctr + hu - hw, ctr + hu + hw, ctr - hu + hw};
      Eigen::Vector3f ns[3] = {n, n, n};
      Eigen::Vector3f t1[3] = {q[0], q[1], q[2]}, t2[3] = {q[0], q[2], q[3]};
      tri(out, T, t1, ns, c);
      tri(out, T, t2, ns, c);
    }
}

void appendCylinder(std::vector<MeshVertex>& out, const Eigen::Isometry3f& T, float radius, float length,
                    const Eigen::Vector4d& c, int segments = 32) {
  const float h = length * 0.5f;
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(segments);
  for (int s = 0; s < segments; ++s) {
    float a0 = step * static_cast<float>(s), a1 = step * static_cast<float>(s + 1);
    Eigen::Vector3f n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    Eigen::Vector3f b0 = n0 * radius - Eigen::Vector3f(0, 0, h), b1 = n1 * radius - Eigen::Vector3f(0, 0, h);
    Eigen::Vector3f t0 = n0 * radius + Eigen::Vector3f(0, 0, h), t1 = n1 * radius + Eigen::Vector3f(0, 0, h);
    Eigen::Vector3f p1[3] = {b0, b1, t1}, m1[3] = {n0, n1, n1};
    Eigen::Vector3f p2[3] = {b0, t1, t0}, m2[3] = {n0, n1, n0};
    tri(out, T, p1, m1, c);
    tri(out, T, p2, m2, c);
    Eigen::Vector3f up(0, 0, 1), down(0, 0, -1);
    Eigen::Vector3f top[3] = {Eigen::Vector3f(0, 0, h), t0, t1}, nu[3] = {up, up, up};
    Eigen::Vector3f bot[3] = {Eigen::Vector3f(0, 0, -h), b1, b0}, nd[3] = {down, down, down};
    tri(out, T, top, nu, c);
    tri(out, T, bot, nd, c);
  }
}

void appendSphere(std::vector<MeshVertex>& out, const Eigen::Isometry3f& T, float radius, const Eigen::Vector4d& c,
                  int rings = 12, int segments = 24) {
  auto at = [&](int i, int j) {
    float th = std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(rings);
    float ph = 2.0f * std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(segments);
    return Eigen::Vector3f(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      Eigen::Vector3f a = at(i, j), b = at(i + 1, j), cc = at(i + 1, j + 1), d = at(i, j + 1);
      Eigen::Vector3f p1[3] = {a * radius, b * radius, cc * radius}, n1[3] = {a, b, cc};
      Eigen::Vector3f p2[3] = {a * radius, cc * radius, d * radius}, n2[3] = {a, cc, d};
      if (i > 0) tri(out, T, p1, n1, c);
      if (i < rings - 1) tri(out, T, p2, n2, c);
    }
}

void appendMesh(std::vector<MeshVertex>& out, const Eigen::Isometry3f& T, const RobotMesh& m, const Eigen::Vector4d& c) {
  const int nv = static_cast<int>(m.vertices.size());
  const bool vertexNormals = m.normals.size() == m.vertices.size();
  for (const Eigen::Vector3i& t : m.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv) continue;
    Eigen::Vector3f p[3] = {m.vertices[static_cast<std::size_t>(t[0])], m.vertices[static_cast<std::size_t>(t[1])],
                            m.vertices[static_cast<std::size_t>(t[2])]};
    Eigen::Vector3f face = (p[1] - p[0]).cross(p[2] - p[0]);
    if (face.squaredNorm() > 0) face.normalize();
    Eigen::Vector3f n[3] = {face, face, face};
    if (vertexNormals)
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3f vn = m.normals[static_cast<std::size_t>(t[k])];
        if (vn.squaredNorm() > 0) n[k] = vn;
      }
    tri(out, T, p, n, c);
  }
}

void buildRobot(const RobotModel& model, Geometry& g, std::string& note) {
  std::vector<Pose> poses = model.linkPoses;
  if (poses.size() != model.links.size()) {
    RobotModel copy = model;
    copy.pose({});
    poses = copy.linkPoses;
    note = "the model had no link poses: drawn with every joint at 0";
  }
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    for (const RobotVisual& v : model.links[i].visuals) {
      Eigen::Isometry3f T = (poses[i] * v.origin).cast<float>();
      Eigen::Vector3f s = v.size.cast<float>();
      switch (v.shape) {
        case RobotVisual::Shape::Box: appendRobotBox(g.triangles, T, s, v.color); break;
        case RobotVisual::Shape::Cylinder: appendCylinder(g.triangles, T, s.x(), s.z(), v.color); break;
        case RobotVisual::Shape::Sphere: appendSphere(g.triangles, T, s.x(), v.color); break;
        case RobotVisual::Shape::Mesh:
          if (v.mesh) appendMesh(g.triangles, T, *v.mesh, v.color);
          break;
      }
    }
  }
}

bool readRow(const cv::Mat& m, int r, double* out) {
  for (int c = 0; c < m.cols; ++c) {
    out[c] = m.depth() == CV_64F ? m.at<double>(r, c) : static_cast<double>(m.at<float>(r, c));
    if (!std::isfinite(out[c])) return false;
  }
  return true;
}

}  // namespace

namespace {
// The 3D views (Types.h) and the layers they make.
const std::vector<std::pair<std::string_view, LayerKind>>& layerViews() {
  static const std::vector<std::pair<std::string_view, LayerKind>> v = {
      {viewkind::Cloud, LayerKind::Cloud},   {viewkind::Clouds, LayerKind::Clouds}, {viewkind::Points3D, LayerKind::Points},
      {viewkind::Frame, LayerKind::Pose},    {viewkind::Camera, LayerKind::Camera}, {viewkind::Robot, LayerKind::Robot},
      {viewkind::Boxes, LayerKind::Boxes},   {viewkind::Plane, LayerKind::Plane}};
  return v;
}
}  // namespace

std::pair<LayerKind, Value> Scene3D::viewOf(const Value& v) {
  static const std::vector<std::string_view> kinds = [] {
    std::vector<std::string_view> k;
    for (const auto& [name, layer] : layerViews()) k.push_back(name);
    return k;
  }();
  auto [kind, shown] = firstView(v, kinds);
  for (const auto& [name, layer] : layerViews())
    if (name == kind) return {layer, shown};
  return {LayerKind::None, {}};
}

LayerKind Scene3D::kindOf(const Value& v) { return viewOf(v).first; }

bool Scene3D::isSpatial(const Value& v) {
  auto t = TypeRegistry::instance().find(v.type());
  for (int depth = 0; t && t->views.empty() && !t->like.empty() && depth < 8; ++depth) t = TypeRegistry::instance().find(t->like);
  if (!t) return false;
  for (const ValueView& w : t->views)
    for (const auto& [name, layer] : layerViews())
      if (w.kind == name) return !w.convert;
  return false;
}

bool Scene3D::canShow(const Value& v) { return kindOf(v) != LayerKind::None; }

Style Scene3D::defaultStyle(LayerKind k) {
  Style s;
  switch (k) {
    case LayerKind::Clouds: s.colorMode = ColorMode::Cluster; break;
    case LayerKind::Points:
      s.colorMode = ColorMode::Height;
      s.pointSize = 4;
      break;
    case LayerKind::Camera: s.color = {1.0f, 0.85f, 0.2f}; s.opacity = 0.9f; break;
    case LayerKind::Boxes: s.color = {1.0f, 0.6f, 0.1f}; break;
    case LayerKind::Plane: s.color = {0.3f, 0.6f, 1.0f}; s.opacity = 0.4f; break;
    default: break;
  }
  return s;
}

void Scene3D::build(Layer& l) {
  Geometry& g = l.geometry;
  g.clear();
  l.note.clear();
  const Style& st = l.style;
  const Value& v = l.shown;
  switch (l.kind) {
    case LayerKind::None: break;
    case LayerKind::Cloud:
    case LayerKind::Clouds: appendCloud(v, st, g.points); break;
    case LayerKind::Points: {
      const cv::Mat& m = v.get<cv::Mat>();
      double row[3];
      std::vector<float> z;
      cv::Vec3b c = toByte(st.color);
      for (int r = 0; r < m.rows; ++r) {
        if (!readRow(m, r, row)) continue;
        ColorVertex p;
        p.x = static_cast<float>(row[0]), p.y = static_cast<float>(row[1]), p.z = static_cast<float>(row[2]);
        p.r = c[0], p.g = c[1], p.b = c[2];
        g.points.push_back(p);
        float depth = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        z.push_back(st.colorMode == ColorMode::Depth ? depth : p.z);
      }
      if (st.colorMode == ColorMode::Height || st.colorMode == ColorMode::Depth) applyColorMap(z, st.colorMap, g.points);
      break;
    }
    case LayerKind::Pose: appendFrame(v.get<Pose>().cast<float>(), st.axisLength, g.lines); break;
    case LayerKind::Camera: {
      const CameraModel& cam = v.get<CameraModel>();
      Eigen::Isometry3f T = cam.pose.cast<float>();
      cv::Size size = cam.imageSize;
      if (size.width <= 0 || size.height <= 0) {
        // No image size: the principal point is taken as the image centre.
        size = cv::Size(static_cast<int>(std::lround(2 * cam.K(0, 2))), static_cast<int>(std::lround(2 * cam.K(1, 2))));
        l.note = "the camera has no image size: the frustum assumes the principal point is the image centre";
      }
      Eigen::Vector3f c[4];
      cv::Vec3b col = toByte(st.color);
      auto push = [&](const Eigen::Vector3f& a) {
        ColorVertex p;
        p.x = a.x(), p.y = a.y(), p.z = a.z(), p.r = col[0], p.g = col[1], p.b = col[2];
        g.lines.push_back(p);
      };
      if (!frustumCorners(cam.K, size, st.frustumDepth, c)) {
        l.note = "the camera's K or image size is not usable (fx, fy and the size must be positive): only its frame is drawn";
        appendFrame(T, st.frustumDepth * 0.5f, g.lines);
        break;
      }
      Eigen::Vector3f o = T.translation();
      for (int i = 0; i < 4; ++i) {
        push(o), push(T * c[i]);
        push(T * c[i]), push(T * c[(i + 1) % 4]);
      }
      // A small triangle above the top edge marks the image's up side.
      Eigen::Vector3f top = (c[0] + c[1]) * 0.5f, w = (c[1] - c[0]) * 0.15f;
      Eigen::Vector3f apex = top + Eigen::Vector3f(0, -w.norm(), 0);
      push(T * (top - w)), push(T * apex), push(T * apex), push(T * (top + w));
      if (st.showImage && !l.image.empty() && l.image.is<cv::Mat>() && !l.image.get<cv::Mat>().empty()) {
        const cv::Mat& img = l.image.get<cv::Mat>();
        cv::Mat m8;
        if (img.depth() == CV_8U) {
          m8 = img;
        } else {
          double lo = 0, hi = 0;
          cv::minMaxLoc(img.reshape(1), &lo, &hi);
          img.convertTo(m8, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
        }
        cv::Mat rgba;
        switch (m8.channels()) {
          case 1: cv::cvtColor(m8, rgba, cv::COLOR_GRAY2RGBA); break;
          case 3: cv::cvtColor(m8, rgba, cv::COLOR_BGR2RGBA); break;
          case 4: cv::cvtColor(m8, rgba, cv::COLOR_BGRA2RGBA); break;
          default: {
            std::vector<cv::Mat> ch;
            cv::split(m8, ch);
            cv::cvtColor(ch[0], rgba, cv::COLOR_GRAY2RGBA);
          }
        }
        cv::Mat(rgba.reshape(1, static_cast<int>(rgba.total())).col(3)).setTo(alphaByte(st.opacity));
        g.hasQuad = true;
        for (int i = 0; i < 4; ++i) g.quad.corners[i] = T * c[i];
        g.quad.rgba = rgba.isContinuous() ? rgba : rgba.clone();
      }
      break;
    }
    case LayerKind::Robot: buildRobot(v.get<RobotModel>(), g, l.note); break;
    case LayerKind::Boxes: {
      const cv::Mat& m = v.get<cv::Mat>();
      double row[15];
      cv::Vec3b col = toByte(st.color);
      int skipped = 0;
      for (int r = 0; r < m.rows; ++r) {
        if (!readRow(m, r, row)) {
          ++skipped;
          continue;
        }
        Eigen::Vector3f ctr(static_cast<float>(row[0]), static_cast<float>(row[1]), static_cast<float>(row[2]));
        Eigen::Vector3f ext(static_cast<float>(row[3]), static_cast<float>(row[4]), static_cast<float>(row[5]));
        Eigen::Matrix3f R;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) R(i, j) = static_cast<float>(row[6 + 3 * i + j]);
        appendBox(ctr, ext, R, col, g.lines);
      }
      if (skipped) l.note = std::to_string(skipped) + " box rows with NaN or infinite values are not drawn";
      break;
    }
    case LayerKind::Plane: {
      const Numbers& p = v.get<Numbers>();
      Eigen::Vector3d n(p[0], p[1], p[2]);
      double nn = n.squaredNorm();
      if (!(nn > 0) || !std::isfinite(nn) || !std::isfinite(p[3])) {
        l.note = "the plane's normal (a, b, c) is zero or not finite: nothing to draw";
        break;
      }
      Eigen::Vector3f p0 = (-p[3] * n / nn).cast<float>();
      Eigen::Vector3f nf = n.normalized().cast<float>();
      Eigen::Vector3f u = nf.unitOrthogonal(), w = nf.cross(u);
      float h = st.planeSize * 0.5f;
      Eigen::Vector3f q[4] = {p0 + (-u - w) * h, p0 + (u - w) * h, p0 + (u + w) * h, p0 + (-u + w) * h};
      Eigen::Vector4d c(st.color.x(), st.color.y(), st.color.z(), st.opacity);
      for (int k : {0, 1, 2, 0, 2, 3}) g.transparent.push_back(mv(q[k], nf, c));
      cv::Vec3b col = toByte(st.color);
      for (int i = 0; i < 4; ++i) {
        ColorVertex a, b;
        a.x = q[i].x(), a.y = q[i].y(), a.z = q[i].z();
        b.x = q[(i + 1) % 4].x(), b.y = q[(i + 1) % 4].y(), b.z = q[(i + 1) % 4].z();
        a.r = b.r = col[0], a.g = b.g = col[1], a.b = b.b = col[2];
        g.lines.push_back(a), g.lines.push_back(b);
      }
      break;
    }
  }
  auto grow = [&](float x, float y, float z) { g.bounds.extend(Eigen::Vector3f(x, y, z)); };
  if (!g.points.empty()) {
    float lo[3] = {g.points[0].x, g.points[0].y, g.points[0].z}, hi[3] = {lo[0], lo[1], lo[2]};
    for (const auto& p : g.points) {
      lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
      lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
      lo[2] = std::min(lo[2], p.z), hi[2] = std::max(hi[2], p.z);
    }
    grow(lo[0], lo[1], lo[2]);
    grow(hi[0], hi[1], hi[2]);
  }
  for (const auto& p : g.lines) grow(p.x, p.y, p.z);
  for (const auto& p : g.triangles) grow(p.x, p.y, p.z);
  for (const auto& p : g.transparent) grow(p.x, p.y, p.z);
  if (g.hasQuad)
    for (const auto& c : g.quad.corners) g.bounds.extend(c);
}

void Scene3D::rebuild(Layer& l) {
  build(l);
  l.version = nextVersion_++;
  ++revision_;
}

bool Scene3D::setValue(const std::string& key, const Value& v) {
  auto [k, shown] = viewOf(v);
  if (k == LayerKind::None || key.empty()) return false;
  auto it = layers_.find(key);
  if (it == layers_.end()) {
    Layer l;
    l.key = key;
    l.kind = k;
    l.style = defaultStyle(k);
    it = layers_.emplace(key, std::move(l)).first;
    order_.push_back(key);
  } else if (it->second.kind != k) {
    // Another kind of value under the same key: its style does not apply any more.
    it->second.kind = k;
    it->second.style = defaultStyle(k);
    it->second.image = Value();
  } else if (it->second.value.identity() == v.identity()) {
    return true;  // the same payload again (a block reused by the run): its geometry stands
  }
  it->second.value = v;
  it->second.shown = shown;
  rebuild(it->second);
  return true;
}

bool Scene3D::setImage(const std::string& key, const Value& image) {
  Layer* l = layer(key);
  if (!l || l->kind != LayerKind::Camera) return false;
  if (!image.empty() && !image.is<cv::Mat>()) return false;
  if (l->image.identity() == image.identity()) return true;  // the texture stands
  l->image = image;
  rebuild(*l);
  return true;
}

bool Scene3D::remove(const std::string& key) {
  if (!layers_.erase(key)) return false;
  order_.erase(std::remove(order_.begin(), order_.end(), key), order_.end());
  ++revision_;
  return true;
}

void Scene3D::clear() {
  layers_.clear();
  order_.clear();
  ++revision_;
}

Layer* Scene3D::layer(const std::string& key) {
  auto it = layers_.find(key);
  return it == layers_.end() ? nullptr : &it->second;
}
const Layer* Scene3D::layer(const std::string& key) const {
  auto it = layers_.find(key);
  return it == layers_.end() ? nullptr : &it->second;
}

std::vector<std::string> Scene3D::keys() const { return order_; }

void Scene3D::setVisible(const std::string& key, bool on) {
  if (Layer* l = layer(key); l && l->visible != on) {
    l->visible = on;
    ++revision_;
  }
}

void Scene3D::setStyle(const std::string& key, const Style& s) {
  if (Layer* l = layer(key)) {
    l->style = s;
    l->style.pointSize = std::clamp(s.pointSize, 1.0f, 32.0f);
    l->style.opacity = std::clamp(s.opacity, 0.0f, 1.0f);
    rebuild(*l);
  }
}

Eigen::AlignedBox3f Scene3D::bounds() const {
  Eigen::AlignedBox3f b;
  for (const auto& key : order_) {
    const Layer& l = layers_.at(key);
    if (l.visible && !l.geometry.bounds.isEmpty()) b.extend(l.geometry.bounds);
  }
  return b;
}

}  // namespace inet::designer
