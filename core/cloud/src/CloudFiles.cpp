// PCD and PLY files through PCL's io module. PCL's readers trust the header of a file (they
// allocate what it announces and read garbage as numbers), so each file is checked first
// (cloud/PcdCheck, cloud/PlyCheck); PCL then reads it into a PCLPointCloud2, which becomes a
// coloured cloud (cloud/CloudFromBlob). PCL's console messages are silenced meanwhile: every
// problem is reported as an Error that names the file.

#include "logicnet/CloudFiles.h"

#include <exception>
#include <filesystem>
#include <pcl/conversions.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "CloudFromBlob.h"
#include "CloudText.h"
#include "PcdCheck.h"
#include "PlyCheck.h"
#include "QuietPclConsole.h"
#include "logicnet/Error.h"
#include "logicnet/ReadFile.h"

namespace inet {

namespace {

// The largest cloud file read: 4 GiB.
constexpr std::uint64_t kMaxCloudFileBytes = 4ull << 30;

// Enough significant digits for a float to read back as the same float.
constexpr int kFloatDigits = 9;

// `pcd` tells the reader; `compressed` that the PCD data is binary_compressed, whose only
// failure that the checks cannot foresee is damaged LZF data.
PointCloud readWithPcl(const std::string& path, bool pcd, bool compressed) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  int rc = -1;
  try {
    if (pcd)
      rc = pcl::PCDReader().read(path, blob, origin, orientation, version);
    else
      rc = pcl::PLYReader().read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {
    throw Error(path + ": PCL could not read the file: " + e.what());
  }
  if (rc < 0 && compressed)
    throw Error(path + ": the binary_compressed data is damaged: it does not unpack to what its sizes announce");
  if (rc < 0) throw Error(path + ": PCL's " + (pcd ? "PCD" : "PLY") + " reader could not read the file");
  PointCloud cloud = cloud::cloudFromBlob(blob, path);
  cloud.sensor_origin_ = origin;
  cloud.sensor_orientation_ = orientation;
  return cloud;
}

int writePcd(const PointCloud& cloud, const std::string& path, CloudData data) {
  pcl::PCDWriter w;
  switch (data) {
    case CloudData::Ascii: return w.writeASCII(path, cloud, kFloatDigits);
    case CloudData::Binary: return w.writeBinary(path, cloud);
    case CloudData::BinaryCompressed: return w.writeBinaryCompressed(path, cloud);
  }
  return -1;
}

int writePly(const PointCloud& cloud, const std::string& path, CloudData data) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  pcl::PLYWriter w;
  // With PCL's camera element (as pcl::io::savePLYFile writes): it keeps the sensor pose and
  // an organized cloud's width and height, and every point, NaN ones included. (Without it
  // PCL's ascii writer prints 6 digits whatever precision it is given.)
  if (data == CloudData::Ascii)
    return w.writeASCII(path, blob, cloud.sensor_origin_, cloud.sensor_orientation_, kFloatDigits, true);
  return w.writeBinary(path, blob, cloud.sensor_origin_, cloud.sensor_orientation_, true);
}

}  // namespace

PointCloud readCloudFile(const std::string& path) {
  const std::string ext = cloud::lowerExtension(path);
  if (ext != ".pcd" && ext != ".ply") throw Error(path + ": point clouds are read from .pcd or .ply files");
  // PCL opens the file itself: only a regular file, whose size the checks can hold to its header.
  requireRegularFile(path, kMaxCloudFileBytes, "point cloud file");
  cloud::QuietPclConsole quiet;
  if (ext == ".pcd") {
    const cloud::PcdHeader header = cloud::checkPcdFile(path);
    if (header.points == 0) return PointCloud();  // PCL's binary readers need data
    return readWithPcl(path, true, header.data == "binary_compressed");
  }
  cloud::checkPlyFile(path);
  return readWithPcl(path, false, false);
}

void writeCloudFile(const PointCloud& cloud, const std::string& path, CloudData data) {
  const std::string ext = cloud::lowerExtension(path);
  if (ext != ".pcd" && ext != ".ply") throw Error(path + ": point clouds are written as .pcd or .ply files");
  if (cloud.empty()) throw Error(path + ": the point cloud is empty");
  if (cloud.size() != std::size_t{cloud.width} * cloud.height)
    throw Error(path + ": the cloud's width x height (" + std::to_string(cloud.width) + " x " +
                std::to_string(cloud.height) + ") is not its " + std::to_string(cloud.size()) + " points");
  if (ext == ".ply" && data == CloudData::BinaryCompressed)
    throw Error(path + ": PLY has no compressed form: write binary or ascii, or a .pcd file");
  cloud::QuietPclConsole quiet;
  int rc = -1;
  try {
    rc = ext == ".pcd" ? writePcd(cloud, path, data) : writePly(cloud, path, data);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot write the file (" + std::string(e.what()) + ")");
  }
  if (rc < 0) throw Error(path + ": cannot write the file (can the folder be written?)");
}

}  // namespace inet
