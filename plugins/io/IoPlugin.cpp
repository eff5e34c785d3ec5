#include <QObject>

#include "FileListBlocks.h"
#include "ImageFileBlocks.h"
#include "PatternBlocks.h"
#include "StreamBlocks.h"
#include "TableBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::io {

class IoPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_io.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<LoadImage>();
    r.add<SaveImage>();
    r.add<ImageSequence>();
    r.add<ListFiles>();
    r.add<ConstantImage>();
    r.add<TestPattern>();
    r.add<WriteCsv>();
  }
};

}  // namespace inet::io

#include "IoPlugin.moc"
