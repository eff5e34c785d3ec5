// The one file of the 3D viewer that includes PCL: point clouds to coloured points.
#include <algorithm>
#include <cmath>

#include "logicnet/PointCloud.h"
#include "view3d/Scene3D.h"

namespace inet::designer::scene3d {

namespace {

std::uint8_t byte(float f) { return static_cast<std::uint8_t>(std::clamp(std::lround(f * 255.0f), 0L, 255L)); }

void appendOne(const PointCloud& cloud, const Style& st, const cv::Vec3b& uniform, std::vector<ColorVertex>& out,
               std::vector<float>& values) {
  out.reserve(out.size() + cloud.size());
  for (const pcl::PointXYZRGB& p : cloud.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    ColorVertex v;
    v.x = p.x, v.y = p.y, v.z = p.z;
    if (st.colorMode == ColorMode::RGB) {
      v.r = p.r, v.g = p.g, v.b = p.b;
    } else {
      v.r = uniform[0], v.g = uniform[1], v.b = uniform[2];
    }
    out.push_back(v);
    switch (st.colorMode) {
      case ColorMode::Depth: values.push_back(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z)); break;
      case ColorMode::Height: values.push_back(p.z); break;
      case ColorMode::Intensity: values.push_back(0.299f * p.r + 0.587f * p.g + 0.114f * p.b); break;
      default: break;
    }
  }
}
}  // namespace

void appendCloud(const Value& v, const Style& st, std::vector<ColorVertex>& out) {
  const std::size_t first = out.size();
  std::vector<float> values;
  cv::Vec3b uniform(byte(st.color.x()), byte(st.color.y()), byte(st.color.z()));
  if (v.is<PointCloud>()) {
    appendOne(v.get<PointCloud>(), st, uniform, out, values);
  } else if (v.is<Clouds>()) {
    const Clouds& cs = v.get<Clouds>();
    for (std::size_t i = 0; i < cs.size(); ++i)
      appendOne(cs[i], st, st.colorMode == ColorMode::Cluster ? clusterColor(i) : uniform, out, values);
  }
  if (!values.empty()) {
    applyColorMap(values, st.colorMap, out, first);
  }
}

}  // namespace inet::designer::scene3d
