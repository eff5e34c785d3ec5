// Point clouds to and from the service's messages: the one file of the remote library that
// includes PCL.
#include <cstring>

#include "Codec.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Types.h"

namespace inet::remote {

namespace {

constexpr std::size_t kMaxPoints = 1u << 26;

void putCloud(const PointCloud& c, pb::Cloud& out) {
  const std::size_t n = c.points.size();
  out.set_points(static_cast<std::uint32_t>(n));
  std::string* xyz = out.mutable_xyz();
  std::string* rgb = out.mutable_rgb();
  xyz->resize(n * 3 * sizeof(float));
  rgb->resize(n * 3);
  auto* x = reinterpret_cast<float*>(xyz->data());
  auto* col = reinterpret_cast<std::uint8_t*>(rgb->data());
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = c.points[i];
    x[3 * i] = p.x;
    x[3 * i + 1] = p.y;
    x[3 * i + 2] = p.z;
    col[3 * i] = p.r;
    col[3 * i + 1] = p.g;
    col[3 * i + 2] = p.b;
  }
}

bool getCloud(const pb::Cloud& in, PointCloud& out, std::string& error) {
  const std::size_t n = in.points();
  if (n > kMaxPoints || in.xyz().size() != n * 3 * sizeof(float) || in.rgb().size() != n * 3) {
    error = "a cloud of " + std::to_string(n) + " points with " + std::to_string(in.xyz().size()) +
            " bytes of coordinates and " + std::to_string(in.rgb().size()) + " of colours";
    return false;
  }
  out.points.resize(n);
  const char* x = in.xyz().data();
  const auto* col = reinterpret_cast<const std::uint8_t*>(in.rgb().data());
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = out.points[i];
    float f[3];
    std::memcpy(f, x + 12 * i, sizeof f);
    p.x = f[0];
    p.y = f[1];
    p.z = f[2];
    p.r = col[3 * i];
    p.g = col[3 * i + 1];
    p.b = col[3 * i + 2];
    p.a = 255;
  }
  out.width = static_cast<std::uint32_t>(n);
  out.height = 1;
  out.is_dense = allFinite(out);
  return true;
}

}  // namespace

bool encodeCloudView(const std::string& kind, const Value& payload, pb::View& out) {
  if (kind == viewkind::Cloud && payload.is<PointCloud>()) {
    putCloud(payload.get<PointCloud>(), *out.mutable_cloud());
    return true;
  }
  if (kind == viewkind::Clouds && payload.is<Clouds>()) {
    for (const PointCloud& c : payload.get<Clouds>()) putCloud(c, *out.mutable_clouds()->add_clouds());
    return true;
  }
  return false;
}

Value decodeCloudView(const pb::View& view, std::string& error) {
  if (view.has_cloud()) {
    PointCloud c;
    if (!getCloud(view.cloud(), c, error)) return {};
    return Value::make<PointCloud>(type::PointCloud, std::move(c));
  }
  Clouds all;
  for (const pb::Cloud& pc : view.clouds().clouds()) {
    if (!getCloud(pc, all.emplace_back(), error)) return {};
  }
  return Value::make<Clouds>(type::Clouds, std::move(all));
}

}  // namespace inet::remote
