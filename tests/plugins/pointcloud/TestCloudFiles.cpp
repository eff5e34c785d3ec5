// The plug-in's own PCD and PLY code (PointCloud/LoadCloud, PointCloud/SaveCloud) against PCL's
// io module: files written by one are read by the other, in ascii and binary, point for point.

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <fstream>
#include <random>

#include "BlockHarness.h"
#include "CloudCommon.h"
#include "TestUtil.h"

using namespace inet;
using namespace inet::test;

namespace {

PointCloud randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  std::uniform_int_distribution<int> c(0, 255);
  PointCloud pc;
  for (std::size_t i = 0; i < n; ++i) {
    pcl::PointXYZRGB p;
    p.x = u(g);
    p.y = u(g);
    p.z = u(g) * 1e-3f + 1.f;
    p.r = static_cast<std::uint8_t>(c(g));
    p.g = static_cast<std::uint8_t>(c(g));
    p.b = static_cast<std::uint8_t>(c(g));
    pc.push_back(p);
  }
  return pc;
}

void expectSame(const PointCloud& a, const PointCloud& b, bool colour = true) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << "point " << i;
    ASSERT_EQ(a[i].y, b[i].y) << "point " << i;
    ASSERT_EQ(a[i].z, b[i].z) << "point " << i;
    if (colour) {
      ASSERT_EQ(int(a[i].r), int(b[i].r)) << "point " << i;
      ASSERT_EQ(int(a[i].g), int(b[i].g)) << "point " << i;
      ASSERT_EQ(int(a[i].b), int(b[i].b)) << "point " << i;
    }
  }
}

void save(const PointCloud& pc, const std::string& path, bool binary) {
  Harness h("PointCloud/SaveCloud");
  h.set("path", path).set("binary", binary).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::string>("path"), path);
}

PointCloud load(const std::string& path) {
  Harness h("PointCloud/LoadCloud");
  h.set("path", path);
  EXPECT_TRUE(h.run()) << h.error();
  if (!h.output("cloud")) return {};
  EXPECT_EQ(h.number("points"), static_cast<double>(h.out<PointCloud>("cloud").size()));
  return h.out<PointCloud>("cloud");
}

std::string loadError(const std::string& path) {
  Harness h("PointCloud/LoadCloud");
  h.set("path", path);
  EXPECT_FALSE(h.run());
  return h.error();
}

}  // namespace

class CloudFileFormats : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

TEST_P(CloudFileFormats, SavedFilesLoadInPclAndBack) {
  auto [ext, binary] = GetParam();
  TempDir dir;
  PointCloud pc = randomCloud(1000, 3);
  std::string path = dir.file(std::string("cloud") + ext);
  save(pc, path, binary);

  PointCloud viaPcl;
  int rc = std::string(ext) == ".pcd" ? pcl::io::loadPCDFile(path, viaPcl) : pcl::io::loadPLYFile(path, viaPcl);
  ASSERT_EQ(rc, 0) << "PCL could not read " << path;
  expectSame(pc, viaPcl);
  expectSame(pc, load(path));
}

TEST_P(CloudFileFormats, PclFilesLoad) {
  auto [ext, binary] = GetParam();
  TempDir dir;
  PointCloud pc = randomCloud(777, 5);
  std::string path = dir.file(std::string("pcl") + ext);
  int rc = std::string(ext) == ".pcd" ? pcl::io::savePCDFile(path, pc, binary) : pcl::io::savePLYFile(path, pc, binary);
  ASSERT_EQ(rc, 0);
  PointCloud got = load(path);
  if (!binary && std::string(ext) == ".pcd") {
    // PCL's ascii PCD writer prints 8 significant digits: compare to what PCL reads back.
    PointCloud ref;
    ASSERT_EQ(pcl::io::loadPCDFile(path, ref), 0);
    expectSame(ref, got);
    for (std::size_t i = 0; i < pc.size(); ++i) ASSERT_NEAR(got[i].x, pc[i].x, 1e-6);
  } else if (!binary) {
    PointCloud ref;
    ASSERT_EQ(pcl::io::loadPLYFile(path, ref), 0);
    expectSame(ref, got);
  } else {
    expectSame(pc, got);
  }
}

INSTANTIATE_TEST_SUITE_P(PointCloud, CloudFileFormats,
                         ::testing::Values(std::make_tuple(".pcd", true), std::make_tuple(".pcd", false),
                                           std::make_tuple(".ply", true), std::make_tuple(".ply", false)),
                         [](const ::testing::TestParamInfo<std::tuple<const char*, bool>>& p) {
                           return std::string(std::get<0>(p.param) + 1) + (std::get<1>(p.param) ? "Binary" : "Ascii");
                         });

TEST(CloudFiles, XyzOnlyPcdFromPclLoadsWhite) {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  for (int i = 0; i < 50; ++i) xyz.push_back(pcl::PointXYZ(0.1f * i, -0.2f * i, 1.f + 0.01f * i));
  for (bool binary : {true, false}) {
    std::string path = dir.file(binary ? "b.pcd" : "a.pcd");
    ASSERT_EQ(pcl::io::savePCDFile(path, xyz, binary), 0);
    PointCloud got = load(path);
    pcl::PointCloud<pcl::PointXYZ> ref;
    ASSERT_EQ(pcl::io::loadPCDFile(path, ref), 0);
    ASSERT_EQ(got.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_EQ(got[i].x, ref[i].x);
      EXPECT_EQ(got[i].y, ref[i].y);
      EXPECT_EQ(got[i].z, ref[i].z);
      EXPECT_EQ(int(got[i].r) + got[i].g + got[i].b, 3 * 255);
    }
  }
}

TEST(CloudFiles, OrganizedCloudWithNaNKeepsShape) {
  TempDir dir;
  PointCloud pc = randomCloud(12, 9);
  pc.width = 4;
  pc.height = 3;
  pc[5].x = pc[5].y = pc[5].z = std::numeric_limits<float>::quiet_NaN();
  pc.is_dense = false;
  for (bool binary : {true, false}) {
    std::string path = dir.file(binary ? "o.pcd" : "oa.pcd");
    save(pc, path, binary);
    PointCloud ref;
    ASSERT_EQ(pcl::io::loadPCDFile(path, ref), 0);
    PointCloud got = load(path);
    EXPECT_EQ(got.width, 4u);
    EXPECT_EQ(got.height, 3u);
    EXPECT_EQ(ref.width, 4u);
    EXPECT_TRUE(std::isnan(got[5].x));
    EXPECT_TRUE(std::isnan(ref[5].x));
    EXPECT_FALSE(got.is_dense);
    EXPECT_EQ(got[6].x, pc[6].x);
    EXPECT_EQ(ref[6].x, pc[6].x);
  }
}

TEST(CloudFiles, RelativePathIsTakenFromTheNetFolder) {
  TempDir dir;
  PointCloud pc = randomCloud(10, 1);
  save(pc, dir.file("rel.ply"), true);
  Harness h("PointCloud/LoadCloud");
  h.block().setBaseDir(dir.path.string());
  h.set("path", std::string("rel.ply"));
  ASSERT_TRUE(h.run()) << h.error();
  expectSame(pc, h.out<PointCloud>("cloud"));
}

TEST(CloudFiles, MissingAndMalformedFilesNameFileAndLine) {
  TempDir dir;
  std::string missing = dir.file("nothere.pcd");
  std::string e = loadError(missing);
  EXPECT_TRUE(contains(e, missing) && contains(e, "cannot open")) << e;

  std::string badExt = dir.write("cloud.xyz", "1 2 3\n");
  e = loadError(badExt);
  EXPECT_TRUE(contains(e, ".pcd or .ply")) << e;

  std::string badHeader = dir.write("h.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\n");
  e = loadError(badHeader);
  EXPECT_TRUE(contains(e, badHeader) && contains(e, "line 3") && contains(e, "SIZE")) << e;

  std::string noZ = dir.write("noz.pcd", "FIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n");
  e = loadError(noZ);
  EXPECT_TRUE(contains(e, "no field z")) << e;

  std::string halfFloat = dir.write("hf.pcd", "FIELDS x y z\nSIZE 2 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nPOINTS 1\nDATA binary\n");
  e = loadError(halfFloat);
  EXPECT_TRUE(contains(e, "field 'x' is TYPE F with SIZE 2")) << e;

  std::string badNumber = dir.write(
      "n.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n1 abc 3\n");
  e = loadError(badNumber);
  EXPECT_TRUE(contains(e, "line 10") && contains(e, "'abc'") && contains(e, "field 'y'")) << e;

  std::string shortData = dir.write(
      "s.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n");
  e = loadError(shortData);
  EXPECT_TRUE(contains(e, "after 1 of 3 points")) << e;

  // A binary PCD cut in the middle of its data.
  PointCloud pc = randomCloud(100, 2);
  std::string full = dir.file("full.pcd");
  save(pc, full, true);
  std::ifstream in(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::string cut = dir.write("cut.pcd", bytes.substr(0, bytes.size() - 800));
  e = loadError(cut);
  EXPECT_TRUE(contains(e, cut) && contains(e, "of 100 points")) << e;

  std::string compressed = dir.write("c.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nPOINTS 1\nDATA binary_compressed\n");
  e = loadError(compressed);
  EXPECT_TRUE(contains(e, "binary_compressed")) << e;

  std::string notPly = dir.write("x.ply", "PLY\nformat ascii 1.0\n");
  e = loadError(notPly);
  EXPECT_TRUE(contains(e, "line 1") && contains(e, "'ply'")) << e;

  std::string bigEndian = dir.write("be.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n");
  e = loadError(bigEndian);
  EXPECT_TRUE(contains(e, "line 2") && contains(e, "big_endian")) << e;

  std::string plyBadValue = dir.write(
      "v.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
               "0 0 0\n1 q 2\n");
  e = loadError(plyBadValue);
  EXPECT_TRUE(contains(e, "line 9") && contains(e, "property 'y'")) << e;

  std::string noVertex = dir.write("nv.ply", "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n");
  e = loadError(noVertex);
  EXPECT_TRUE(contains(e, "no 'vertex' element")) << e;

  Harness empty("PointCloud/LoadCloud");
  EXPECT_FALSE(empty.run());
  EXPECT_TRUE(contains(empty.error(), "'path' is empty")) << empty.error();
}

TEST(CloudFiles, PlyWithFacesAfterVerticesLoads) {
  TempDir dir;
  std::string path = dir.write("mesh.ply",
                               "ply\nformat ascii 1.0\ncomment a triangle\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                               "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0.5 0 0 255\n3 0 1 2\n");
  PointCloud got = load(path);
  pcl::PointCloud<pcl::PointXYZRGB> ref;
  ASSERT_EQ(pcl::io::loadPLYFile(path, ref), 0);
  expectSame(ref, got);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].z, 0.5f);
  EXPECT_EQ(int(got[2].b), 255);
}

TEST(CloudFiles, SavingAnEmptyCloudFails) {
  TempDir dir;
  Harness h("PointCloud/SaveCloud");
  h.set("path", dir.file("e.pcd")).input("cloud", PointCloud());
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "'cloud' is an empty point cloud")) << h.error();
  Harness bad("PointCloud/SaveCloud");
  bad.set("path", dir.file("e.txt")).input("cloud", randomCloud(3, 1));
  EXPECT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), ".pcd or .ply")) << bad.error();
}

TEST(CloudFiles, CloudsSavedByInetRunLoad) {
  // inet-run --save writes clouds with its own writer (core/tools/ValueWriter.cpp).
  TempDir dir;
  std::string pcd = dir.file("run.pcd"), ply = dir.file("run.ply");
  std::string cmd = std::string(INET_RUN) + " " + sourceDir() + "/nets/table-objects.inet --quiet --save table.remaining=" +
                    pcd + " --save table.remaining=" + ply;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  PointCloud ref;
  ASSERT_EQ(pcl::io::loadPCDFile(pcd, ref), 0);
  ASSERT_GT(ref.size(), 1000u);
  expectSame(ref, load(pcd));
  expectSame(ref, load(ply));
}
