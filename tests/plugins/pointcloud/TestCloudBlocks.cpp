// Each point cloud block against the same plain PCL calls on the same cloud, and against known
// geometry where there is one; and the bad inputs every block must refuse with a clear message.

#include <gtest/gtest.h>
#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/common/transforms.h>
#include <pcl/features/moment_of_inertia_estimation.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <random>

#include "BlockHarness.h"
#include "CloudCommon.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"

using namespace inet;
using namespace inet::test;
using inet::Clouds;

namespace {

pcl::PointXYZRGB pt(double x, double y, double z) {
  pcl::PointXYZRGB p;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.z = static_cast<float>(z);
  p.r = 200;
  p.g = 100;
  p.b = 50;
  return p;
}

// Points in a cube of edge `edge` at `c`, uniformly, plus `outliers` points spread widely.
PointCloud blob(Eigen::Vector3d c, double edge, int n, unsigned seed, int outliers = 0) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5), far(-3, 3);
  PointCloud pc;
  for (int i = 0; i < n; ++i) pc.push_back(pt(c.x() + edge * u(g), c.y() + edge * u(g), c.z() + edge * u(g)));
  for (int i = 0; i < outliers; ++i) pc.push_back(pt(far(g), far(g), far(g)));
  return pc;
}

// A tilted plane z = 0.2 x - 0.1 y + 0.5 sampled on a grid, with Gaussian noise, plus clutter.
PointCloud planeScene(double noise, int clutter) {
  std::mt19937 g(11);
  std::normal_distribution<double> nz(0, noise);
  std::uniform_real_distribution<double> u(-1, 1);
  PointCloud pc;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      double x = -0.6 + 0.02 * i, y = -0.6 + 0.02 * j;
      pc.push_back(pt(x, y, 0.2 * x - 0.1 * y + 0.5 + nz(g)));
    }
  for (int i = 0; i < clutter; ++i) pc.push_back(pt(u(g), u(g), 1.0 + u(g) * 0.3));
  return pc;
}

PointCloud::ConstPtr view(const PointCloud& c) { return PointCloud::ConstPtr(&c, [](const PointCloud*) {}); }

void expectSamePoints(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << i;
    ASSERT_EQ(a[i].y, b[i].y) << i;
    ASSERT_EQ(a[i].z, b[i].z) << i;
    ASSERT_EQ(a[i].rgba, b[i].rgba) << i;
  }
}

PointCloud allNaN(int n) {
  PointCloud pc;
  for (int i = 0; i < n; ++i) pc.push_back(pt(NAN, NAN, NAN));
  pc.is_dense = false;
  return pc;
}

}  // namespace

TEST(CloudBlocks, PassThroughEqualsPcl) {
  PointCloud pc = blob({0, 0, 1}, 1.0, 5000, 1);
  pc[7].x = NAN;
  pc.is_dense = false;
  for (bool negative : {false, true}) {
    Harness h("PointCloud/PassThrough");
    h.set("field", std::string("y")).set("min", -0.1).set("max", 0.2).set("negative", negative).input("cloud", pc);
    ASSERT_TRUE(h.run()) << h.error();
    pcl::PassThrough<pcl::PointXYZRGB> f;
    f.setInputCloud(view(pc));
    f.setFilterFieldName("y");
    f.setFilterLimits(-0.1f, 0.2f);
    f.setNegative(negative);
    PointCloud ref;
    f.filter(ref);
    expectSamePoints(h.out<PointCloud>("cloud"), ref);
    EXPECT_EQ(h.number("points"), static_cast<double>(ref.size()));
    // Ground truth: uniform in [-0.5, 0.5] -> 30 % of the points in [-0.1, 0.2].
    double frac = static_cast<double>(ref.size()) / 4999.0;
    EXPECT_NEAR(negative ? 1 - frac : frac, 0.3, 0.03);
  }
}

TEST(CloudBlocks, CropBoxEqualsPcl) {
  PointCloud pc = blob({0, 0, 0}, 2.0, 4000, 2);
  Harness h("PointCloud/CropBox");
  h.set("minX", -0.5).set("maxX", 0.5).set("minY", -0.2).set("maxY", 0.8).set("minZ", -1.0).set("maxZ", 0.0).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  pcl::CropBox<pcl::PointXYZRGB> f;
  f.setInputCloud(view(pc));
  f.setMin(Eigen::Vector4f(-0.5f, -0.2f, -1.f, 1.f));
  f.setMax(Eigen::Vector4f(0.5f, 0.8f, 0.f, 1.f));
  PointCloud ref;
  f.filter(ref);
  expectSamePoints(h.out<PointCloud>("cloud"), ref);
  for (const auto& p : ref.points) EXPECT_TRUE(p.x >= -0.5f && p.x <= 0.5f && p.y >= -0.2f && p.y <= 0.8f && p.z <= 0.f);
  Harness bad("PointCloud/CropBox");
  bad.set("minX", 1.0).set("maxX", 0.0).input("cloud", pc);
  EXPECT_FALSE(bad.run());
  EXPECT_TRUE(contains(bad.error(), "'minX' is larger than 'maxX'")) << bad.error();
}

TEST(CloudBlocks, VoxelGridEqualsPcl) {
  PointCloud pc = blob({0.3, -0.2, 1}, 0.5, 20000, 3);
  Harness h("PointCloud/VoxelGrid");
  h.set("leaf", 0.05).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  pcl::VoxelGrid<pcl::PointXYZRGB> f;
  f.setInputCloud(view(pc));
  f.setLeafSize(0.05f, 0.05f, 0.05f);
  PointCloud ref;
  f.filter(ref);
  expectSamePoints(h.out<PointCloud>("cloud"), ref);
  // 0.5 m / 0.05 m = 10 voxels a side, 20 points each on average: (10..11)^3 occupied voxels.
  EXPECT_GE(ref.size(), 1000u);
  EXPECT_LE(ref.size(), 1331u);

  Harness tiny("PointCloud/VoxelGrid");
  PointCloud wide = blob({0, 0, 0}, 1000.0, 100, 3);
  tiny.set("leaf", 1e-5).input("cloud", wide);
  EXPECT_FALSE(tiny.run());
  EXPECT_TRUE(contains(tiny.error(), "'leaf'") && contains(tiny.error(), "2^31")) << tiny.error();
}

TEST(CloudBlocks, OutlierRemovalEqualsPcl) {
  PointCloud pc = blob({0, 0, 1}, 0.3, 3000, 4, 60);
  {
    Harness h("PointCloud/StatisticalOutlierRemoval");
    h.set("meanK", 16).set("stddev", 1.5).input("cloud", pc);
    ASSERT_TRUE(h.run()) << h.error();
    pcl::StatisticalOutlierRemoval<pcl::PointXYZRGB> f;
    f.setInputCloud(view(pc));
    f.setMeanK(16);
    f.setStddevMulThresh(1.5);
    PointCloud ref;
    f.filter(ref);
    expectSamePoints(h.out<PointCloud>("cloud"), ref);
    EXPECT_EQ(h.number("removed"), static_cast<double>(pc.size() - ref.size()));
    // The 60 far points are the outliers: nearly all go, nearly all of the blob stays.
    EXPECT_GE(pc.size() - ref.size(), 55u);
  }
  {
    Harness h("PointCloud/RadiusOutlierRemoval");
    h.set("radius", 0.05).set("minNeighbors", 4).input("cloud", pc);
    ASSERT_TRUE(h.run()) << h.error();
    pcl::RadiusOutlierRemoval<pcl::PointXYZRGB> f;
    f.setInputCloud(view(pc));
    f.setRadiusSearch(0.05);
    f.setMinNeighborsInRadius(4);
    PointCloud ref;
    f.filter(ref);
    expectSamePoints(h.out<PointCloud>("cloud"), ref);
    EXPECT_EQ(h.number("removed"), 60.0) << "exactly the isolated far points";
  }
}

TEST(CloudBlocks, NormalsEqualPclAndThePlane) {
  PointCloud pc = planeScene(0.0, 0);
  Harness h("PointCloud/Normals");
  h.set("neighbours", std::string("k")).set("k", 12).set("viewZ", 10.0).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  pcl::NormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
  ne.setInputCloud(view(pc));
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>());
  ne.setKSearch(12);
  ne.setViewPoint(0, 0, 10);
  pcl::PointCloud<pcl::Normal> ref;
  ne.compute(ref);
  const cv::Mat& m = h.out<cv::Mat>("normals");
  ASSERT_EQ(m.rows, static_cast<int>(ref.size()));
  ASSERT_EQ(m.cols, 4);
  Eigen::Vector3d truth = Eigen::Vector3d(-0.2, 0.1, 1).normalized();
  for (int r = 0; r < m.rows; ++r) {
    const auto& n = ref[static_cast<std::size_t>(r)];
    ASSERT_EQ(m.at<float>(r, 0), n.normal_x);
    ASSERT_EQ(m.at<float>(r, 1), n.normal_y);
    ASSERT_EQ(m.at<float>(r, 2), n.normal_z);
    ASSERT_EQ(m.at<float>(r, 3), n.curvature);
    Eigen::Vector3d got(m.at<float>(r, 0), m.at<float>(r, 1), m.at<float>(r, 2));
    ASSERT_NEAR(got.dot(truth), 1.0, 1e-5) << "row " << r << ": the exact plane's normal, facing the viewpoint";
  }
}

TEST(CloudBlocks, NormalsWithinARadiusEqualPcl) {
  PointCloud pc = blob({0, 0, 1}, 0.2, 2000, 8);
  Harness h("PointCloud/Normals");
  h.set("radius", 0.03).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  pcl::NormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
  ne.setInputCloud(view(pc));
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>());
  ne.setRadiusSearch(0.03);
  pcl::PointCloud<pcl::Normal> ref;
  ne.compute(ref);
  const cv::Mat& m = h.out<cv::Mat>("normals");
  ASSERT_EQ(m.rows, static_cast<int>(ref.size()));
  for (int r = 0; r < m.rows; ++r) {
    const auto& n = ref[static_cast<std::size_t>(r)];
    if (std::isnan(n.normal_x)) {
      ASSERT_TRUE(std::isnan(m.at<float>(r, 0))) << r;
      continue;
    }
    ASSERT_EQ(m.at<float>(r, 0), n.normal_x) << r;
    ASSERT_EQ(m.at<float>(r, 2), n.normal_z) << r;
    ASSERT_EQ(m.at<float>(r, 3), n.curvature) << r;
  }
  expectSamePoints(h.out<PointCloud>("cloud"), pc);
}

TEST(CloudBlocks, CloudInfoEqualsPcl) {
  PointCloud pc = blob({1, -2, 3}, 0.5, 300, 12);
  pc[4].z = NAN;
  pc.is_dense = false;
  Harness h("PointCloud/CloudInfo");
  h.input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("points"), 300.0);
  EXPECT_EQ(h.number("finite"), 299.0);
  pcl::PointXYZRGB lo, hi;
  pcl::getMinMax3D(pc, lo, hi);  // skips NaN points of a non-dense cloud
  const auto& b = h.out<Numbers>("bounds");
  ASSERT_EQ(b.size(), 6u);
  EXPECT_EQ(b[0], lo.x);
  EXPECT_EQ(b[2], lo.z);
  EXPECT_EQ(b[4], hi.y);
  EXPECT_EQ(b[5], hi.z);
  EXPECT_GE(b[0], 0.75);
  EXPECT_LE(b[3], 1.25);
}

TEST(CloudBlocks, SegmentPlaneEqualsPclAndFindsThePlane) {
  PointCloud pc = planeScene(0.002, 800);
  Harness h("PointCloud/SegmentPlane");
  h.set("distance", 0.008).set("maxIterations", 500).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  pcl::SACSegmentation<pcl::PointXYZRGB> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.008);
  seg.setMaxIterations(500);
  seg.setInputCloud(view(pc));
  pcl::PointIndices::Ptr inl(new pcl::PointIndices);
  pcl::ModelCoefficients co;
  seg.segment(*inl, co);
  const auto& got = h.out<Numbers>("coefficients");
  ASSERT_EQ(got.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(got[static_cast<std::size_t>(k)], co.values[static_cast<std::size_t>(k)]);
  EXPECT_EQ(h.number("inlierCount"), static_cast<double>(inl->indices.size()));
  EXPECT_EQ(h.out<PointCloud>("inliers").size() + h.out<PointCloud>("remaining").size(), pc.size());
  pcl::ExtractIndices<pcl::PointXYZRGB> ex;
  ex.setInputCloud(view(pc));
  ex.setIndices(inl);
  PointCloud on;
  ex.filter(on);
  expectSamePoints(h.out<PointCloud>("inliers"), on);
  // Ground truth: 0.2 x - 0.1 y - z + 0.5 = 0, normalised; all 3600 plane samples lie within 4 sigma.
  Eigen::Vector4d truth(0.2, -0.1, -1, 0.5);
  truth /= truth.head<3>().norm();
  Eigen::Vector4d g(got[0], got[1], got[2], got[3]);
  if (g.dot(truth) < 0) g = -g;
  EXPECT_LT((g - truth).norm(), 0.005) << g.transpose();
  EXPECT_GE(inl->indices.size(), 3590u);
  EXPECT_LE(inl->indices.size(), 3650u);
}

TEST(CloudBlocks, EuclideanClustersEqualPclAndTheBlobs) {
  PointCloud a = blob({0, 0, 1}, 0.1, 400, 1), b = blob({0.5, 0, 1}, 0.1, 300, 2), c = blob({0, 0.5, 1.2}, 0.1, 200, 3);
  PointCloud pc = a;
  pc += c;
  pc += b;
  pc.push_back(pt(2, 2, 2));  // one lone point: below minSize
  Harness h("PointCloud/EuclideanClusters");
  h.set("tolerance", 0.03).set("minSize", 10).input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>();
  tree->setInputCloud(view(pc));
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(0.03);
  ec.setMinClusterSize(10);
  ec.setMaxClusterSize(10000000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(view(pc));
  std::vector<pcl::PointIndices> ref;
  ec.extract(ref);
  const auto& got = h.out<Clouds>("clusters");
  ASSERT_EQ(got.size(), ref.size());
  ASSERT_EQ(h.number("count"), 3.0);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    PointCloud r;
    pcl::copyPointCloud(pc, ref[i], r);
    expectSamePoints(got[i], r);
  }
  EXPECT_EQ(got[0].size(), 400u);
  EXPECT_EQ(got[1].size(), 300u);
  EXPECT_EQ(got[2].size(), 200u);

  Harness sel("PointCloud/SelectCluster");
  sel.set("index", 1).input("clusters", got);
  ASSERT_TRUE(sel.run()) << sel.error();
  expectSamePoints(sel.out<PointCloud>("cloud"), got[1]);
  Harness out("PointCloud/SelectCluster");
  out.set("index", 3).input("clusters", got);
  EXPECT_FALSE(out.run());
  EXPECT_TRUE(contains(out.error(), "'index' = 3 is out of range") && contains(out.error(), "has 3 clouds")) << out.error();
}

TEST(CloudBlocks, ClusterBoxMeasuresARotatedBox) {
  // The surface of a 0.3 x 0.2 x 0.1 m box rotated 30 degrees about z, centred at (1, 2, 0.05).
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(1, 2, 0.05);
  const double s[3] = {0.3, 0.2, 0.1};
  PointCloud pc;
  for (int face = 0; face < 6; ++face) {
    int ax = face / 2, a = (ax + 1) % 3, b = (ax + 2) % 3;
    for (int i = 0; i <= 30; ++i)
      for (int j = 0; j <= 30; ++j) {
        Eigen::Vector3d q;
        q[ax] = (face % 2 ? 0.5 : -0.5) * s[ax];
        q[a] = (i / 30.0 - 0.5) * s[a];
        q[b] = (j / 30.0 - 0.5) * s[b];
        Eigen::Vector3d w = pose * q;
        pc.push_back(pt(w.x(), w.y(), w.z()));
      }
  }
  Harness h("PointCloud/ClusterBox");
  h.input("cloud", pc);
  ASSERT_TRUE(h.run()) << h.error();
  Eigen::Vector4d c = Eigen::Vector4d::Zero();
  pcl::compute3DCentroid(pc, c);
  const auto& cen = h.out<Numbers>("centroid");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(cen[static_cast<std::size_t>(k)], c[k], 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(cen[static_cast<std::size_t>(k)], pose.translation()[k], 1e-6);
  pcl::MomentOfInertiaEstimation<pcl::PointXYZRGB> moi;
  moi.setInputCloud(view(pc));
  moi.compute();
  pcl::PointXYZRGB lo, hi, pos;
  Eigen::Matrix3f rot;
  moi.getOBB(lo, hi, pos, rot);
  const auto& size = h.out<Numbers>("size");
  EXPECT_NEAR(size[0], hi.x - lo.x, 1e-6);
  EXPECT_NEAR(size[1], hi.y - lo.y, 1e-6);
  EXPECT_NEAR(size[2], hi.z - lo.z, 1e-6);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(size[static_cast<std::size_t>(k)], s[k], 1e-5) << k;
  const Pose& box = h.out<Pose>("pose");
  EXPECT_NEAR(std::abs(box.linear().col(0).dot(pose.linear().col(0))), 1.0, 1e-6) << "major axis = the 0.3 m side";
  EXPECT_NEAR((box.translation() - pose.translation()).norm(), 0, 1e-5);
  const Pose& grasp = h.out<Pose>("grasp");
  EXPECT_NEAR((grasp.translation() - Eigen::Vector3d(1, 2, 0.1)).norm(), 0, 1e-5) << "centre of the top face";
  EXPECT_NEAR(grasp.linear().col(2).dot(Eigen::Vector3d(0, 0, -1)), 1.0, 1e-6) << "approach downwards";
  EXPECT_NEAR(std::abs(grasp.linear().col(0).dot(pose.linear().col(1))), 1.0, 1e-6) << "close across the 0.2 m side";

  // Upright: the footprint rectangle (cv::minAreaRect) and the height range.
  Harness up("PointCloud/ClusterBox");
  up.set("method", std::string("upright")).input("cloud", pc);
  ASSERT_TRUE(up.run()) << up.error();
  const auto& us = up.out<Numbers>("size");
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(us[static_cast<std::size_t>(k)], s[k], 1e-4) << k;
  const Pose& ub = up.out<Pose>("pose");
  EXPECT_NEAR(std::abs(ub.linear().col(0).dot(pose.linear().col(0))), 1.0, 1e-6) << "x along the 0.3 m side";
  EXPECT_NEAR(ub.linear().col(2).z(), 1.0, 1e-12);
  EXPECT_NEAR((ub.translation() - pose.translation()).norm(), 0, 1e-4);
  EXPECT_NEAR((up.out<Pose>("grasp").translation() - Eigen::Vector3d(1, 2, 0.1)).norm(), 0, 1e-4);

  Harness many("PointCloud/ClusterBoxes");
  PointCloud shifted;
  pcl::transformPointCloud(pc, shifted, Eigen::Affine3d(Eigen::Translation3d(0, 0, 1)));
  many.input("clusters", Clouds{pc, shifted});
  ASSERT_TRUE(many.run()) << many.error();
  const cv::Mat& cs = many.out<cv::Mat>("centroids");
  const cv::Mat& bs = many.out<cv::Mat>("boxes");
  ASSERT_EQ(cs.rows, 2);
  ASSERT_EQ(bs.cols, 15);
  EXPECT_NEAR(cs.at<double>(1, 2), 1.05, 1e-6);
  EXPECT_NEAR(bs.at<double>(0, 3), 0.3, 1e-5);
  EXPECT_NEAR(bs.at<double>(1, 5), 0.1, 1e-5);
}

TEST(CloudBlocks, TransformEqualsPclAndInverts) {
  PointCloud pc = blob({0, 0, 1}, 0.5, 500, 6);
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(0.1, -0.4, 2);
  Harness h("PointCloud/TransformCloud");
  h.input("cloud", pc).input("pose", p);
  ASSERT_TRUE(h.run()) << h.error();
  PointCloud ref;
  pcl::transformPointCloud(pc, ref, Eigen::Affine3d(p.matrix()));
  expectSamePoints(h.out<PointCloud>("cloud"), ref);
  Harness back("PointCloud/TransformCloud");
  back.set("invert", true).input("cloud", h.out<PointCloud>("cloud")).input("pose", p);
  ASSERT_TRUE(back.run()) << back.error();
  const auto& b = back.out<PointCloud>("cloud");
  for (std::size_t i = 0; i < pc.size(); ++i) ASSERT_LT((b[i].getVector3fMap() - pc[i].getVector3fMap()).norm(), 1e-5f);
}

TEST(CloudBlocks, MergeConcatenatesInOrder) {
  PointCloud a = blob({0, 0, 0}, 1, 10, 1), b = blob({5, 0, 0}, 1, 20, 2), c = blob({9, 0, 0}, 1, 5, 3);
  Harness h("PointCloud/MergeClouds");
  h.set("count", 3).input("in0", a).input("in2", c);
  ASSERT_TRUE(h.run()) << h.error();
  PointCloud ref = a;
  ref += c;
  expectSamePoints(h.out<PointCloud>("cloud"), ref);
  EXPECT_EQ(h.number("points"), 15.0);
  EXPECT_EQ(h.block().inputs().size(), 3u);
}

TEST(CloudBlocks, CloudFromDepthBackProjectsExactly) {
  // A fronto-parallel wall at 2 m and a step at 1.5 m, seen by a 64 x 48 camera.
  CameraModel cam;
  cam.imageSize = cv::Size(64, 48);
  cam.K = cv::Matx33d(50, 0, 31.5, 0, 55, 23.5, 0, 0, 1);
  cam.pose = Pose::Identity();
  cam.pose.translation() = Eigen::Vector3d(1, 2, 3);
  cv::Mat depth(48, 64, CV_32F, cv::Scalar(2.0f));
  depth(cv::Rect(0, 0, 20, 48)).setTo(1.5f);
  depth.at<float>(10, 40) = 0;  // invalid
  depth.at<float>(11, 40) = NAN;
  cv::Mat colour(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  Harness h("PointCloud/CloudFromDepth");
  h.set("frame", std::string("camera")).input("depth", depth).input("camera", cam).input("color", colour);
  ASSERT_TRUE(h.run()) << h.error();
  const auto& pc = h.out<PointCloud>("cloud");
  ASSERT_EQ(pc.size(), 64u * 48u - 2u);
  EXPECT_EQ(h.number("points"), 64.0 * 48 - 2);
  // The first point is pixel (0, 0) at 1.5 m; ground truth from the pinhole formula.
  EXPECT_FLOAT_EQ(pc[0].x, static_cast<float>((0 - 31.5) * 1.5 / 50));
  EXPECT_FLOAT_EQ(pc[0].y, static_cast<float>((0 - 23.5) * 1.5 / 55));
  EXPECT_FLOAT_EQ(pc[0].z, 1.5f);
  EXPECT_EQ(int(pc[0].r), 30);
  EXPECT_EQ(int(pc[0].b), 10);
  // Every point projects back onto its pixel's ray (cv::projectPoints-style check).
  for (const auto& p : pc.points) {
    double u = 50 * p.x / p.z + 31.5, v = 55 * p.y / p.z + 23.5;
    ASSERT_NEAR(u, std::round(u), 1e-3);
    ASSERT_NEAR(v, std::round(v), 1e-3);
    ASSERT_FLOAT_EQ(p.z, u < 19.5 ? 1.5f : 2.0f);
  }

  // World frame: the same points moved by the pose; millimetres in CV_16U give the same.
  cv::Mat mm;
  depth.convertTo(mm, CV_16U, 1000.0);  // NaN becomes 0: invalid as well
  Harness w("PointCloud/CloudFromDepth");
  w.input("depth", mm).input("camera", cam);
  ASSERT_TRUE(w.run()) << w.error();
  const auto& pw = w.out<PointCloud>("cloud");
  ASSERT_EQ(pw.size(), pc.size());
  for (std::size_t i = 0; i < pc.size(); ++i) {
    Eigen::Vector3d e = cam.pose * pc[i].getVector3fMap().cast<double>();
    ASSERT_LT((pw[i].getVector3fMap().cast<double>() - e).norm(), 1e-5);
  }

  // Organized: one point per pixel, NaN where invalid.
  Harness o("PointCloud/CloudFromDepth");
  o.set("organized", true).input("depth", depth).input("camera", cam);
  ASSERT_TRUE(o.run()) << o.error();
  const auto& po = o.out<PointCloud>("cloud");
  EXPECT_EQ(po.width, 64u);
  EXPECT_EQ(po.height, 48u);
  EXPECT_TRUE(std::isnan(po.at(40, 10).z));
  EXPECT_FALSE(po.is_dense);
}

TEST(CloudBlocks, CloudFromDepthUndistortsLikeOpenCV) {
  CameraModel cam;
  cam.imageSize = cv::Size(40, 30);
  cam.K = cv::Matx33d(40, 0, 20, 0, 40, 15, 0, 0, 1);
  cam.distortion = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0.001, -0.002, 0);
  cv::Mat depth(30, 40, CV_32F, cv::Scalar(1.0f));
  Harness h("PointCloud/CloudFromDepth");
  h.set("frame", std::string("camera")).input("depth", depth).input("camera", cam);
  ASSERT_TRUE(h.run()) << h.error();
  const auto& pc = h.out<PointCloud>("cloud");
  ASSERT_EQ(pc.size(), 1200u);
  // Re-distorting each point with cv::projectPoints lands on its pixel.
  std::vector<cv::Point3d> obj;
  for (const auto& p : pc.points) obj.emplace_back(p.x, p.y, p.z);
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(cam.K), cam.distortion, img);
  for (int i = 0; i < 1200; ++i) {
    ASSERT_NEAR(img[static_cast<std::size_t>(i)].x, i % 40, 0.01) << i;
    ASSERT_NEAR(img[static_cast<std::size_t>(i)].y, i / 40, 0.01) << i;
  }
}

TEST(CloudBlocks, SyntheticSceneMatchesItsGeometry) {
  // No boxes, odd image size: the centre pixel's ray is the optical axis, which meets the
  // table's centre at H / cos(tilt).
  Harness h("PointCloud/SyntheticTableScene");
  h.set("boxes", 0).set("width", 161).set("height", 121).set("focal", 130.0).set("tilt", 40.0).set("cameraHeight", 0.9);
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& d = h.out<cv::Mat>("depth");
  ASSERT_EQ(d.type(), CV_32FC1);
  EXPECT_NEAR(d.at<float>(60, 80), 0.9 / std::cos(40 * M_PI / 180), 1e-6);
  const auto& cam = h.out<CameraModel>("camera");
  EXPECT_NEAR((cam.pose * Eigen::Vector3d(0, 0, 0.9 / std::cos(40 * M_PI / 180))).norm(), 0, 1e-9);

  // One box, camera looking straight down: the pixel above the box's centre sees its top face.
  Harness b("PointCloud/SyntheticTableScene");
  b.set("boxes", 1).set("seed", 7).set("tilt", 0.0).set("cameraHeight", 1.0);
  ASSERT_TRUE(b.run()) << b.error();
  const cv::Mat& truth = b.out<cv::Mat>("boxes");
  ASSERT_EQ(truth.rows, 1);
  double cx = truth.at<double>(0, 0), cy = truth.at<double>(0, 1), sz = truth.at<double>(0, 5);
  const auto& cb = b.out<CameraModel>("camera");
  Eigen::Vector3d top = cb.pose.inverse() * Eigen::Vector3d(cx, cy, sz);
  int u = static_cast<int>(std::lround(cb.K(0, 0) * top.x() / top.z() + cb.K(0, 2)));
  int v = static_cast<int>(std::lround(cb.K(1, 1) * top.y() / top.z() + cb.K(1, 2)));
  EXPECT_NEAR(b.out<cv::Mat>("depth").at<float>(v, u), 1.0 - sz, 1e-6);
  EXPECT_NEAR(b.out<cv::Mat>("centroids").at<double>(0, 2), sz / 2, 1e-12);
  EXPECT_EQ(b.out<cv::Mat>("image").type(), CV_8UC3);

  // Deterministic; noise has the requested spread.
  Harness n("PointCloud/SyntheticTableScene");
  n.set("boxes", 0).set("noise", 0.004).set("tilt", 0.0).set("tableSize", 20.0);
  ASSERT_TRUE(n.run()) << n.error();
  cv::Mat diff = n.out<cv::Mat>("depth") - 0.8f;
  cv::Scalar mean, sd;
  cv::meanStdDev(diff, mean, sd);
  EXPECT_NEAR(sd[0], 0.004, 0.0002);
  EXPECT_NEAR(mean[0], 0.0, 0.0002);

  Harness crowded("PointCloud/SyntheticTableScene");
  crowded.set("boxes", 12).set("spread", 0.05);
  EXPECT_FALSE(crowded.run());
  EXPECT_TRUE(contains(crowded.error(), "increase 'spread'")) << crowded.error();
}

TEST(CloudBlocks, BadInputsAreRefusedWithClearMessages) {
  for (const char* type : {"PointCloud/PassThrough", "PointCloud/VoxelGrid", "PointCloud/SegmentPlane",
                           "PointCloud/EuclideanClusters", "PointCloud/Normals", "PointCloud/ClusterBox",
                           "PointCloud/StatisticalOutlierRemoval", "PointCloud/CropBox"}) {
    Harness e(type);
    e.input("cloud", PointCloud());
    EXPECT_FALSE(e.run()) << type;
    EXPECT_TRUE(contains(e.error(), "input 'cloud' is an empty point cloud")) << type << ": " << e.error();
    Harness n(type);
    n.input("cloud", allNaN(20));
    EXPECT_FALSE(n.run()) << type;
    EXPECT_TRUE(contains(n.error(), "input 'cloud'") && contains(n.error(), "NaN")) << type << ": " << n.error();
  }
  // A value of another type in a cloud input (fed as type "any").
  Harness wrong("PointCloud/VoxelGrid");
  wrong.input("cloud", cv::Mat(3, 3, CV_8U), "pointcloud");
  EXPECT_FALSE(wrong.run());
  EXPECT_TRUE(contains(wrong.error(), "cloud")) << wrong.error();

  CameraModel cam;
  cam.imageSize = cv::Size(64, 48);
  cam.K = cv::Matx33d(50, 0, 32, 0, 50, 24, 0, 0, 1);
  Harness size("PointCloud/CloudFromDepth");
  size.input("depth", cv::Mat(24, 32, CV_32F, cv::Scalar(1))).input("camera", cam);
  EXPECT_FALSE(size.run());
  EXPECT_TRUE(contains(size.error(), "'depth' is 32x24") && contains(size.error(), "64x48")) << size.error();
  Harness type8("PointCloud/CloudFromDepth");
  type8.input("depth", cv::Mat(48, 64, CV_8U, cv::Scalar(1))).input("camera", cam);
  EXPECT_FALSE(type8.run());
  EXPECT_TRUE(contains(type8.error(), "input 'depth'") && contains(type8.error(), "CV_16U")) << type8.error();
  Harness colour("PointCloud/CloudFromDepth");
  colour.input("depth", cv::Mat(48, 64, CV_32F, cv::Scalar(1))).input("camera", cam).input("color", cv::Mat(10, 10, CV_8UC3));
  EXPECT_FALSE(colour.run());
  EXPECT_TRUE(contains(colour.error(), "'color'")) << colour.error();
  Harness none("PointCloud/CloudFromDepth");
  none.input("depth", cv::Mat(48, 64, CV_32F, cv::Scalar(0))).input("camera", cam);
  EXPECT_FALSE(none.run());
  EXPECT_TRUE(contains(none.error(), "no valid depth")) << none.error();
  Harness empty("PointCloud/CloudFromDepth");
  empty.input("depth", cv::Mat()).input("camera", cam);
  EXPECT_FALSE(empty.run());
  EXPECT_TRUE(contains(empty.error(), "'depth'")) << empty.error();

  Harness noClusters("PointCloud/ClusterBoxes");
  noClusters.input("clusters", Clouds{});
  EXPECT_FALSE(noClusters.run());
  EXPECT_TRUE(contains(noClusters.error(), "empty list")) << noClusters.error();
  Harness merge("PointCloud/MergeClouds");
  EXPECT_FALSE(merge.run());
  Harness plane("PointCloud/SegmentPlane");
  plane.set("minInliers", 5000).input("cloud", blob({0, 0, 0}, 1, 200, 1));
  EXPECT_FALSE(plane.run());
  EXPECT_TRUE(contains(plane.error(), "no plane found")) << plane.error();
}
