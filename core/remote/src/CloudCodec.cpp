// Point clouds to and from the service's messages: the one file of the remote library that
// includes PCL.
#include <cstring>
#include <vector>

#include "Codec.h"
#include "SharedArena.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Types.h"

namespace inet::remote {

namespace {

constexpr std::size_t kMaxPoints = 1u << 26;

// The bytes of a cloud: float32 x y z per point, then r g b bytes per point.
void pack(const PointCloud& c, unsigned char* xyzTo, unsigned char* rgbTo) {
  const std::size_t n = c.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = c.points[i];
    const float f[3] = {p.x, p.y, p.z};
    std::memcpy(xyzTo + 12 * i, f, sizeof f);
    rgbTo[3 * i] = p.r;
    rgbTo[3 * i + 1] = p.g;
    rgbTo[3 * i + 2] = p.b;
  }
}

void unpack(std::size_t n, const unsigned char* xyz, const unsigned char* rgb, PointCloud& out) {
  out.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& p = out.points[i];
    float f[3];
    std::memcpy(f, xyz + 12 * i, sizeof f);
    p.x = f[0];
    p.y = f[1];
    p.z = f[2];
    p.r = rgb[3 * i];
    p.g = rgb[3 * i + 1];
    p.b = rgb[3 * i + 2];
    p.a = 255;
  }
  out.width = static_cast<std::uint32_t>(n);
  out.height = 1;
  out.is_dense = allFinite(out);
}

void putCloud(const PointCloud& c, const EncodeOptions& o, pb::Cloud& out) {
  const std::size_t n = c.points.size();
  out.set_points(static_cast<std::uint32_t>(n));
  if (auto shared = writeShared(o, n * 15, [&](unsigned char* to) { pack(c, to, to + n * 12); })) {
    *out.mutable_shared() = *shared;
    return;
  }
  std::string* xyz = out.mutable_xyz();
  std::string* rgb = out.mutable_rgb();
  xyz->resize(n * 12);
  rgb->resize(n * 3);
  pack(c, reinterpret_cast<unsigned char*>(xyz->data()), reinterpret_cast<unsigned char*>(rgb->data()));
}

bool getCloud(const pb::Cloud& in, PointCloud& out, std::string& error, const SharedArena* arena) {
  const std::size_t n = in.points();
  if (in.has_shared()) {
    const SharedArena::Ref ref{in.shared().offset(), in.shared().size(), in.shared().seq()};
    if (n > kMaxPoints || ref.size != n * 15) {
      error = "a shared cloud of " + std::to_string(n) + " points in " + std::to_string(ref.size) + " bytes";
      return false;
    }
    if (!arena) {
      error = "a cloud in shared memory that this client has not mapped";
      return false;
    }
    std::vector<unsigned char> bytes(ref.size);
    if (!arena->read(ref, bytes.data())) {
      error = "a cloud overwritten in shared memory before it was read";
      return false;
    }
    unpack(n, bytes.data(), bytes.data() + n * 12, out);
    return true;
  }
  if (n > kMaxPoints || in.xyz().size() != n * 12 || in.rgb().size() != n * 3) {
    error = "a cloud of " + std::to_string(n) + " points with " + std::to_string(in.xyz().size()) +
            " bytes of coordinates and " + std::to_string(in.rgb().size()) + " of colours";
    return false;
  }
  unpack(n, reinterpret_cast<const unsigned char*>(in.xyz().data()), reinterpret_cast<const unsigned char*>(in.rgb().data()),
         out);
  return true;
}

}  // namespace

bool encodeCloudView(const std::string& kind, const Value& payload, const EncodeOptions& o, pb::View& out) {
  if (kind == viewkind::Cloud && payload.is<PointCloud>()) {
    putCloud(payload.get<PointCloud>(), o, *out.mutable_cloud());
    return true;
  }
  if (kind == viewkind::Clouds && payload.is<Clouds>()) {
    for (const PointCloud& c : payload.get<Clouds>()) putCloud(c, o, *out.mutable_clouds()->add_clouds());
    return true;
  }
  return false;
}

Value decodeCloudView(const pb::View& view, std::string& error, const SharedArena* arena) {
  if (view.has_cloud()) {
    PointCloud c;
    if (!getCloud(view.cloud(), c, error, arena)) return {};
    return Value::make<PointCloud>(type::PointCloud, std::move(c));
  }
  Clouds all;
  for (const pb::Cloud& pc : view.clouds().clouds()) {
    if (!getCloud(pc, all.emplace_back(), error, arena)) return {};
  }
  return Value::make<Clouds>(type::Clouds, std::move(all));
}

}  // namespace inet::remote
