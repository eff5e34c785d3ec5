#include <QObject>

#include "ColorBlocks.h"
#include "FilterBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::imgproc {

class ImgprocPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_imgproc.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<ConvertColor>();
    r.add<GaussianBlur>();
  }
};

}  // namespace inet::imgproc

#include "ImgprocPlugin.moc"
