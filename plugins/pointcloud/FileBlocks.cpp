// Loading and saving clouds, and the cloud input check shared by all blocks.

#include <cmath>
#include <filesystem>

#include "CloudCommon.h"
#include "PointCloudBlocks.h"
#include "logicnet/Checks.h"
#include "logicnet/Types.h"

namespace inet::pointcloud {

const PointCloud& requireCloud(const ProcessContext& ctx, int i) {
  const PointCloud& c = ctx.in<PointCloud>(i);
  if (c.empty()) throw Error("input '" + inputName(ctx, i) + "' is an empty point cloud");
  for (const auto& p : c.points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) return c;
  throw Error("input '" + inputName(ctx, i) + "' has " + std::to_string(c.size()) +
              " points, none of them with finite coordinates (all NaN)");
}

PointCloud::ConstPtr finiteInput(const ProcessContext& ctx, int i) {
  const PointCloud& c = requireCloud(ctx, i);
  if (c.is_dense || allFinite(c)) return borrow(c);  // is_dense: PCL's promise that no point is NaN
  return finiteCopy(c);
}

BlockInfo LoadCloud::describe() {
  return BlockInfo("PointCloud/LoadCloud",
                   "Reads a point cloud from a PCD file (DATA ascii, binary or binary_compressed) or a PLY file "
                   "(ascii, binary_little_endian or binary_big_endian) with PCL's readers, whatever fields it has "
                   "besides x y z (normals, curvature and other fields are not kept). Colour comes from rgb or rgba "
                   "(PCD), red green blue (PLY; float colours are taken as 0 to 1), else from intensity as gray "
                   "(0 to 255; 16-bit integers 0 to 65535; floats all within 0 to 1 are scaled by 255), else the "
                   "points are white. Organized clouds keep their width and height. A missing or malformed file "
                   "fails with the file name and the line or field that is wrong.")
      .out(kCloud, inet::type::PointCloud, "The points as read, in metres (or whatever unit the file uses)")
      .out(kPoints, inet::type::Int, "Number of points in the file")
      .param(ParamSpec::path("path", "", "Point clouds (*.pcd *.ply)")
                 .withDoc("The .pcd or .ply file; a relative path is taken from the net's folder"))
      .flag(Source);
}

void LoadCloud::process(ProcessContext& ctx) {
  std::string p = param<std::string>("path");
  if (p.empty()) throw Error("parameter 'path' is empty: choose a .pcd or .ply file");
  PointCloud c = readCloudFile(resolvePath(baseDir(), p));
  auto n = static_cast<std::int64_t>(c.size());
  ctx.out(kCloud, std::move(c));
  ctx.out<std::int64_t>(kPoints, n);
}

BlockInfo SaveCloud::describe() {
  return BlockInfo("PointCloud/SaveCloud",
                   "Writes a point cloud with PCL's writers to a PCD file (fields x y z rgb, as PCL writes a "
                   "PointXYZRGB cloud) or a PLY file (float x y z, uchar red green blue), chosen by the file's "
                   "extension: binary, binary_compressed (PCD only) or ascii (exact: 9 significant digits). The "
                   "folder is created when it does not exist.")
      .in(kCloud, inet::type::PointCloud, "The cloud to write (may be organized; NaN points are kept)")
      .out(kPath, inet::type::String, "The absolute path of the file written")
      .param(ParamSpec::path("path", "../out/cloud.pcd", "Point clouds (*.pcd *.ply)")
                 .withDoc("The .pcd or .ply file to write; a relative path is taken from the net's folder"))
      .param(ParamSpec::boolean("binary", true)
                 .withDoc("true: binary data (PCD 'binary', PLY 'binary_little_endian'); false: ascii text"))
      .param(ParamSpec::boolean("compressed", false)
                 .withDoc("With binary: PCD 'binary_compressed' (LZF), for .pcd files only (a .ply file fails)"));
}

void SaveCloud::process(ProcessContext& ctx) {
  const PointCloud& c = ctx.in<PointCloud>(kCloud);
  if (c.empty()) throw Error("input 'cloud' is an empty point cloud: there is nothing to save");
  std::string p = param<std::string>("path");
  if (p.empty()) throw Error("parameter 'path' is empty: choose a .pcd or .ply file");
  std::filesystem::path full = std::filesystem::absolute(resolveOutputPath(baseDir(), p));
  if (param<bool>("compressed") && !param<bool>("binary"))
    throw Error("parameter 'compressed' needs 'binary': ascii files are not compressed");
  CloudData data = CloudData::Ascii;
  if (param<bool>("binary")) data = param<bool>("compressed") ? CloudData::BinaryCompressed : CloudData::Binary;
  writeCloudFile(c, full.string(), data);
  ctx.out(kPath, full.string());
}

}  // namespace inet::pointcloud
