// nets/table-objects.inet: the objects it finds on the synthetic table against the scene's
// ground truth, and against the same pipeline written by hand with PCL.
//
// Ground truth. A camera sees only the faces of a box that look towards it, so the centroid of
// a box's points is not the box's centre: it is pulled towards the camera and up (the top face
// is always seen, the bottom never), here by 25 to 40 mm. The test therefore computes from the
// true box geometry alone (its own ray casting, no noise, its own voxel averaging) the centroid
// of what the camera sees of each box on the net's 5 mm grid, above the plane cut (the points
// within 'distance' of the table go with the table); see seenCentroids().
// Without depth noise the net's cluster centroid must equal it within 1 mm (measured: below
// 0.5 mm, most below 1e-5 mm). With the net's 1 mm noise, within 12 mm (measured on seeds 1 to
// 5: 1.6 to 11.2 mm): the noise moves points across voxel boundaries, so a face parallel to the
// grid (the top) is spread over two layers of voxels and weighs up to twice as much, which
// pulls the centroid towards the top face; it also moves points across the plane cut.
// The upright boxes must match the true boxes: centre in x, y within 5 mm, the two horizontal
// sizes within 8 mm (a voxel's centroid lies up to half a leaf inside the surface) and the top
// within 6 mm of the true height: the top is the highest voxel centroid, an extreme of a few
// hundred noisy values (1 mm noise, averaged over the few points of a voxel), which lies some
// 3 sigma above the mean.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "HandWrittenTablePipeline.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"

using namespace inet;
using namespace inet::test;

namespace {

struct TrueBox {
  Eigen::Vector3d centre, size;
  double yaw;
  Eigen::Isometry3d toWorld() const {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation() = centre;
    return p;
  }
};

// Where the ray o + t d (t > 0) enters the box, or +inf.
double rayHits(const TrueBox& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  Eigen::Isometry3d inv = box.toWorld().inverse();
  Eigen::Vector3d lo = inv * o, ld = inv.linear() * d;
  Eigen::AlignedBox3d ab(-box.size / 2, box.size / 2);
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ld[k]) < 1e-15) {
      if (lo[k] < ab.min()[k] || lo[k] > ab.max()[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (ab.min()[k] - lo[k]) / ld[k], tb = (ab.max()[k] - lo[k]) / ld[k];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 < t1 ? t0 : std::numeric_limits<double>::infinity();
}

// What the net should see of each box, from the true geometry alone: every pixel's ray is cast
// against the true boxes (exact, no noise); the hits on box i are averaged per voxel of the
// net's grid (cells floor(p / leaf), as a voxel grid anchors them); the voxels above the plane
// cut are kept, and their centroids averaged.
std::vector<Eigen::Vector3d> seenCentroids(const std::vector<TrueBox>& boxes, const CameraModel& cam, double leaf,
                                           double zCut, std::vector<std::size_t>& voxels) {
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
  };
  std::vector<std::map<std::array<long, 3>, Cell>> grids(boxes.size());
  const Eigen::Vector3d C = cam.pose.translation();
  for (int v = 0; v < cam.imageSize.height; ++v)
    for (int u = 0; u < cam.imageSize.width; ++u) {
      Eigen::Vector3d d = cam.pose.linear() * Eigen::Vector3d((u - cam.K(0, 2)) / cam.K(0, 0), (v - cam.K(1, 2)) / cam.K(1, 1), 1);
      double best = std::numeric_limits<double>::infinity();
      std::size_t hit = boxes.size();
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        double t = rayHits(boxes[i], C, d);
        if (t < best) best = t, hit = i;
      }
      if (hit == boxes.size()) continue;
      Eigen::Vector3d p = C + best * d;
      std::array<long, 3> key{};
      for (int k = 0; k < 3; ++k) key[static_cast<std::size_t>(k)] = static_cast<long>(std::floor(p[k] / leaf));
      auto& cell = grids[hit][key];
      cell.sum += p;
      ++cell.n;
    }
  std::vector<Eigen::Vector3d> out;
  voxels.clear();
  for (const auto& g : grids) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (const auto& [key, cell] : g) {
      Eigen::Vector3d c = cell.sum / cell.n;
      if (c.z() <= zCut) continue;
      sum += c;
      ++n;
    }
    out.push_back(n ? Eigen::Vector3d(sum / static_cast<double>(n)) : Eigen::Vector3d::Zero());
    voxels.push_back(n);
  }
  return out;
}

double angleMod180(double a) {
  a = std::fmod(a, M_PI);
  if (a < 0) a += M_PI;
  return std::min(a, M_PI - a);
}

}  // namespace

struct SceneCase {
  int seed;
  double noise;      // depth noise of the scene, metres
  double tolerance;  // of the cluster centroid against the seen centroid, metres
};

// The net as shipped (seed 1, 1 mm noise), other scenes of the same kind, and all without noise.
class TableObjectsScenes : public ::testing::TestWithParam<SceneCase> {};

TEST_P(TableObjectsScenes, FindsTheBoxesAtTheirVisibleCentroids) {
  auto net = loadNet(sourceDir() + "/nets/table-objects.inet");
  const SceneCase sc = GetParam();
  net->blockByName("scene")->setParam("seed", std::int64_t{sc.seed});
  net->blockByName("scene")->setParam("noise", sc.noise);
  Executor ex(*net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.problems) << allProblems(r.failures);

  const Block& scene = *net->blockByName("scene");
  const cv::Mat& truth = scene.output("boxes").get<cv::Mat>();
  const auto& cam = scene.output("camera").get<CameraModel>();
  ASSERT_EQ(truth.rows, 3);
  std::vector<TrueBox> boxes;
  for (int i = 0; i < truth.rows; ++i)
    boxes.push_back({{truth.at<double>(i, 0), truth.at<double>(i, 1), truth.at<double>(i, 2)},
                     {truth.at<double>(i, 3), truth.at<double>(i, 4), truth.at<double>(i, 5)},
                     truth.at<double>(i, 6)});

  EXPECT_EQ(number(*net->blockByName("objects"), "count"), 3.0);
  const cv::Mat& centroids = net->blockByName("boxes")->output("centroids").get<cv::Mat>();
  const cv::Mat& obb = net->blockByName("boxes")->output("boxes").get<cv::Mat>();
  ASSERT_EQ(centroids.rows, 3);
  const double zCut = net->blockByName("table")->param<double>("distance");
  std::vector<std::size_t> voxels;
  std::vector<Eigen::Vector3d> seen =
      seenCentroids(boxes, cam, net->blockByName("downsample")->param<double>("leaf"), zCut, voxels);

  std::vector<bool> used(3, false);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const TrueBox& b = boxes[i];
    // The cluster nearest to the box's true centre in x, y.
    int best = -1;
    double bestD = 1e9;
    for (int k = 0; k < 3; ++k) {
      double d = std::hypot(centroids.at<double>(k, 0) - b.centre.x(), centroids.at<double>(k, 1) - b.centre.y());
      if (!used[static_cast<std::size_t>(k)] && d < bestD) best = k, bestD = d;
    }
    ASSERT_GE(best, 0);
    used[static_cast<std::size_t>(best)] = true;
    Eigen::Vector3d got(centroids.at<double>(best, 0), centroids.at<double>(best, 1), centroids.at<double>(best, 2));
    const Eigen::Vector3d& visible = seen[i];
    ASSERT_GT(voxels[i], 100u) << "box " << i << " is seen";
    double err = (got - visible).norm(), bias = (got - b.centre).norm();
    std::cout << "box " << i << ": cluster centroid " << got.transpose() << ", seen centroid "
              << visible.transpose() << " (error " << err * 1000 << " mm), solid centre " << b.centre.transpose()
              << " (offset " << bias * 1000 << " mm)\n";
    EXPECT_LT(err, sc.tolerance) << "box " << i;
    EXPECT_LT(bias, 0.5 * b.size.norm()) << "box " << i << ": the centroid lies inside the box's bounding sphere";

    // The upright box: footprint centre, horizontal sizes, top height and orientation.
    Eigen::Vector3d c(obb.at<double>(best, 0), obb.at<double>(best, 1), obb.at<double>(best, 2));
    double top = c.z() + obb.at<double>(best, 5) / 2;
    double big = std::max(b.size.x(), b.size.y()), small = std::min(b.size.x(), b.size.y());
    std::cout << "        upright box centre " << c.transpose() << " size " << obb.at<double>(best, 3) << " "
              << obb.at<double>(best, 4) << " top " << top << "; true " << big << " " << small << " top " << b.size.z()
              << "\n";
    EXPECT_LT(std::hypot(c.x() - b.centre.x(), c.y() - b.centre.y()), 0.005) << "box " << i;
    EXPECT_NEAR(obb.at<double>(best, 3), big, 0.008) << "box " << i;
    EXPECT_NEAR(obb.at<double>(best, 4), small, 0.008) << "box " << i;
    EXPECT_NEAR(top, b.size.z(), 0.006) << "box " << i;
    if (big - small > 0.015) {
      double longAxis = std::atan2(obb.at<double>(best, 9), obb.at<double>(best, 6));  // column 0 of the rotation
      double trueLong = b.size.x() >= b.size.y() ? b.yaw : b.yaw + M_PI / 2;
      EXPECT_LT(angleMod180(longAxis - trueLong), 5 * M_PI / 180) << "box " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TableObjectsNet, TableObjectsScenes,
                         ::testing::Values(SceneCase{1, 0.001, 0.012}, SceneCase{2, 0.001, 0.012}, SceneCase{3, 0.001, 0.012},
                                           SceneCase{4, 0.001, 0.012}, SceneCase{5, 0.001, 0.012}, SceneCase{1, 0, 0.001},
                                           SceneCase{2, 0, 0.001}, SceneCase{3, 0, 0.001}, SceneCase{4, 0, 0.001},
                                           SceneCase{5, 0, 0.001}),
                         [](const ::testing::TestParamInfo<SceneCase>& p) {
                           return "Seed" + std::to_string(p.param.seed) + (p.param.noise > 0 ? "Noisy" : "Exact");
                         });

TEST(TableObjectsNet, EqualsTheHandWrittenPclPipeline) {
  auto net = loadNet(sourceDir() + "/nets/table-objects.inet");
  Executor ex(*net, {});
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  const Block& scene = *net->blockByName("scene");
  TableResult ref = handWrittenTablePipeline(scene.output("depth").get<cv::Mat>(), scene.output("image").get<cv::Mat>(),
                                             scene.output("camera").get<CameraModel>());
  EXPECT_EQ(number(*net->blockByName("downsample"), "points"), static_cast<double>(ref.voxels));
  EXPECT_EQ(number(*net->blockByName("table"), "inlierCount"), static_cast<double>(ref.planeInliers));
  const cv::Mat& centroids = net->blockByName("boxes")->output("centroids").get<cv::Mat>();
  ASSERT_EQ(static_cast<std::size_t>(centroids.rows), ref.centroids.size());
  for (int k = 0; k < centroids.rows; ++k)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(centroids.at<double>(k, j), ref.centroids[static_cast<std::size_t>(k)][j], 1e-9);
  const cv::Mat& boxes = net->blockByName("boxes")->output("boxes").get<cv::Mat>();
  for (int k = 0; k < boxes.rows; ++k) {
    const cv::RotatedRect& f = ref.footprints[static_cast<std::size_t>(k)];
    EXPECT_NEAR(boxes.at<double>(k, 0), f.center.x, 1e-6);
    EXPECT_NEAR(boxes.at<double>(k, 1), f.center.y, 1e-6);
    EXPECT_NEAR(boxes.at<double>(k, 3), std::max(f.size.width, f.size.height), 1e-6);
    EXPECT_NEAR(boxes.at<double>(k, 4), std::min(f.size.width, f.size.height), 1e-6);
    EXPECT_NEAR(boxes.at<double>(k, 5), ref.heights[static_cast<std::size_t>(k)][1] - ref.heights[static_cast<std::size_t>(k)][0], 1e-6);
  }
}

TEST(TableObjectsNet, RunsWithInetRun) {
  TempDir dir;
  std::string cmd = std::string(INET_RUN) + " " + sourceDir() + "/nets/table-objects.inet --frames 3 --print objects.count > " +
                    dir.file("out.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir.file("out.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_TRUE(contains(text, "objects.count = 3")) << text;
}
