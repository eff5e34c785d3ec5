#include <QObject>

#include "ControlBlocks.h"
#include "ScalarBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::scalar {

class ScalarPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_scalar.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Constant>();
    r.add<IntegerConstant>();
    r.add<BoolConstant>();
    r.add<Arithmetic>();
    r.add<UnaryMath>();
    r.add<Compare>();
    r.add<Clamp>();
    r.add<Select>();
    r.add<Counter>();
    r.add<History>();
    r.add<FormatText>();
  }
};

}  // namespace inet::scalar

#include "ScalarPlugin.moc"
