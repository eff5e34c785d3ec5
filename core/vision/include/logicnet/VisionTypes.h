#pragma once
// The image-processing vocabulary's types (images, matrices, points, shapes, histograms, camera
// models, poses) register their descriptions, file formats and views with the TypeRegistry in
// every program that includes a header of the vocabulary: this one is included by all of them.

namespace inet {
/// Registers the vocabulary's types; later calls do nothing. Returns true.
bool registerVisionTypes();
namespace detail {
inline const bool kVisionTypesRegistered = registerVisionTypes();
}  // namespace detail
}  // namespace inet
