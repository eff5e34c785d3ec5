#include <QObject>

#include "BagBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::bag {

class BagPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_bag.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Record>();
    r.add<Replay>();
  }
};

}  // namespace inet::bag

#include "BagPlugin.moc"
