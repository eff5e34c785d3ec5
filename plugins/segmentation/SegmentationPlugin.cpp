#include <QObject>

#include "ThresholdBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::segmentation {

class SegmentationPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_segmentation.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override { r.add<Threshold>(); }
};

}  // namespace inet::segmentation

#include "SegmentationPlugin.moc"
