#pragma once
// The blocks of the point cloud plug-in. PCL-free on purpose: the plug-in class includes it.

#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::pointcloud {

// Files (FileBlocks.cpp)
class LoadCloud : public Block {
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SaveCloud : public Block {
  static constexpr In kCloud{0, "cloud"};
  static constexpr Out kPath{0, "path"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

// Filters and geometry (FilterBlocks.cpp)
class PassThrough : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kCloudOut{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class CropBox : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kCloudOut{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class VoxelGrid : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kCloudOut{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class StatisticalOutlierRemoval : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kCloudOut{0, "cloud"}, kRemoved{1, "removed"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class RadiusOutlierRemoval : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kCloudOut{0, "cloud"}, kRemoved{1, "removed"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class TransformCloud : public Block {
  static constexpr In kCloudIn{0, "cloud"}, kPose{1, "pose"};
  static constexpr Out kCloudOut{0, "cloud"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// PointCloud/MergeClouds: 'count' cloud inputs in0, in1, ... concatenated in order.
class MergeClouds : public Block {
  static constexpr InGroup kIn{0, "in"};
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class CloudInfo : public Block {
  static constexpr In kCloud{0, "cloud"};
  static constexpr Out kPoints{0, "points"}, kFinite{1, "finite"}, kBounds{2, "bounds"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

// Features and segmentation (SegmentBlocks.cpp)
class Normals : public Block {
  static constexpr In kCloudIn{0, "cloud"};
  static constexpr Out kNormals{0, "normals"}, kCloudOut{1, "cloud"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SegmentPlane : public Block {
  static constexpr In kCloud{0, "cloud"};
  static constexpr Out kCoefficients{0, "coefficients"}, kInliers{1, "inliers"}, kRemaining{2, "remaining"},
      kInlierCount{3, "inlierCount"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class EuclideanClusters : public Block {
  static constexpr In kCloud{0, "cloud"};
  static constexpr Out kClusters{0, "clusters"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SelectCluster : public Block {
  static constexpr In kClusters{0, "clusters"};
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ClusterBox : public Block {
  static constexpr In kCloud{0, "cloud"};
  static constexpr Out kCentroid{0, "centroid"}, kPose{1, "pose"}, kSize{2, "size"}, kGrasp{3, "grasp"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ClusterBoxes : public Block {
  static constexpr In kClusters{0, "clusters"};
  static constexpr Out kCentroids{0, "centroids"}, kBoxes{1, "boxes"}, kCount{2, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

// Depth images and the synthetic scene (SceneBlocks.cpp)
class CloudFromDepth : public Block {
  static constexpr In kDepth{0, "depth"}, kCamera{1, "camera"}, kColor{2, "color"};
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SyntheticTableScene : public Block {
  static constexpr Out kDepth{0, "depth"}, kImage{1, "image"}, kCamera{2, "camera"}, kCentroids{3, "centroids"},
      kBoxes{4, "boxes"}, kCount{5, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::pointcloud
