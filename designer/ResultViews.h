#pragma once
// Where the results of a run are seen: the 2D viewers (the main one and any number of pinned
// ones side by side), the 3D view, and the overview map of the canvas. The main window hands
// port clicks and the end of every run to this class; it finds each port's latest value, sends
// it to the right viewer, shows the results of the blocks it watches as they arrive during a run,
// and after a run refreshes every viewer and 3D layer with the new value of its own port.

#include <QObject>
#include <QString>
#include <QTimer>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "logicnet/Value.h"

class QDockWidget;
class QMainWindow;

namespace inet {
class Net;
}

namespace inet::designer {

class Minimap;
class NetView;
class RunController;
class View3DPanel;
class ViewerWidget;

class ResultViews : public QObject {
  Q_OBJECT
 public:
  /// `mainViewer` lives in a dock of `window` already; the 3D view gets its own dock (right,
  /// tabbed with the viewer), the overview map sits in the bottom-right corner of `canvas`.
  ResultViews(QMainWindow* window, ViewerWidget* mainViewer, NetView* canvas, RunController* runner);

  /// What the views keep when the net shown changes.
  enum class Keep {
    Nothing,  ///< another file, another level of sub-nets: viewers and 3D layers are cleared
    Ports,    ///< the same net changed in place (an undo step): they keep their ports
    /// The same file loaded again: viewers keep the ports whose block has the same id and name,
    /// shown out of date until the net runs; 3D layers are cleared.
    PortsOutOfDate,
  };
  /// The net whose results are shown.
  void setNet(Net* net, Keep keep = Keep::Nothing);
  /// What goes to the 3D view besides the 2D viewer.
  enum class Show3D {
    No,       ///< nothing (selecting a block)
    Spatial,  ///< point clouds, clusters, poses, camera models, robots (a port click)
    Force     ///< also matrices (boxes, points) and numbers (a plane) (Shift + click)
  };
  /// Shows output `port` of `blockId` (or the feedback history of the block, for its history
  /// port): in the first viewer that shows it already or is not pinned (a new viewer when all are
  /// pinned); shapes are drawn on the nearest image upstream. 3D values go to the 3D view as
  /// `mode` says, camera models with the nearest image upstream on their image plane.
  void showPort(int blockId, const QString& port, Show3D mode = Show3D::Spatial);
  /// After a run or an edit: every viewer and every 3D layer shows the current value of its
  /// port. A value the net no longer has (its block or one upstream changed since it ran, or its
  /// block was removed) stays greyed, marked out of date; a 3D layer whose block is gone goes.
  void refresh();
  /// True when the outputs of `blockId` are not those of the net as it is now: the block, or a
  /// block upstream of it, changed since it last ran (or never ran).
  bool outOfDate(int blockId) const;
  /// During a run: the outputs of a block the views watch, as the run left them (see
  /// RunController::blockResult()). The views that show them, or draw on them, are updated
  /// within kLiveInterval ms (results that come faster are shown at that pace).
  void blockResult(int blockId, const std::vector<Value>& outputs);
  /// Tells the runner which blocks the views want while a run goes on: the blocks of every
  /// viewer and 3D layer, and the blocks of the images their shapes and cameras are drawn on.
  void updateWatched();
  static constexpr int kLiveInterval = 40;
  /// Opens one more viewer beside the others and returns it.
  ViewerWidget* addViewer();

  View3DPanel* view3D() const { return view3D_; }
  QDockWidget* view3DDock() const { return view3DDock_; }
  Minimap* minimap() const { return minimap_; }
  std::vector<ViewerWidget*> viewers() const { return viewers_; }

  /// The value of `port` of `blockId` after the last run: an output, or the feedback history of
  /// the block (port "history" when the block has no such output). Empty when there is none.
  /// While a run goes on: the value the run has given it so far (its threads write the blocks'
  /// outputs, so they are not read then), empty when it has given none yet.
  Value valueOf(int blockId, const QString& port) const;
  /// The image nearest upstream of `blockId` (see nearestImageUpstream()). Empty when none.
  Value imageUpstream(int blockId) const;
  /// "name.port", the title of a port's value.
  QString titleOf(int blockId, const QString& port) const;

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void show(ViewerWidget* v, int blockId, const QString& port);
  void show3D(int blockId, const QString& port, const Value& v);
  void placeMinimap();
  void showLive();
  bool running() const;
  /// The output of the run going on: its value so far, empty when none.
  Value liveValue(int blockId, const std::string& port) const;

  QMainWindow* window_;
  NetView* canvas_;
  RunController* runner_;
  Net* net_ = nullptr;
  std::vector<ViewerWidget*> viewers_;
  View3DPanel* view3D_ = nullptr;
  QDockWidget* view3DDock_ = nullptr;
  Minimap* minimap_ = nullptr;
  /// The port each 3D layer shows, by layer key.
  std::map<QString, std::pair<int, QString>> layers_;
  /// Ports clicked for the 3D view before they had a value (a net attached to an engine sends
  /// it a moment later): shown there once it is in, as the click asked.
  std::map<QString, std::pair<std::pair<int, QString>, Show3D>> pending3D_;
  /// The run going on: the outputs of the watched blocks that have finished, the blocks whose
  /// views are still to be updated, the timer that does it.
  std::map<int, std::vector<Value>> live_;
  std::set<int> pending_;
  QTimer liveTimer_;
  /// The image output the shapes and cameras of each watched block are drawn on, by block id
  /// ({0, ""}: none): found from the values before the run, used while it goes on.
  std::map<int, std::pair<int, std::string>> imageSource_;
};

}  // namespace inet::designer
