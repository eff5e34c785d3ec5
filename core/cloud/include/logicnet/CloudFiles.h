#pragma once
// Point cloud files: PCD and PLY, read and written with PCL's io module (pcl::PCDReader,
// pcl::PLYReader and their writers), after checks of the project's own that refuse a
// malformed file with a clear message. Part of the LogicNetCloudFiles library; PCL's io
// headers stay in its sources.

#include <string>

#include "logicnet/PointCloud.h"

namespace inet {

/// How writeCloudFile() stores the points.
enum class CloudData {
  Ascii,             ///< text: PCD "ascii", PLY "ascii"
  Binary,            ///< PCD "binary", PLY "binary_little_endian"
  BinaryCompressed,  ///< PCD "binary_compressed" (LZF); PLY has no such form
};

/// Reads a PCD (DATA ascii, binary or binary_compressed) or PLY (ascii, binary_little_endian or
/// binary_big_endian) file, chosen by the extension, whatever fields it has besides x y z.
/// Colour comes from a packed rgb/rgba field, else from red/green/blue (integers clamped to
/// 0..255, floats taken as 0..1), else from intensity as gray (0..255 clamped; 16-bit unsigned
/// scaled from 0..65535; floats that all lie in 0..1 scaled by 255), else the points are white.
/// Other fields (normals, curvature, ...) are dropped. Organized clouds keep their width and
/// height; the PCD viewpoint becomes the sensor origin and orientation.
/// Throws Error naming the file and the line or field that is wrong.
///
///     inet::PointCloud c = inet::readCloudFile("scans/table.pcd");
PointCloud readCloudFile(const std::string& path);

/// Writes a PCD (fields x y z rgb, as PCL writes a PointXYZRGB cloud, with the sensor pose as
/// VIEWPOINT) or a PLY file (float x y z, uchar red green blue), chosen by the extension.
/// Ascii keeps every float exactly (9 significant digits). Throws Error naming the file when
/// the cloud is empty, the extension or `data` does not fit, or the file cannot be written.
///
///     inet::writeCloudFile(cloud, "out/cloud.pcd", inet::CloudData::BinaryCompressed);
void writeCloudFile(const PointCloud& cloud, const std::string& path, CloudData data);

/// Adds the files the point-cloud types are written to (.pcd, .ply, binary; a list of clouds
/// one file per cloud, NAME_0.pcd, NAME_1.pcd, ...) to the types; later calls do nothing.
/// Every program that includes this header calls it when it starts.
bool registerCloudFormats();
namespace detail {
inline const bool kCloudFormatsRegistered = registerCloudFormats();
}  // namespace detail

}  // namespace inet
