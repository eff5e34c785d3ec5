#include <QObject>

#include "FlowBlocks.h"
#include "MotionBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::video {

class VideoPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_video.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<FrameDifference>();
    r.add<RunningAverage>();
    r.add<BackgroundMog2>();
    r.add<BackgroundKnn>();
    r.add<OpticalFlowFarneback>();
    r.add<OpticalFlowLK>();
    r.add<FlowToColor>();
  }
};

}  // namespace inet::video

#include "VideoPlugin.moc"
