#pragma once
// The blocks of the point cloud plug-in. PCL-free on purpose: the plug-in class includes it.

#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::pointcloud {

/// Declares a block class with the usual static describe() and process().
#define INET_CLOUD_BLOCK(Name)                  \
  class Name : public Block {                   \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

// Files (FileBlocks.cpp)
INET_CLOUD_BLOCK(LoadCloud);
INET_CLOUD_BLOCK(SaveCloud);
// Filters and geometry (FilterBlocks.cpp)
INET_CLOUD_BLOCK(PassThrough);
INET_CLOUD_BLOCK(CropBox);
INET_CLOUD_BLOCK(VoxelGrid);
INET_CLOUD_BLOCK(StatisticalOutlierRemoval);
INET_CLOUD_BLOCK(RadiusOutlierRemoval);
INET_CLOUD_BLOCK(TransformCloud);
INET_CLOUD_BLOCK(CloudInfo);
// Features and segmentation (SegmentBlocks.cpp)
INET_CLOUD_BLOCK(Normals);
INET_CLOUD_BLOCK(SegmentPlane);
INET_CLOUD_BLOCK(EuclideanClusters);
INET_CLOUD_BLOCK(SelectCluster);
INET_CLOUD_BLOCK(ClusterBox);
INET_CLOUD_BLOCK(ClusterBoxes);
// Depth images and the synthetic scene (SceneBlocks.cpp)
INET_CLOUD_BLOCK(CloudFromDepth);
INET_CLOUD_BLOCK(SyntheticTableScene);

/// PointCloud/MergeClouds: 'count' cloud inputs in0, in1, ... concatenated in order.
class MergeClouds : public Block {
  static constexpr InGroup kIn{0, "in"};
  static constexpr Out kCloud{0, "cloud"}, kPoints{1, "points"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::pointcloud
