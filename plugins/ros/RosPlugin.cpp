#include <QObject>

#include "RosBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::ros {

class RosPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_ros.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Subscribe>();
    r.add<SubscribeSync>();
    r.add<Publish>();
    r.add<LookupTransform>();
    r.add<PublishTransform>();
  }
};

}  // namespace inet::ros

#include "RosPlugin.moc"
