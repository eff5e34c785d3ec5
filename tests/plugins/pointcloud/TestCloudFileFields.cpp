// PointCloud/LoadCloud on files that PCL writes from its own point types (PointXYZ,
// PointXYZRGB, PointXYZI, PointNormal, PointXYZRGBNormal) in every data form PCL has:
// the points read must be PCL's own, point for point, with the colour rules of the reader.

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "CloudFileHelpers.h"

using namespace inet;
using namespace inet::test;

namespace {

template <typename PointT>
constexpr bool kHasRgb = pcl::traits::has_field<PointT, pcl::fields::rgb>::value;
template <typename PointT>
constexpr bool kHasIntensity = pcl::traits::has_field<PointT, pcl::fields::intensity>::value;
template <typename PointT>
constexpr bool kHasNormal = pcl::traits::has_field<PointT, pcl::fields::normal_x>::value;

template <typename PointT>
pcl::PointCloud<PointT> makeCloud(std::size_t n, unsigned seed, float maxIntensity = 255.f) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::uniform_int_distribution<int> c(0, 255);
  pcl::PointCloud<PointT> pc;
  for (std::size_t i = 0; i < n; ++i) {
    PointT p;
    p.x = u(g);
    p.y = u(g);
    p.z = u(g) + 5.f;
    if constexpr (kHasRgb<PointT>) {
      p.r = static_cast<std::uint8_t>(c(g));
      p.g = static_cast<std::uint8_t>(c(g));
      p.b = static_cast<std::uint8_t>(c(g));
    }
    if constexpr (kHasIntensity<PointT>) p.intensity = std::round(unit(g) * maxIntensity * 100.f) / 100.f;
    if constexpr (kHasNormal<PointT>) {
      p.normal_x = unit(g);
      p.normal_y = unit(g);
      p.normal_z = unit(g);
      p.curvature = unit(g);
    }
    pc.push_back(p);
  }
  return pc;
}

// The colour the reader gives a point of type PointT (see LoadCloud's description).
template <typename PointT>
std::array<int, 3> expectedColour(const PointT& p, double intensityScale) {
  if constexpr (kHasRgb<PointT>) {
    return {p.r, p.g, p.b};
  } else if constexpr (kHasIntensity<PointT>) {
    int v = static_cast<int>(std::lround(std::clamp(double(p.intensity) * intensityScale, 0.0, 255.0)));
    return {v, v, v};
  } else {
    return {255, 255, 255};
  }
}

enum class PclForm { PcdAscii, PcdBinary, PcdCompressed, PlyAscii, PlyBinary };
constexpr PclForm kForms[] = {PclForm::PcdAscii, PclForm::PcdBinary, PclForm::PcdCompressed, PclForm::PlyAscii,
                              PclForm::PlyBinary};
const char* name(PclForm f) {
  const char* n[] = {"pcd-ascii", "pcd-binary", "pcd-binary_compressed", "ply-ascii", "ply-binary"};
  return n[static_cast<int>(f)];
}
bool isPly(PclForm f) { return f == PclForm::PlyAscii || f == PclForm::PlyBinary; }
bool isAscii(PclForm f) { return f == PclForm::PcdAscii || f == PclForm::PlyAscii; }

template <typename PointT>
int pclSave(const std::string& path, const pcl::PointCloud<PointT>& pc, PclForm f) {
  switch (f) {
    case PclForm::PcdAscii: return pcl::io::savePCDFileASCII(path, pc);
    case PclForm::PcdBinary: return pcl::io::savePCDFileBinary(path, pc);
    case PclForm::PcdCompressed: return pcl::io::savePCDFileBinaryCompressed(path, pc);
    case PclForm::PlyAscii: return pcl::io::savePLYFile(path, pc, false);
    case PclForm::PlyBinary: return pcl::io::savePLYFile(path, pc, true);
  }
  return -1;
}

template <typename PointT>
int pclLoad(const std::string& path, pcl::PointCloud<PointT>& pc) {
  return path.ends_with(".ply") ? pcl::io::loadPLYFile(path, pc) : pcl::io::loadPCDFile(path, pc);
}

// Writes `original` with PCL in form `f`, loads it with LoadCloud and compares: coordinates
// equal to what PCL itself reads back (and to the original: exactly for binary forms, within
// PCL's 8 printed digits for ascii), colours by the reader's rules.
template <typename PointT>
void checkForm(const pcl::PointCloud<PointT>& original, PclForm f, double intensityScale = 1.0) {
  SCOPED_TRACE(name(f));
  TempDir dir;
  std::string path = dir.file(std::string("cloud") + (isPly(f) ? ".ply" : ".pcd"));
  ASSERT_EQ(pclSave(path, original, f), 0);
  pcl::PointCloud<PointT> ref;
  ASSERT_EQ(pclLoad(path, ref), 0);
  PointCloud got = load(path);
  ASSERT_EQ(got.size(), original.size());
  ASSERT_EQ(ref.size(), original.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].x, ref[i].x) << "point " << i;
    ASSERT_EQ(got[i].y, ref[i].y) << "point " << i;
    ASSERT_EQ(got[i].z, ref[i].z) << "point " << i;
    const float tol = isAscii(f) ? 1e-6f * 8.f : 0.f;
    ASSERT_NEAR(got[i].x, original[i].x, tol) << "point " << i;
    ASSERT_NEAR(got[i].z, original[i].z, tol) << "point " << i;
    auto c = expectedColour(original[i], intensityScale);
    ASSERT_EQ(int(got[i].r), c[0]) << "point " << i;
    ASSERT_EQ(int(got[i].g), c[1]) << "point " << i;
    ASSERT_EQ(int(got[i].b), c[2]) << "point " << i;
  }
  EXPECT_TRUE(got.is_dense);
}

template <typename PointT>
class CloudFileFields : public ::testing::Test {};

using PclPointTypes =
    ::testing::Types<pcl::PointXYZ, pcl::PointXYZRGB, pcl::PointXYZI, pcl::PointNormal, pcl::PointXYZRGBNormal>;
TYPED_TEST_SUITE(CloudFileFields, PclPointTypes);

}  // namespace

TYPED_TEST(CloudFileFields, EveryFormPclWritesLoadsPointForPoint) {
  auto original = makeCloud<TypeParam>(501, 11);
  for (PclForm f : kForms) checkForm(original, f);
}

TYPED_TEST(CloudFileFields, OrganizedCloudsKeepTheirShape) {
  auto original = makeCloud<TypeParam>(6 * 4, 12);
  original.width = 6;
  original.height = 4;
  for (PclForm f : {PclForm::PcdAscii, PclForm::PcdBinary, PclForm::PcdCompressed}) {
    SCOPED_TRACE(name(f));
    TempDir dir;
    std::string path = dir.file("organized.pcd");
    ASSERT_EQ(pclSave(path, original, f), 0);
    PointCloud got = load(path);
    EXPECT_EQ(got.width, 6u);
    EXPECT_EQ(got.height, 4u);
    ASSERT_EQ(got.size(), 24u);
    EXPECT_NEAR(got.at(5, 3).x, original.at(5, 3).x, 1e-5);
  }
}

TEST(CloudFileFields, IntensityInZeroToOneIsScaledTo255) {
  auto original = makeCloud<pcl::PointXYZI>(300, 13, 1.f);
  original[0].intensity = 1.f;  // the top of the range is white
  for (PclForm f : kForms) checkForm(original, f, 255.0);
}

TEST(CloudFileFields, IntensityAbove255IsClampedAndBelowZeroIsBlack) {
  auto original = makeCloud<pcl::PointXYZI>(10, 14);
  original[0].intensity = 4000.f;
  original[1].intensity = -3.f;
  original[2].intensity = 254.6f;
  for (PclForm f : {PclForm::PcdBinary, PclForm::PlyBinary}) checkForm(original, f);
}

TEST(CloudFileFields, SixteenBitIntensityIsScaledFrom65535) {
  TempDir dir;
  std::string path = dir.write("i16.pcd",
                               "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 2\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                               "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                               "1 2 3 0\n1 2 3 65535\n1 2 3 32896\n");
  PointCloud got = load(path);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(int(got[0].r), 0);
  EXPECT_EQ(int(got[1].g), 255);
  EXPECT_EQ(int(got[2].b), 128);  // 32896 / 257
}

TEST(CloudFileFields, PlyFloatColoursAreZeroToOne) {
  TempDir dir;
  std::string path = dir.write("fc.ply",
                               "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                               "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
                               "end_header\n0 0 1 1 0.5 0\n1 1 1 0 0 0.2\n");
  PointCloud got = load(path);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(int(got[0].r), 255);
  EXPECT_EQ(int(got[0].g), 128);
  EXPECT_EQ(int(got[0].b), 0);
  EXPECT_EQ(int(got[1].b), 51);
}

TEST(CloudFileFields, BigEndianPlyLoads) {
  // PCL writes little endian only: this file is written here, byte by byte.
  TempDir dir;
  auto original = makeCloud<pcl::PointXYZRGB>(20, 15);
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 20\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  auto putFloat = [&](float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    for (int s = 24; s >= 0; s -= 8) bytes += static_cast<char>((u >> s) & 0xff);
  };
  for (const auto& p : original) {
    putFloat(p.x);
    putFloat(p.y);
    putFloat(p.z);
    bytes += static_cast<char>(p.r);
    bytes += static_cast<char>(p.g);
    bytes += static_cast<char>(p.b);
  }
  std::string path = dir.write("be.ply", bytes);
  pcl::PointCloud<pcl::PointXYZRGB> ref;
  ASSERT_EQ(pcl::io::loadPLYFile(path, ref), 0);
  PointCloud got = load(path);
  expectSame(original, got);
  expectSame(ref, got);
}

TEST(CloudFileFields, PcdViewpointBecomesTheSensorPose) {
  TempDir dir;
  auto original = makeCloud<pcl::PointXYZ>(5, 16);
  original.sensor_origin_ = Eigen::Vector4f(1.f, 2.f, 3.f, 0.f);
  original.sensor_orientation_ = Eigen::Quaternionf(0.f, 1.f, 0.f, 0.f);
  std::string path = dir.file("vp.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, original), 0);
  PointCloud got = load(path);
  EXPECT_EQ(got.sensor_origin_, original.sensor_origin_);
  EXPECT_EQ(got.sensor_orientation_.coeffs(), original.sensor_orientation_.coeffs());
  // ...and SaveCloud writes it back as VIEWPOINT.
  std::string back = dir.file("back.pcd");
  save(got, back, true);
  pcl::PointCloud<pcl::PointXYZ> ref;
  ASSERT_EQ(pcl::io::loadPCDFile(back, ref), 0);
  EXPECT_EQ(ref.sensor_origin_, original.sensor_origin_);
}
