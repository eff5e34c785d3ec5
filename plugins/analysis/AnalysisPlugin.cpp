#include <QObject>

#include "BackgroundBlocks.h"
#include "HashBlocks.h"
#include "SaliencyBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::analysis {

class AnalysisPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_analysis.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    // Background models (bgsegm)
    r.add<BackgroundMog>();
    r.add<BackgroundGmg>();
    r.add<BackgroundCnt>();
    r.add<BackgroundGsoc>();
    r.add<BackgroundLsbp>();
    // Static saliency (saliency)
    r.add<SpectralResidual>();
    r.add<FineGrained>();
    // Perceptual image hashes (img_hash)
    r.add<AverageHash>();
    r.add<PHash>();
    r.add<BlockMeanHash>();
    r.add<ColorMomentHash>();
    r.add<MarrHildrethHash>();
    r.add<RadialVarianceHash>();
    r.add<CompareHashes>();
  }
};

}  // namespace inet::analysis

#include "AnalysisPlugin.moc"
