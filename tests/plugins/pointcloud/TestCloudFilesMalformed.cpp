// Malformed PCD and PLY files: PointCloud/LoadCloud fails with a message that names the file
// and what is wrong, quickly and without allocating what a lying header announces (PCL's
// readers would allocate it before looking at the data).

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "CloudFileHelpers.h"

using namespace inet;
using namespace inet::test;

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

long peakKiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Loads `path` expecting a failure whose message names the file and contains `what`; the
// load must take under 2 s and raise the process's peak memory by under 200 MB.
void expectRefused(const std::string& path, const std::string& what) {
  long before = peakKiB();
  auto t0 = std::chrono::steady_clock::now();
  std::string e = loadError(path);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(contains(e, path) && contains(e, what)) << "expected '" << what << "' in: " << e;
  EXPECT_LT(s, 2.0) << path;
  EXPECT_LT(peakKiB() - before, 200 * 1024) << path;
}

pcl::PointCloud<pcl::PointXYZRGB> pclCloud(std::size_t n) {
  PointCloud pc = randomCloud(n, 21);
  return pc;
}

const char* kXyzHeader = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

}  // namespace

TEST(CloudFilesMalformed, EmptyFiles) {
  TempDir dir;
  expectRefused(dir.write("empty.pcd", ""), "line 1: the header ends before its DATA line");
  expectRefused(dir.write("empty.ply", ""), "line 1: a PLY file starts with the line 'ply'");
}

TEST(CloudFilesMalformed, TruncatedBinaryCompressed) {
  TempDir dir;
  std::string full = dir.file("full.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(full, pclCloud(500)), 0);
  std::string bytes = readAll(full);
  expectRefused(dir.write("cut.pcd", bytes.substr(0, bytes.size() - 100)), "the binary_compressed data is cut");
  // Cut inside the two sizes that start the data.
  std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  expectRefused(dir.write("cut2.pcd", bytes.substr(0, data + 5)), "ends before its two sizes");
}

TEST(CloudFilesMalformed, BinaryCompressedSizesThatLie) {
  TempDir dir;
  std::string full = dir.file("full.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(full, pclCloud(500)), 0);
  std::string bytes = readAll(full);
  std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  std::string big = bytes;
  std::uint32_t huge = 0xfffffff0u;
  std::memcpy(&big[data + 4], &huge, 4);  // the unpacked size
  expectRefused(dir.write("unpacked.pcd", big), "unpacks to 4294967280 bytes");
  // Sizes right, compressed bytes damaged: PCL's LZF decoder finds it.
  std::string damaged = bytes;
  for (std::size_t i = data + 8; i < damaged.size(); i += 7) damaged[i] = static_cast<char>(0xe0);
  expectRefused(dir.write("damaged.pcd", damaged), "the binary_compressed data is damaged");
  // POINTS and WIDTH raised to match a forged unpacked size: more than LZF can make of the data.
  std::string lie = replaced(replaced(bytes, "WIDTH 500\n", "WIDTH 250000000\n"), "POINTS 500\n", "POINTS 250000000\n");
  std::size_t at = lie.find("DATA binary_compressed\n") + 23;
  std::uint32_t claim = 250000000u * 16u;
  std::memcpy(&lie[at + 4], &claim, 4);
  expectRefused(dir.write("ratio.pcd", lie), "more than LZF can unpack");
}

TEST(CloudFilesMalformed, PointsLargerThanTheData) {
  TempDir dir;
  auto pc = pclCloud(100);
  std::string bin = dir.file("b.pcd"), asc = dir.file("a.pcd"), cmp = dir.file("c.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinary(bin, pc), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII(asc, pc), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(cmp, pc), 0);
  auto more = [&](const std::string& path, const char* points) {
    return replaced(replaced(readAll(path), "WIDTH 100\n", std::string("WIDTH ") + points + "\n"), "POINTS 100\n",
                    std::string("POINTS ") + points + "\n");
  };
  expectRefused(dir.write("b2.pcd", more(bin, "2000000000")), "the binary data ends after 100 of 2000000000 points");
  expectRefused(dir.write("a2.pcd", more(asc, "150")), "the data ends after 100 of 150 points");
  expectRefused(dir.write("a3.pcd", more(asc, "2000000000")), "the data ends after 100 of 2000000000 points");
  expectRefused(dir.write("c2.pcd", more(cmp, "2000000000")), "POINTS 2000000000 of 16 bytes need 32000000000");
  expectRefused(dir.write("big.pcd", more(bin, "4000000000")), "POINTS needs one integer from 0 to 2147483648");
  expectRefused(dir.write("wh.pcd", replaced(readAll(bin), "POINTS 100\n", "POINTS 99\n")),
                "WIDTH 100 x HEIGHT 1 is not POINTS 99");

  // PLY: a vertex count far above the data, binary and ascii.
  std::string ply = dir.file("p.ply"), plyAscii = dir.file("pa.ply");
  ASSERT_EQ(pcl::io::savePLYFile(ply, pc, true), 0);
  ASSERT_EQ(pcl::io::savePLYFile(plyAscii, pc, false), 0);
  expectRefused(dir.write("p2.ply", replaced(readAll(ply), "element vertex 100\n", "element vertex 2000000000\n")),
                "of 2000000000");
  expectRefused(dir.write("pa2.ply", replaced(readAll(plyAscii), "element vertex 100\n", "element vertex 2000000000\n")),
                "values for element 'vertex'");
  expectRefused(dir.write("oi.ply", replaced(readAll(ply), "end_header\n",
                                             "obj_info num_cols 100000\nobj_info num_rows 100000\nend_header\n")),
                "obj_info num_cols 100000 x num_rows 100000 is more than the 100 points");
  std::string cut = readAll(ply);
  expectRefused(dir.write("pcut.ply", cut.substr(0, cut.size() - 200)), "the binary data ends in element");
}

TEST(CloudFilesMalformed, UnknownFieldTypes) {
  TempDir dir;
  std::string body = "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  expectRefused(dir.write("t.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F X F\nCOUNT 1 1 1\n" + body),
                "line 3: TYPE of field 'y' is 'X', not F, U or I");
  expectRefused(dir.write("s.pcd", "FIELDS x y z\nSIZE 4 3 4\nTYPE F F F\nCOUNT 1 1 1\n" + body),
                "line 2: SIZE of field 'y' is '3', not 1, 2, 4 or 8");
  expectRefused(dir.write("o.pcd", "FIELDS x y z\nTYPE F F F\nSIZE 4 4 4\n" + body), "line 2: TYPE comes before SIZE");
  expectRefused(dir.write("c.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\n" + body),
                "line 4: COUNT of field 'y' is '0'");
  expectRefused(dir.write("d.pcd", std::string(kXyzHeader) + "WIDTH 1\nPOINTS 1\nDATA text\n1 2 3\n"),
                "line 8: DATA is 'text'");
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n";
  expectRefused(dir.write("q.ply", ply + "property quad y\nproperty float z\nend_header\n1 2 3\n"),
                "line 5: unknown property type 'quad'");
  expectRefused(dir.write("l.ply", ply + "property float y\nproperty float z\nproperty list float int idx\nend_header\n"),
                "line 7: unknown list count type 'float'");
  expectRefused(dir.write("f.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
                "line 2: format 'binary_middle_endian'");
}

TEST(CloudFilesMalformed, AsciiDataThatIsNoNumberOrMisses) {
  TempDir dir;
  std::string head = std::string(kXyzHeader) + "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n";
  expectRefused(dir.write("blank.pcd", head + "1 2 3\n   \n4 5 6\n7 8 9\n"), "line 11: expected 3 values, got 0");
  expectRefused(dir.write("four.pcd", head + "1 2 3\n4 5 6 7\n7 8 9\n"), "line 11: expected 3 values, got 4");
  expectRefused(dir.write("x.pcd", head + "1 2 3\n4 5 6\n7 8 0x\n"), "line 12: '0x' in field 'z' is not a number");
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  expectRefused(dir.write("c.ply", ply + "0 0 0 1 2 3\n0 0 0 1.5 2 3\n"),
                "line 12: '1.5' in property 'red' is not an integer");
  expectRefused(dir.write("e.ply", ply + "0 0 0 1 2 3\n\n0 0 0 1 2 3\n"), "line 12: an empty line");
}

TEST(CloudFilesMalformed, LayoutsPclWouldMisread) {
  TempDir dir;
  std::string xyz = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  expectRefused(dir.write("bgr.ply", xyz + "property uchar blue\nproperty uchar green\nproperty uchar red\n"
                                           "end_header\n0 0 0 1 2 3\n"),
                "must be red green blue, one after the other");
  std::string listed = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                       "property list uchar float w\nend_header\n0 0 0 2 1 1\n0 0 0 3 1 1 1\n";
  expectRefused(dir.write("list.ply", listed), "has 2 values in the first vertex and 3 in another");
  expectRefused(dir.write("twice.pcd", "FIELDS x y z\nPOINTS 1\nFIELDS x y z\nVIEWPOINT 0 0 0\n"),
                "line 4: VIEWPOINT needs 7 numbers");
  expectRefused(dir.write("nopoints.pcd", std::string(kXyzHeader) + "WIDTH 1\nDATA ascii\n1 2 3\n"),
                "the header has no POINTS");
}

TEST(CloudFilesMalformed, RandomlyDamagedFilesLoadOrFailCleanly) {
  // Files of every form with bytes changed, lines dropped or the end cut, 150 of each from a
  // fixed seed: each one loads or fails with an Error that names it; none may crash, hang or
  // allocate without bound.
  TempDir dir;
  PointCloud pc = randomCloud(40, 31);
  pc.width = 8;
  pc.height = 5;
  std::vector<std::string> originals;
  for (const char* name : {"a.pcd", "b.pcd", "c.pcd", "a.ply", "b.ply"}) {
    std::string path = dir.file(name);
    std::string n = name;
    int rc = n == "a.pcd"   ? pcl::io::savePCDFileASCII(path, pc)
             : n == "b.pcd" ? pcl::io::savePCDFileBinary(path, pc)
             : n == "c.pcd" ? pcl::io::savePCDFileBinaryCompressed(path, pc)
                            : pcl::io::savePLYFile(path, pc, n == "b.ply");
    ASSERT_EQ(rc, 0);
    originals.push_back(path);
  }
  std::mt19937 g(7);
  int loaded = 0, refused = 0;
  long before = peakKiB();
  for (const auto& original : originals) {
    const std::string bytes = readAll(original);
    const std::size_t header = bytes.find(original.ends_with(".ply") ? "end_header\n" : "DATA ") + 12;
    for (int k = 0; k < 150; ++k) {
      std::string damaged = bytes;
      std::uniform_int_distribution<int> kind(0, 3);
      switch (kind(g)) {
        case 0:  // a few bytes of the header replaced by digits, letters or blanks
          for (int j = 0; j < 3; ++j) {
            std::uniform_int_distribution<std::size_t> at(0, std::min(header, damaged.size()) - 1);
            static const char kChars[] = "0123456789 9xF-\n.";
            damaged[at(g)] = kChars[std::uniform_int_distribution<int>(0, sizeof kChars - 2)(g)];
          }
          break;
        case 1:  // any bytes changed
          for (int j = 0; j < 8; ++j)
            damaged[std::uniform_int_distribution<std::size_t>(0, damaged.size() - 1)(g)] =
                static_cast<char>(std::uniform_int_distribution<int>(0, 255)(g));
          break;
        case 2:  // cut anywhere
          damaged.resize(std::uniform_int_distribution<std::size_t>(0, damaged.size() - 1)(g));
          break;
        default: {  // a line dropped
          std::size_t at = std::uniform_int_distribution<std::size_t>(0, damaged.size() - 1)(g);
          std::size_t start = damaged.rfind('\n', at);
          std::size_t end = damaged.find('\n', at);
          start = start == std::string::npos ? 0 : start + 1;
          if (end != std::string::npos) damaged.erase(start, end + 1 - start);
        }
      }
      std::string path = dir.write("damaged" + std::to_string(k) + original.substr(original.size() - 4), damaged);
      Harness h("PointCloud/LoadCloud");
      h.set("path", path);
      if (h.run()) {
        ++loaded;
        EXPECT_LE(h.out<PointCloud>("cloud").size(), 40u) << path;
      } else {
        ++refused;
        EXPECT_TRUE(contains(h.error(), path)) << h.error();
      }
    }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(loaded, 20);
  EXPECT_LT(peakKiB() - before, 200 * 1024);
}
