#include "CloudFromBlob.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <pcl/PCLPointCloud2.h>
#include <pcl/PCLPointField.h>
#include <pcl/common/io.h>

#include "logicnet/Error.h"

namespace inet::cloud {

namespace {

using Field = pcl::PCLPointField;

template <typename T>
double load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

// One value of a field at `p`, as double.
double valueAt(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case Field::INT8: return load<std::int8_t>(p);
    case Field::UINT8: return load<std::uint8_t>(p);
    case Field::INT16: return load<std::int16_t>(p);
    case Field::UINT16: return load<std::uint16_t>(p);
    case Field::INT32: return load<std::int32_t>(p);
    case Field::UINT32: return load<std::uint32_t>(p);
    case Field::INT64: return load<std::int64_t>(p);
    case Field::UINT64: return load<std::uint64_t>(p);
    case Field::FLOAT32: return load<float>(p);
    case Field::FLOAT64: return load<double>(p);
    default: return std::nan("");
  }
}

bool isFloat(std::uint8_t type) { return type == Field::FLOAT32 || type == Field::FLOAT64; }

std::uint8_t toByte(double v) {
  if (!(v > 0)) return 0;
  if (v >= 255) return 255;
  return static_cast<std::uint8_t>(std::lround(v));
}

const Field* find(const pcl::PCLPointCloud2& blob, const char* name) {
  for (const auto& f : blob.fields)
    if (f.name == name && f.count >= 1 && pcl::getFieldSize(f.datatype) > 0) return &f;
  return nullptr;
}

class Converter {
 public:
  Converter(const pcl::PCLPointCloud2& blob, const std::string& file) : blob_(blob), file_(file) {}

  PointCloud run() {
    const Field* xyz[3] = {find(blob_, "x"), find(blob_, "y"), find(blob_, "z")};
    for (int k = 0; k < 3; ++k)
      if (!xyz[k]) throw Error(file_ + ": the file has no field " + std::string(1, static_cast<char>('x' + k)));
    const std::uint64_t n = std::uint64_t{blob_.width} * blob_.height;
    checkLayout(n);
    PointCloud cloud;
    cloud.resize(n);
    cloud.width = blob_.width;
    cloud.height = blob_.height;
    const bool floats = std::all_of(xyz, xyz + 3, [](const Field* f) { return f->datatype == Field::FLOAT32; });
    for (std::uint64_t i = 0; i < n; ++i) {
      auto& p = cloud.points[i];
      if (floats) {  // the common case, without the per-value type switch
        std::memcpy(&p.x, at(i, *xyz[0]), 4);
        std::memcpy(&p.y, at(i, *xyz[1]), 4);
        std::memcpy(&p.z, at(i, *xyz[2]), 4);
      } else {
        p.x = static_cast<float>(value(i, *xyz[0]));
        p.y = static_cast<float>(value(i, *xyz[1]));
        p.z = static_cast<float>(value(i, *xyz[2]));
      }
      p.rgba = 0xffffffffu;
    }
    colour(cloud);
    cloud.is_dense = allFinite(cloud);
    return cloud;
  }

 private:
  void checkLayout(std::uint64_t n) const {
    for (const auto& f : blob_.fields) {
      const std::uint64_t end = std::uint64_t{f.offset} + std::uint64_t{f.count} * pcl::getFieldSize(f.datatype);
      if (end > blob_.point_step)
        throw Error(file_ + ": field '" + f.name + "' does not fit in a point of " + std::to_string(blob_.point_step) +
                    " bytes");
    }
    if (blob_.data.size() < n * blob_.point_step)
      throw Error(file_ + ": the file's WIDTH x HEIGHT (" + std::to_string(blob_.width) + " x " +
                  std::to_string(blob_.height) + ") is more than the " +
                  std::to_string(blob_.point_step ? blob_.data.size() / blob_.point_step : 0) + " points it holds");
  }

  const std::uint8_t* at(std::uint64_t i, const Field& f) const {
    return blob_.data.data() + i * blob_.point_step + f.offset;
  }
  double value(std::uint64_t i, const Field& f) const { return valueAt(at(i, f), f.datatype); }

  void colour(PointCloud& cloud) const {
    const std::uint64_t n = cloud.size();
    const Field* packed = find(blob_, "rgb");
    if (!packed || pcl::getFieldSize(packed->datatype) != 4) packed = find(blob_, "rgba");
    if (packed && pcl::getFieldSize(packed->datatype) == 4) {
      for (std::uint64_t i = 0; i < n; ++i) {
        std::uint32_t v;
        std::memcpy(&v, at(i, *packed), 4);  // the colour's bits, whatever the field's type
        cloud.points[i].rgba = v | 0xff000000u;
      }
      return;
    }
    const Field* rgb[3] = {find(blob_, "red"), find(blob_, "green"), find(blob_, "blue")};
    if (rgb[0] && rgb[1] && rgb[2]) {
      for (std::uint64_t i = 0; i < n; ++i) {
        std::uint8_t c[3];
        for (int k = 0; k < 3; ++k) {
          double v = value(i, *rgb[k]);
          c[k] = toByte(isFloat(rgb[k]->datatype) ? v * 255.0 : v);
        }
        auto& p = cloud.points[i];
        p.r = c[0];
        p.g = c[1];
        p.b = c[2];
      }
      return;
    }
    if (const Field* in = find(blob_, "intensity")) gray(cloud, *in);
  }

  void gray(PointCloud& cloud, const Field& f) const {
    const std::uint64_t n = cloud.size();
    double scale = 1.0;
    if (f.datatype == Field::UINT16) {
      scale = 255.0 / 65535.0;
    } else if (isFloat(f.datatype)) {
      bool unit = true;
      for (std::uint64_t i = 0; i < n && unit; ++i) {
        double v = value(i, f);
        unit = !std::isfinite(v) || (v >= 0.0 && v <= 1.0);
      }
      if (unit) scale = 255.0;
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      std::uint8_t g = toByte(value(i, f) * scale);
      auto& p = cloud.points[i];
      p.r = p.g = p.b = g;
    }
  }

  const pcl::PCLPointCloud2& blob_;
  const std::string& file_;
};

}  // namespace

PointCloud cloudFromBlob(const pcl::PCLPointCloud2& blob, const std::string& file) {
  return Converter(blob, file).run();
}

}  // namespace inet::cloud
