#pragma once
// Helpers of the cloud file tests: the LoadCloud and SaveCloud blocks run alone, random clouds
// and point-for-point comparison.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "BlockHarness.h"
#include "CloudCommon.h"
#include "TestUtil.h"

namespace inet::test {

inline PointCloud randomCloud(std::size_t n, unsigned seed) {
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

inline void expectSame(const PointCloud& a, const PointCloud& b, bool colour = true) {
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

/// Runs PointCloud/SaveCloud on `pc`.
inline void save(const PointCloud& pc, const std::string& path, bool binary, bool compressed = false) {
  Harness h("PointCloud/SaveCloud");
  h.set("path", path).set("binary", binary).set("compressed", compressed).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::string>("path"), path);
}

/// Runs PointCloud/LoadCloud on `path`; the cloud it read (empty when it failed).
inline PointCloud load(const std::string& path) {
  Harness h("PointCloud/LoadCloud");
  h.set("path", path);
  EXPECT_TRUE(h.run()) << h.error();
  if (!h.output("cloud")) return {};
  EXPECT_EQ(h.number("points"), static_cast<double>(h.out<PointCloud>("cloud").size()));
  return h.out<PointCloud>("cloud");
}

/// Runs PointCloud/LoadCloud on `path`, expecting it to fail; its message.
inline std::string loadError(const std::string& path) {
  Harness h("PointCloud/LoadCloud");
  h.set("path", path);
  EXPECT_FALSE(h.run()) << path << " loaded";
  return h.error();
}

}  // namespace inet::test
