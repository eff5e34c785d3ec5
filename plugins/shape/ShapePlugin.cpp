#include <QObject>

#include "ContourBlocks.h"
#include "ShapeBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::shape {

class ShapePlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_shape.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<FindContours>();
    r.add<FilterContours>();
    r.add<CountContours>();
    r.add<LargestContours>();
    r.add<ConvexHull>();
    r.add<ApproxPoly>();
    r.add<BoundingRects>();
    r.add<MinAreaRects>();
    r.add<Moments>();
    r.add<MinEnclosingCircle>();
    r.add<FitEllipse>();
    r.add<MatchShapes>();
    r.add<ContourAreas>();
    r.add<Perimeters>();
  }
};

}  // namespace inet::shape

#include "ShapePlugin.moc"
