#include <QObject>

#include "CaptureBlocks.h"
#include "GStreamerSource.h"
#include "GenICamCamera.h"
#include "logicnet/PluginManager.h"

namespace inet::capture {

class CapturePlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_capture.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<VideoFile>();
    r.add<Camera>();
    r.add<GStreamerSource>();
    r.add<GenICamCamera>();
    r.add<WriteVideo>();
  }
};

}  // namespace inet::capture

#include "CapturePlugin.moc"
