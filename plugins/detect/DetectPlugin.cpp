#include <QObject>

#include "DetectBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::detect {

class DetectPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_detect.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<CascadeDetect>();
    r.add<HogPeople>();
    r.add<QRDetect>();
    r.add<ArucoDetect>();
    r.add<ArucoMarker>();
    r.add<DrawMarkers>();
  }
};

}  // namespace inet::detect

#include "DetectPlugin.moc"
