// A plug-in built against interface version 0.
#include <QObject>

#include "logicnet/PluginManager.h"

class WrongIidPlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.imagenets.LogicNet.Plugin/0" FILE "wrong_iid.json")
 public:
  void registerBlocks(inet::BlockRegistry&) override {}
};

#include "WrongIid.moc"
