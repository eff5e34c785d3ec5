#include <QObject>

#include "StereoBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::stereo {

class StereoPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_stereo.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<BlockMatching>();
    r.add<SemiGlobalMatching>();
    r.add<WlsFilter>();
    r.add<SpeckleFilter>();
    r.add<DisparityToDepth>();
    r.add<DepthColorMap>();
    r.add<ReprojectTo3D>();
  }
};

}  // namespace inet::stereo

#include "StereoPlugin.moc"
