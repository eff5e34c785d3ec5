#pragma once
// The point-cloud types (type::PointCloud, type::Clouds) register their descriptions and 3D
// views in every program that includes logicnet/PointCloud.h, and their file formats (.pcd,
// .ply) in every program that includes logicnet/CloudFiles.h.

namespace inet {
/// Registers the cloud types' descriptions and views; later calls do nothing. Returns true.
bool registerCloudTypes();
namespace detail {
inline const bool kCloudTypesRegistered = registerCloudTypes();
}  // namespace detail
}  // namespace inet
