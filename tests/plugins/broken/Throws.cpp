// A plug-in that registers one block, then throws: the block must not stay registered.
#include <QObject>
#include <stdexcept>

#include "logicnet/PluginManager.h"

namespace {
class Half : public inet::Block {
 public:
  static inet::BlockInfo describe() { return inet::BlockInfo("Broken/Half", "Registered before the throw."); }
  void process(inet::ProcessContext&) override {}
};
}  // namespace

class ThrowsPlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "throws.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry& r) override {
    r.add<Half>();
    throw std::runtime_error("the calibration table is missing");
  }
};

#include "Throws.moc"
