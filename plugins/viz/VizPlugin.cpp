#include <QObject>

#include "DrawBlocks.h"
#include "PlotBlocks.h"
#include "ViewBlocks.h"
#include "logicnet/PluginManager.h"

namespace inet::viz {

class VizPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "inet_viz.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<DrawPoints>();
    r.add<DrawKeypoints>();
    r.add<DrawLines>();
    r.add<DrawCircles>();
    r.add<DrawRects>();
    r.add<DrawContours>();
    r.add<DrawText>();
    r.add<DrawMatches>();
    r.add<ColorMap>();
    r.add<SideBySide>();
    r.add<Overlay>();
    r.add<Plot>();
  }
};

}  // namespace inet::viz

#include "VizPlugin.moc"
