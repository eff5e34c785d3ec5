#include <QObject>

#include "SyncBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::sync {

class SyncPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_sync.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Nearest>();
    r.add<StampOf>();
  }
};

}  // namespace inet::sync

#include "SyncPlugin.moc"
