#pragma once
// PCL's readers give a cloud of whatever fields the file has (pcl::PCLPointCloud2); the
// project's clouds are x y z and 8-bit colour. Included only by the cloud file code.

#include <string>

#include "logicnet/PointCloud.h"

namespace pcl {
struct PCLPointCloud2;
}

namespace inet::cloud {

/// The points of `blob` as coloured points, its width and height kept. x y z may be of any
/// numeric type. Colour, by the first that the file has:
/// - a packed `rgb` or `rgba` field of 4 bytes (as PCL writes it): its red, green and blue;
/// - `red`, `green`, `blue` fields (PLY colours PCL does not pack): integers clamped to
///   [0, 255], floating-point values taken as [0, 1] and scaled by 255;
/// - an `intensity` field, as gray: the value clamped to [0, 255] (PCL's PointXYZI scale),
///   except 16-bit unsigned fields, scaled from [0, 65535], and floating-point fields whose
///   finite values all lie in [0, 1], scaled by 255;
/// - none of these: white.
/// Other fields (normals, curvature, ...) are not kept. Throws Error naming `file` when x, y
/// or z is missing or the data does not hold width x height points.
PointCloud cloudFromBlob(const pcl::PCLPointCloud2& blob, const std::string& file);

}  // namespace inet::cloud
