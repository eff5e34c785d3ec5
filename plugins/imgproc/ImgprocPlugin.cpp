#include <QObject>

#include "ArithmeticBlocks.h"
#include "ColorBlocks.h"
#include "FilterBlocks.h"
#include "GeometryBlocks.h"
#include "MorphologyBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::imgproc {

class ImgprocPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_imgproc.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    // Color
    r.add<ConvertColor>();
    r.add<SplitChannels>();
    r.add<MergeChannels>();
    r.add<InRange>();
    r.add<EqualizeHist>();
    r.add<Clahe>();
    r.add<GammaLut>();
    r.add<WhiteBalance>();
    // Geometry
    r.add<Resize>();
    r.add<Crop>();
    r.add<Flip>();
    r.add<Rotate>();
    r.add<RotateAngle>();
    r.add<Pad>();
    r.add<WarpAffine>();
    r.add<WarpPerspective>();
    r.add<Remap>();
    r.add<PyrDown>();
    r.add<PyrUp>();
    // Arithmetic
    r.add<Add>();
    r.add<Subtract>();
    r.add<AbsDiff>();
    r.add<Multiply>();
    r.add<AddWeighted>();
    r.add<Min>();
    r.add<Max>();
    r.add<Normalize>();
    r.add<ConvertDepth>();
    r.add<ApplyMask>();
    r.add<BitwiseAnd>();
    r.add<BitwiseOr>();
    r.add<BitwiseXor>();
    r.add<BitwiseNot>();
    // Filter
    r.add<GaussianBlur>();
    r.add<BoxFilter>();
    r.add<MedianBlur>();
    r.add<Bilateral>();
    r.add<Filter2D>();
    r.add<Sharpen>();
    r.add<UnsharpMask>();
    // Morphology
    r.add<Erode>();
    r.add<Dilate>();
    r.add<Open>();
    r.add<Close>();
    r.add<Gradient>();
    r.add<TopHat>();
    r.add<BlackHat>();
    r.add<Skeleton>();
  }
};

}  // namespace inet::imgproc

#include "ImgprocPlugin.moc"
