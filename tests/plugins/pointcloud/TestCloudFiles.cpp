// PointCloud/LoadCloud and PointCloud/SaveCloud against PCL's io module called directly: files
// written by one are read by the other, in every data form, point for point.

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "CloudFileHelpers.h"

using namespace inet;
using namespace inet::test;

// One way of storing the points: the extension and the DATA form.
struct Form {
  const char* ext;
  CloudData data;
};

int pclSave(const PointCloud& pc, const std::string& path, CloudData data) {
  if (std::string(path).ends_with(".ply")) return pcl::io::savePLYFile(path, pc, data != CloudData::Ascii);
  if (data == CloudData::Ascii) return pcl::io::savePCDFileASCII(path, pc);
  if (data == CloudData::Binary) return pcl::io::savePCDFileBinary(path, pc);
  return pcl::io::savePCDFileBinaryCompressed(path, pc);
}

int pclLoad(const std::string& path, PointCloud& pc) {
  return path.ends_with(".ply") ? pcl::io::loadPLYFile(path, pc) : pcl::io::loadPCDFile(path, pc);
}

class CloudFileFormats : public ::testing::TestWithParam<Form> {};

TEST_P(CloudFileFormats, SavedFilesLoadInPclAndBack) {
  auto [ext, data] = GetParam();
  TempDir dir;
  PointCloud pc = randomCloud(1000, 3);
  std::string path = dir.file(std::string("cloud") + ext);
  save(pc, path, data != CloudData::Ascii, data == CloudData::BinaryCompressed);
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  if (std::string(ext) == ".pcd") {
    const char* form[] = {"DATA ascii\n", "DATA binary\n", "DATA binary_compressed\n"};
    EXPECT_TRUE(contains(text, form[static_cast<int>(data)])) << text.substr(0, 300);
  }

  PointCloud viaPcl;
  ASSERT_EQ(pclLoad(path, viaPcl), 0) << "PCL could not read " << path;
  expectSame(pc, viaPcl);  // ascii too: the writer keeps 9 significant digits
  expectSame(pc, load(path));
}

TEST_P(CloudFileFormats, PclFilesLoad) {
  auto [ext, data] = GetParam();
  TempDir dir;
  PointCloud pc = randomCloud(777, 5);
  std::string path = dir.file(std::string("pcl") + ext);
  ASSERT_EQ(pclSave(pc, path, data), 0);
  PointCloud got = load(path);
  PointCloud ref;
  ASSERT_EQ(pclLoad(path, ref), 0);
  expectSame(ref, got);
  if (data == CloudData::Ascii) {
    // PCL's ascii writers print 8 significant digits.
    ASSERT_EQ(got.size(), pc.size());
    for (std::size_t i = 0; i < pc.size(); ++i) ASSERT_NEAR(got[i].x, pc[i].x, 1e-6);
  } else {
    expectSame(pc, got);
  }
}

std::string formName(const ::testing::TestParamInfo<Form>& info) {
  static const char* const kData[] = {"Ascii", "Binary", "BinaryCompressed"};
  return std::string(info.param.ext + 1) + kData[static_cast<int>(info.param.data)];
}

INSTANTIATE_TEST_SUITE_P(PointCloud, CloudFileFormats,
                         ::testing::Values(Form{".pcd", CloudData::Binary}, Form{".pcd", CloudData::Ascii},
                                           Form{".pcd", CloudData::BinaryCompressed}, Form{".ply", CloudData::Binary},
                                           Form{".ply", CloudData::Ascii}),
                         formName);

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
  for (Form f : {Form{".pcd", CloudData::Binary}, Form{".pcd", CloudData::Ascii}, Form{".pcd", CloudData::BinaryCompressed},
                 Form{".ply", CloudData::Binary}, Form{".ply", CloudData::Ascii}}) {
    std::string path = dir.file(std::string("o") + std::to_string(static_cast<int>(f.data)) + f.ext);
    SCOPED_TRACE(path);
    save(pc, path, f.data != CloudData::Ascii, f.data == CloudData::BinaryCompressed);
    PointCloud ref;
    ASSERT_EQ(pclLoad(path, ref), 0);
    PointCloud got = load(path);
    EXPECT_EQ(got.width, 4u);
    EXPECT_EQ(got.height, 3u);
    EXPECT_EQ(ref.width, 4u);
    EXPECT_EQ(ref.height, 3u);
    ASSERT_EQ(got.size(), 12u);
    ASSERT_EQ(ref.size(), 12u);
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
  EXPECT_TRUE(contains(e, missing) && contains(e, "does not exist")) << e;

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
  e = loadError(compressed);  // read now, but this one has no data
  EXPECT_TRUE(contains(e, compressed) && contains(e, "binary_compressed data ends")) << e;

  std::string notPly = dir.write("x.ply", "PLY\nformat ascii 1.0\n");
  e = loadError(notPly);
  EXPECT_TRUE(contains(e, "line 1") && contains(e, "'ply'")) << e;

  std::string bigEndian = dir.write("be.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n");
  e = loadError(bigEndian);  // big endian is read now, but this vertex has no y
  EXPECT_TRUE(contains(e, bigEndian) && contains(e, "no property y")) << e;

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

TEST(CloudFiles, SaveCloudRefusesWhatCannotBeWritten) {
  TempDir dir;
  auto error = [&](const std::string& path, bool binary, bool compressed) {
    Harness h("PointCloud/SaveCloud");
    h.set("path", path).set("binary", binary).set("compressed", compressed).input("cloud", randomCloud(3, 1));
    EXPECT_FALSE(h.run()) << path;
    return h.error();
  };
  std::string ply = dir.file("c.ply");
  std::string e = error(ply, true, true);
  EXPECT_TRUE(contains(e, ply) && contains(e, "PLY has no compressed form")) << e;
  e = error(dir.file("c.pcd"), false, true);
  EXPECT_TRUE(contains(e, "'compressed' needs 'binary'")) << e;
  // A folder where the file should be: PCL cannot open it, for any form.
  std::filesystem::create_directories(dir.file("taken.pcd"));
  std::filesystem::create_directories(dir.file("taken.ply"));
  for (const char* name : {"taken.pcd", "taken.ply"})
    for (bool binary : {true, false}) {
      std::string path = dir.file(name);
      e = error(path, binary, false);
      EXPECT_TRUE(contains(e, path) && contains(e, "cannot write the file")) << e;
    }
  e = error(dir.file("taken.pcd"), true, true);
  EXPECT_TRUE(contains(e, "cannot write the file")) << e;
}

TEST(CloudFiles, CloudsSavedByInetRunLoad) {
  // inet-run --save writes clouds in the formats LogicNetCloudFiles adds to the cloud type.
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

TEST(CloudFiles, BinaryCompressedAtLzfsBestRatioLoads) {
  // Equal points compress as well as LZF can (about 88:1): the size checks must let them in.
  TempDir dir;
  PointCloud pc;
  pcl::PointXYZRGB p;
  p.x = 0.5f;
  p.y = -1.f;
  p.z = 2.f;
  p.r = 10;
  p.g = 20;
  p.b = 30;
  pc.resize(200000, p);
  std::string path = dir.file("same.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path, pc), 0);
  auto bytes = std::filesystem::file_size(path);
  EXPECT_LT(bytes, pc.size() * 16 / 50) << "the file should be highly compressed";
  expectSame(pc, load(path));
}
