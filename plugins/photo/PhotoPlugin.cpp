#include <QObject>

#include "DenoiseBlocks.h"
#include "InpaintBlocks.h"
#include "RenderBlocks.h"
#include "ToneBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::photo {

class PhotoPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_photo.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    // Denoising
    r.add<Denoise>();
    r.add<DenoiseColor>();
    // Inpainting and cloning
    r.add<Inpaint>();
    r.add<InpaintFSR>();
    r.add<SeamlessClone>();
    // Non-photorealistic rendering
    r.add<DetailEnhance>();
    r.add<EdgePreservingFilter>();
    r.add<Stylization>();
    r.add<PencilSketch>();
    r.add<Decolor>();
    r.add<OilPainting>();
    // Exposure, tone and colour
    r.add<ExposureFusion>();
    r.add<Tonemap>();
    r.add<WhiteBalance>();
  }
};

}  // namespace inet::photo

#include "PhotoPlugin.moc"
