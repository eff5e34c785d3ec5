#include <QObject>

#include "EdgeBlocks.h"
#include "HoughBlocks.h"
#include "RegionBlocks.h"
#include "ThresholdBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::segmentation {

class SegmentationPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_segmentation.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Threshold>();
    r.add<AdaptiveThreshold>();
    r.add<ConnectedComponents>();
    r.add<DistanceTransform>();
    r.add<Watershed>();
    r.add<FloodFill>();
    r.add<GrabCut>();
    r.add<Canny>();
    r.add<Sobel>();
    r.add<Scharr>();
    r.add<Laplacian>();
    r.add<HoughLines>();
    r.add<HoughLinesP>();
    r.add<HoughCircles>();
  }
};

}  // namespace inet::segmentation

#include "SegmentationPlugin.moc"
