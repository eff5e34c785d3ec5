#include <QObject>

#include "PointCloudBlocks.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Types.h"

namespace inet::pointcloud {

class PointCloudPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_pointcloud.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<LoadCloud>();
    r.add<SaveCloud>();
    r.add<PassThrough>();
    r.add<CropBox>();
    r.add<VoxelGrid>();
    r.add<StatisticalOutlierRemoval>();
    r.add<RadiusOutlierRemoval>();
    r.add<TransformCloud>();
    r.add<MergeClouds>();
    r.add<CloudInfo>();
    r.add<Normals>();
    r.add<SegmentPlane>();
    r.add<EuclideanClusters>();
    r.add<SelectCluster>();
    r.add<ClusterBox>();
    r.add<ClusterBoxes>();
    r.add<CloudFromDepth>();
    r.add<SyntheticTableScene>();
  }
};

}  // namespace inet::pointcloud

#include "PointCloudPlugin.moc"
