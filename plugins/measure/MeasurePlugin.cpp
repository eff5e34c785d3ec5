#include <QObject>

#include "MeasureBlocks.h"
#include "QualityBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::measure {

class MeasurePlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_measure.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Histogram>();
    r.add<Entropy>();
    r.add<HistogramEntropy>();
    r.add<MeanStdDev>();
    r.add<CountNonZero>();
    r.add<Sharpness>();
    r.add<Contrast>();
    r.add<CountItems>();
    r.add<Psnr>();
    r.add<Ssim>();
    r.add<BetweenClassVariance>();
    r.add<KapurEntropy>();
  }
};

}  // namespace inet::measure

#include "MeasurePlugin.moc"
