#include <QObject>

#include "CornerBlocks.h"
#include "DescriptorBlocks.h"
#include "MatchBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::features {

class FeaturesPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_features.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<HarrisCorners>();
    r.add<ShiTomasiCorners>();
    r.add<Orb>();
    r.add<Akaze>();
    r.add<Sift>();
    r.add<MatchDescriptors>();
    r.add<FindHomography>();
    r.add<MatchTemplate>();
    r.add<Fast>();
    r.add<Brisk>();
    r.add<TransformPoints>();
  }
};

}  // namespace inet::features

#include "FeaturesPlugin.moc"
