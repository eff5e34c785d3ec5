#pragma once
// The nets/table-objects.inet pipeline written by hand with plain OpenCV and PCL calls: the
// reference of the net test and the baseline of the benchmark. Includes PCL: only for the
// test and benchmark translation units that need it.

#include <pcl/common/centroid.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "logicnet/CameraModel.h"
#include "logicnet/PointCloud.h"

namespace inet::test {

struct TableParams {
  double leaf = 0.005;
  double planeDistance = 0.006;
  int planeIterations = 200;
  double clusterTolerance = 0.015;
  int minClusterSize = 30;
};

struct TableResult {
  std::size_t voxels = 0;
  std::size_t planeInliers = 0;
  std::vector<Eigen::Vector3d> centroids;  // largest cluster first
  std::vector<cv::RotatedRect> footprints;  // the upright box of each cluster seen from above
  std::vector<cv::Vec2f> heights;           // its lowest and highest z
};

/// Depth (CV_32F metres) + camera (no distortion) -> world cloud -> voxel grid -> RANSAC plane
/// removal -> Euclidean clusters -> centroids and upright boxes (cv::minAreaRect from above).
inline TableResult handWrittenTablePipeline(const cv::Mat& depth, const cv::Mat& bgr, const CameraModel& cam,
                                            const TableParams& p = {}) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->reserve(depth.total());
  const double fx = cam.K(0, 0), fy = cam.K(1, 1), cx = cam.K(0, 2), cy = cam.K(1, 2);
  const Eigen::Matrix3d R = cam.pose.linear();
  const Eigen::Vector3d t = cam.pose.translation();
  for (int v = 0; v < depth.rows; ++v) {
    const float* d = depth.ptr<float>(v);
    const cv::Vec3b* c = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < depth.cols; ++u) {
      double z = d[u];
      if (!(z > 0) || z > 10.0) continue;
      Eigen::Vector3d q = R * Eigen::Vector3d((u - cx) / fx * z, (v - cy) / fy * z, z) + t;
      pcl::PointXYZRGB pt;
      pt.x = static_cast<float>(q.x());
      pt.y = static_cast<float>(q.y());
      pt.z = static_cast<float>(q.z());
      pt.b = c[u][0];
      pt.g = c[u][1];
      pt.r = c[u][2];
      pt.a = 255;
      cloud->push_back(pt);
    }
  }
  auto voxels = std::make_shared<PointCloud>();
  pcl::VoxelGrid<pcl::PointXYZRGB> vg;
  vg.setInputCloud(cloud);
  auto leaf = static_cast<float>(p.leaf);
  vg.setLeafSize(leaf, leaf, leaf);
  vg.filter(*voxels);

  pcl::SACSegmentation<pcl::PointXYZRGB> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(p.planeDistance);
  seg.setMaxIterations(p.planeIterations);
  seg.setInputCloud(voxels);
  auto inliers = std::make_shared<pcl::PointIndices>();
  pcl::ModelCoefficients coeffs;
  seg.segment(*inliers, coeffs);
  auto objects = std::make_shared<PointCloud>();
  pcl::ExtractIndices<pcl::PointXYZRGB> ex;
  ex.setInputCloud(voxels);
  ex.setIndices(inliers);
  ex.setNegative(true);
  ex.filter(*objects);

  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>();
  tree->setInputCloud(objects);
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(p.clusterTolerance);
  ec.setMinClusterSize(static_cast<pcl::uindex_t>(p.minClusterSize));
  ec.setMaxClusterSize(10000000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(objects);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);

  TableResult r;
  r.voxels = voxels->size();
  r.planeInliers = inliers->indices.size();
  for (const auto& idx : clusters) {
    Eigen::Vector4d c = Eigen::Vector4d::Zero();
    pcl::compute3DCentroid(*objects, idx, c);
    r.centroids.push_back(c.head<3>());
    std::vector<cv::Point2f> xy;
    cv::Vec2f z(1e30f, -1e30f);
    for (int i : idx.indices) {
      const auto& pt = (*objects)[static_cast<std::size_t>(i)];
      xy.emplace_back(pt.x, pt.y);
      z[0] = std::min(z[0], pt.z);
      z[1] = std::max(z[1], pt.z);
    }
    r.footprints.push_back(cv::minAreaRect(xy));
    r.heights.push_back(z);
  }
  return r;
}

}  // namespace inet::test
