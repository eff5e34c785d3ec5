#include <QObject>

#include "CalibPlugin.h"
#include "logicnet/PluginManager.h"

namespace inet::calib {

class CalibPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_calib.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    registerDetectBlocks(r);
    registerCalibrateBlocks(r);
    registerCameraBlocks(r);
  }
};

}  // namespace inet::calib

#include "CalibPlugin.moc"
