// A plug-in that registers one block and one feedback strategy, then throws: neither may stay
// registered.
#include <QObject>
#include <stdexcept>

#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/PluginManager.h"

namespace {
class Half : public inet::Block {
 public:
  static inet::BlockInfo describe() { return inet::BlockInfo("Broken/Half", "Registered before the throw."); }
  void process(inet::ProcessContext&) override {}
};

class HalfStrategy : public inet::FeedbackStrategy {
 public:
  std::string name() const override { return "broken-half"; }
  std::string description() const override { return "registered before the throw; never runs"; }
  bool supports(inet::Objective) const override { return true; }
  std::unique_ptr<inet::FeedbackSearch> start(inet::FeedbackLoop&) const override { return nullptr; }
};
}  // namespace

class ThrowsPlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "throws.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry& r) override {
    r.add<Half>();
    inet::FeedbackStrategyRegistry::global().add(std::make_shared<HalfStrategy>());
    throw std::runtime_error("the calibration table is missing");
  }
};

#include "Throws.moc"
