#include <QObject>

#include "FilterBlocks.h"
#include "SegmentationBlocks.h"
#include "StructureBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::ximgproc {

class XimgprocPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_ximgproc.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    // Edge-preserving filters
    r.add<GuidedFilter>();
    r.add<DomainTransform>();
    r.add<RollingGuidance>();
    r.add<FastGlobalSmoother>();
    r.add<JointBilateral>();
    r.add<WeightedMedian>();
    // Thresholds, superpixels and regions
    r.add<NiblackThreshold>();
    r.add<Superpixels>();
    r.add<GraphSegmentation>();
    // Thin structures and lines
    r.add<Thinning>();
    r.add<FastLineDetector>();
  }
};

}  // namespace inet::ximgproc

#include "XimgprocPlugin.moc"
