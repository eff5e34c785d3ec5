// Normals, RANSAC plane segmentation, Euclidean clustering, and the centroid and oriented
// bounding box of a cluster.

#include <pcl/common/centroid.h>
#include <pcl/features/moment_of_inertia_estimation.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "CloudCommon.h"
#include "PointCloudBlocks.h"
#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"

namespace inet::pointcloud {

namespace {

const char* kCloudDoc = "The input cloud (points with NaN coordinates are ignored)";

struct Box {
  Eigen::Vector3d centroid;
  Pose pose = Pose::Identity();  // OBB centre and axes (major, middle, minor)
  Eigen::Vector3d size;          // extents along the axes
};

Box boxOf(const PointCloud::ConstPtr& cloud, bool upright) {
  Box b;
  Eigen::Vector4d c = Eigen::Vector4d::Zero();
  pcl::compute3DCentroid(*cloud, c);
  b.centroid = c.head<3>();
  if (cloud->size() < 3) {
    b.pose.translation() = b.centroid;
    b.size.setZero();
    return b;
  }
  if (upright) {
    // The smallest rectangle around the points seen from above (cv::minAreaRect), and their
    // height range: exact for box-shaped objects standing on a horizontal table.
    std::vector<cv::Point2f> xy;
    xy.reserve(cloud->size());
    float zmin = std::numeric_limits<float>::max(), zmax = -zmin;
    for (const auto& p : cloud->points) {
      xy.emplace_back(p.x, p.y);
      zmin = std::min(zmin, p.z);
      zmax = std::max(zmax, p.z);
    }
    cv::RotatedRect r = cv::minAreaRect(xy);
    double a = r.angle * M_PI / 180.0, w = r.size.width, h = r.size.height;
    Eigen::Vector3d x(std::cos(a), std::sin(a), 0);
    if (h > w) {
      std::swap(w, h);
      x = Eigen::Vector3d(-x.y(), x.x(), 0);
    }
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    b.pose.linear().col(0) = x;
    b.pose.linear().col(1) = z.cross(x);
    b.pose.linear().col(2) = z;
    b.pose.translation() = Eigen::Vector3d(r.center.x, r.center.y, 0.5 * (zmin + zmax));
    b.size = Eigen::Vector3d(w, h, zmax - zmin);
    return b;
  }
  pcl::MomentOfInertiaEstimation<pcl::PointXYZRGB> moi;
  moi.setInputCloud(cloud);
  moi.compute();
  pcl::PointXYZRGB lo, hi, pos;
  Eigen::Matrix3f rot;
  moi.getOBB(lo, hi, pos, rot);
  b.pose.linear() = rot.cast<double>();
  b.pose.translation() = Eigen::Vector3d(pos.x, pos.y, pos.z);
  b.size = Eigen::Vector3d(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z);
  return b;
}

ParamSpec methodParam() {
  return ParamSpec::choice("method", {"pca", "upright"}, "pca")
      .withDoc("How the box is oriented")
      .withChoiceDocs({"along the principal axes of the points (pcl::MomentOfInertiaEstimation); any object "
                       "orientation, but a partial view (only the faces a camera sees) tilts the axes",
                       "world z is the box's third axis; the smallest rectangle around the points seen from "
                       "above (cv::minAreaRect) gives the other two; for objects standing on a horizontal table"});
}

// A top-down grasp frame: origin at the centre of the box face that looks up (world +z), z axis
// pointing down (the approach), x along the narrower horizontal side (the direction of closing).
Pose graspOf(const Box& b) {
  const Eigen::Matrix3d R = b.pose.linear();
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(R(2, k)) > std::abs(R(2, up))) up = k;
  Eigen::Vector3d upAxis = R.col(up) * (R(2, up) >= 0 ? 1.0 : -1.0);
  int a = (up + 1) % 3, c = (up + 2) % 3;
  int narrow = b.size[a] <= b.size[c] ? a : c;
  Eigen::Vector3d z = -upAxis;
  Eigen::Vector3d x = R.col(narrow);
  x = (x - x.dot(z) * z).normalized();
  Pose g = Pose::Identity();
  g.linear().col(0) = x;
  g.linear().col(1) = z.cross(x);
  g.linear().col(2) = z;
  g.translation() = b.pose.translation() + upAxis * (b.size[up] / 2);
  return g;
}

}  // namespace

// ---- Normals -------------------------------------------------------------------------------

BlockInfo Normals::describe() {
  return BlockInfo("PointCloud/Normals",
                   "Estimates the surface normal and curvature at every point (pcl::NormalEstimation): the "
                   "smallest eigenvector of the covariance of its neighbours, within 'radius' or the 'k' nearest. "
                   "Normals are flipped to face the viewpoint. The result is a matrix with one row per point of "
                   "the output cloud: nx ny nz curvature (CV_32F); rows of points with too few neighbours are NaN.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kNormals, inet::type::Matrix,
           "N x 4 CV_32F matrix: unit normal nx ny nz and curvature (0 = flat, 1/3 = isotropic)")
      .out(kCloudOut, inet::type::PointCloud, "The points the rows belong to (the input without its NaN points)")
      .param(ParamSpec::choice("neighbours", {"radius", "k"}, "radius")
                 .withDoc("Which neighbours define the local plane")
                 .withChoiceDocs({"all points within 'radius'", "the 'k' nearest points"}))
      .param(ParamSpec::real("radius", 0.03, 1e-6, 100.0, 0.005).withDoc("Neighbourhood radius in metres (neighbours = radius)"))
      .param(ParamSpec::integer("k", 20, 3, 10000).withDoc("Number of nearest neighbours, in [3, 10000] (neighbours = k)"))
      .param(ParamSpec::real("viewX", 0.0, -1e6, 1e6, 0.1).withDoc("Viewpoint x in metres: normals point towards it"))
      .param(ParamSpec::real("viewY", 0.0, -1e6, 1e6, 0.1).withDoc("Viewpoint y in metres"))
      .param(ParamSpec::real("viewZ", 0.0, -1e6, 1e6, 0.1).withDoc("Viewpoint z in metres"));
}

void Normals::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloudIn);
  pcl::NormalEstimation<pcl::PointXYZRGB, pcl::Normal> ne;
  ne.setInputCloud(in);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>());
  if (param<int>("neighbours") == 0)
    ne.setRadiusSearch(param<double>("radius"));
  else
    ne.setKSearch(param<int>("k"));
  ne.setViewPoint(static_cast<float>(param<double>("viewX")), static_cast<float>(param<double>("viewY")),
                  static_cast<float>(param<double>("viewZ")));
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  cv::Mat m(static_cast<int>(normals.size()), 4, CV_32F);
  for (int r = 0; r < m.rows; ++r) {
    const auto& n = normals.points[static_cast<std::size_t>(r)];
    float* row = m.ptr<float>(r);
    row[0] = n.normal_x;
    row[1] = n.normal_y;
    row[2] = n.normal_z;
    row[3] = n.curvature;
  }
  ctx.out(kNormals, std::move(m));
  ctx.out(kCloudOut, PointCloud(*in));
}

// ---- SegmentPlane --------------------------------------------------------------------------

BlockInfo SegmentPlane::describe() {
  return BlockInfo("PointCloud/SegmentPlane",
                   "Finds the dominant plane with RANSAC (pcl::SACSegmentation, SACMODEL_PLANE): the plane "
                   "a x + b y + c z + d = 0 with the most points within 'distance' of it. Splits the cloud into "
                   "the plane's inliers and the remaining points: remove a table or a floor to keep the objects "
                   "on it. Deterministic: the same cloud gives the same plane.")
      .in(kCloud, inet::type::PointCloud, kCloudDoc)
      .out(kCoefficients, inet::type::Numbers, "a b c d, with (a, b, c) a unit normal")
      .out(kInliers, inet::type::PointCloud, "The points on the plane")
      .out(kRemaining, inet::type::PointCloud, "All other points")
      .out(kInlierCount, inet::type::Int, "Number of points on the plane")
      .param(ParamSpec::real("distance", 0.01, 1e-6, 100.0, 0.001)
                 .withDoc("Largest distance of an inlier from the plane, in metres"))
      .param(ParamSpec::integer("maxIterations", 1000, 1, 1000000).withDoc("RANSAC iterations, in [1, 1000000]"))
      .param(ParamSpec::boolean("optimize", true)
                 .withDoc("true: refine the plane by least squares on its inliers after RANSAC"))
      .param(ParamSpec::integer("minInliers", 3, 3, 100000000)
                 .withDoc("Fewer inliers than this fail the block ('no plane found')"));
}

void SegmentPlane::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloud);
  if (in->size() < 3) throw Error("input 'cloud' has " + std::to_string(in->size()) + " finite points; a plane needs 3");
  pcl::SACSegmentation<pcl::PointXYZRGB> seg;
  seg.setOptimizeCoefficients(param<bool>("optimize"));
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(param<double>("distance"));
  seg.setMaxIterations(param<int>("maxIterations"));
  seg.setInputCloud(in);
  auto inliers = std::make_shared<pcl::PointIndices>();
  pcl::ModelCoefficients coeffs;
  seg.segment(*inliers, coeffs);
  auto minInliers = static_cast<std::size_t>(param<std::int64_t>("minInliers"));
  if (inliers->indices.size() < minInliers || coeffs.values.size() != 4)
    throw Error("no plane found: " + std::to_string(inliers->indices.size()) + " inliers, 'minInliers' is " +
                std::to_string(minInliers));
  pcl::ExtractIndices<pcl::PointXYZRGB> ex;
  ex.setInputCloud(in);
  ex.setIndices(inliers);
  PointCloud on, off;
  ex.setNegative(false);
  ex.filter(on);
  ex.setNegative(true);
  ex.filter(off);
  auto n = static_cast<std::int64_t>(on.size());
  ctx.out(kCoefficients, Numbers(coeffs.values.begin(), coeffs.values.end()));
  ctx.out(kInliers, std::move(on));
  ctx.out(kRemaining, std::move(off));
  ctx.out<std::int64_t>(kInlierCount, n);
}

// ---- EuclideanClusters ---------------------------------------------------------------------

BlockInfo EuclideanClusters::describe() {
  return BlockInfo("PointCloud/EuclideanClusters",
                   "Splits a cloud into clusters of points that are connected by gaps no larger than 'tolerance' "
                   "(pcl::EuclideanClusterExtraction with a k-d tree). Clusters with fewer than 'minSize' or more "
                   "than 'maxSize' points are dropped. The clusters come largest first. After removing the table "
                   "plane, each cluster is one object on it.")
      .in(kCloud, inet::type::PointCloud, kCloudDoc)
      .out(kClusters, type::Clouds, "The clusters, largest first")
      .out(kCount, inet::type::Int, "Number of clusters")
      .param(ParamSpec::real("tolerance", 0.02, 1e-6, 100.0, 0.005)
                 .withDoc("Largest distance between neighbouring points of one cluster, in metres"))
      .param(ParamSpec::integer("minSize", 50, 1, 100000000).withDoc("Smallest cluster kept, in points"))
      .param(ParamSpec::integer("maxSize", 10000000, 1, 100000000).withDoc("Largest cluster kept, in points"));
}

void EuclideanClusters::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloud);
  auto minSize = param<std::int64_t>("minSize"), maxSize = param<std::int64_t>("maxSize");
  if (minSize > maxSize) throw Error("parameter 'minSize' is larger than 'maxSize'");
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>();
  tree->setInputCloud(in);
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(param<double>("tolerance"));
  ec.setMinClusterSize(static_cast<pcl::uindex_t>(minSize));
  ec.setMaxClusterSize(static_cast<pcl::uindex_t>(maxSize));
  ec.setSearchMethod(tree);
  ec.setInputCloud(in);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  Clouds clusters;
  clusters.reserve(found.size());
  for (const auto& idx : found) {
    PointCloud c;
    pcl::copyPointCloud(*in, idx, c);
    clusters.push_back(std::move(c));
  }
  auto n = static_cast<std::int64_t>(clusters.size());
  ctx.out(kClusters, std::move(clusters));
  ctx.out<std::int64_t>(kCount, n);
}

// ---- SelectCluster -------------------------------------------------------------------------

BlockInfo SelectCluster::describe() {
  return BlockInfo("PointCloud/SelectCluster",
                   "Picks one cloud of a list of clusters by its index (0 = the first, the largest for "
                   "PointCloud/EuclideanClusters).")
      .in(kClusters, type::Clouds, "A list of clouds")
      .out(kCloud, inet::type::PointCloud, "The cloud at 'index'")
      .out(kPoints, inet::type::Int, "Its number of points")
      .param(ParamSpec::integer("index", 0, 0, 1000000).withDoc("Position in the list, from 0"));
}

void SelectCluster::process(ProcessContext& ctx) {
  const Clouds& cs = ctx.in<Clouds>(kClusters);
  auto i = param<std::int64_t>("index");
  if (i >= static_cast<std::int64_t>(cs.size()))
    throw Error("parameter 'index' = " + std::to_string(i) + " is out of range: input 'clusters' has " +
                std::to_string(cs.size()) + " clouds");
  const PointCloud& c = cs[static_cast<std::size_t>(i)];
  ctx.out(kCloud, c);
  ctx.out<std::int64_t>(kPoints, static_cast<std::int64_t>(c.size()));
}

// ---- ClusterBox ----------------------------------------------------------------------------

BlockInfo ClusterBox::describe() {
  return BlockInfo("PointCloud/ClusterBox",
                   "Measures one object: the centroid of its points (pcl::compute3DCentroid) and its oriented "
                   "bounding box (pcl::MomentOfInertiaEstimation: the box aligned with the principal axes of the "
                   "points, or the upright box of smallest footprint). Also gives a top-down grasp frame for a "
                   "gripper. The cloud must be in a frame whose z axis points up (world coordinates) for the grasp "
                   "and the upright method to make sense.")
      .in(kCloud, inet::type::PointCloud, kCloudDoc)
      .out(kCentroid, inet::type::Numbers, "x y z of the mean of the points, in metres")
      .out(kPose, inet::type::Pose,
           "Box frame: origin at the box centre; axes x, y, z = major, middle, minor principal axes (pca) or long "
           "side, short side, world up (upright)")
      .out(kSize, inet::type::Numbers, "Box extents along the pose's x, y and z axes, in metres")
      .out(kGrasp, inet::type::Pose,
           "Top-down grasp: origin at the centre of the box's upper face, z pointing down (approach), x across the "
           "narrower horizontal side (closing direction)")
      .param(methodParam());
}

void ClusterBox::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloud);
  Box b = boxOf(in, param<int>("method") == 1);
  ctx.out(kCentroid, Numbers{b.centroid.x(), b.centroid.y(), b.centroid.z()});
  ctx.out(kPose, b.pose);
  ctx.out(kSize, Numbers{b.size.x(), b.size.y(), b.size.z()});
  ctx.out(kGrasp, graspOf(b));
}

// ---- ClusterBoxes --------------------------------------------------------------------------

BlockInfo ClusterBoxes::describe() {
  return BlockInfo("PointCloud/ClusterBoxes",
                   "Measures every cloud of a list as PointCloud/ClusterBox does, into matrices with one row per "
                   "cluster (in list order): the centroids, and the oriented boxes (centre, extents and the axes).")
      .in(kClusters, type::Clouds, "A list of clouds, e.g. from PointCloud/EuclideanClusters")
      .out(kCentroids, inet::type::Matrix, "N x 3 CV_64F: x y z of each cluster's centroid, in metres")
      .out(kBoxes, inet::type::Matrix,
           "N x 15 CV_64F: box centre x y z, extents along the box's x y z axes (see 'method'), then the 3 x 3 "
           "rotation (columns = the axes) row by row")
      .out(kCount, inet::type::Int, "Number of clusters")
      .param(ParamSpec::integer("maxCount", 100, 1, 100000).withDoc("Measure at most this many clusters (the first ones)"))
      .param(methodParam());
}

void ClusterBoxes::process(ProcessContext& ctx) {
  const Clouds& cs = ctx.in<Clouds>(kClusters);
  if (cs.empty()) throw Error("input 'clusters' is an empty list: no objects to measure");
  int n = static_cast<int>(std::min<std::size_t>(cs.size(), static_cast<std::size_t>(param<int>("maxCount"))));
  const bool upright = param<int>("method") == 1;
  cv::Mat centroids(n, 3, CV_64F), boxes(n, 15, CV_64F);
  for (int i = 0; i < n; ++i) {
    const PointCloud& c = cs[static_cast<std::size_t>(i)];
    if (c.empty()) throw Error("cluster " + std::to_string(i) + " of input 'clusters' is empty");
    PointCloud::ConstPtr p = allFinite(c) ? borrow(c) : finiteCopy(c);
    if (p->empty()) throw Error("cluster " + std::to_string(i) + " of input 'clusters' has only NaN points");
    Box b = boxOf(p, upright);
    double* cr = centroids.ptr<double>(i);
    double* br = boxes.ptr<double>(i);
    for (int k = 0; k < 3; ++k) {
      cr[k] = b.centroid[k];
      br[k] = b.pose.translation()[k];
      br[3 + k] = b.size[k];
    }
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) br[6 + 3 * r + k] = b.pose.linear()(r, k);
  }
  ctx.out(kCentroids, std::move(centroids));
  ctx.out(kBoxes, std::move(boxes));
  ctx.out<std::int64_t>(kCount, n);
}

}  // namespace inet::pointcloud
