#include "ResultViews.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QScrollBar>
#include <cstring>

#include "Minimap.h"
#include "NetView.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/Net.h"
#include "view3d/Scene3D.h"
#include "logicnet/Types.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"

namespace inet::designer {

ResultViews::ResultViews(QMainWindow* window, ViewerWidget* mainViewer, NetView* canvas, RunController* runner)
    : QObject(window), window_(window), canvas_(canvas), runner_(runner) {
  viewers_.push_back(mainViewer);
  connect(mainViewer, &ViewerWidget::newViewerRequested, this, [this] { addViewer(); });

  view3D_ = new View3DPanel;
  view3DDock_ = new QDockWidget(tr("3D view"), window);
  view3DDock_->setObjectName("3D view");
  view3DDock_->setWidget(view3D_);
  window->addDockWidget(Qt::RightDockWidgetArea, view3DDock_);
  if (auto* viewerDock = qobject_cast<QDockWidget*>(mainViewer->parentWidget())) {
    window->tabifyDockWidget(viewerDock, view3DDock_);
    viewerDock->raise();
    view3D_->view()->setShown(false);  // behind the viewer's tab
  }
  // The 3D view draws only while its dock is on the screen (a tab behind another is not).
  connect(view3DDock_, &QDockWidget::visibilityChanged, this, [this](bool on) { view3D_->view()->setShown(on); });
  connect(view3D_, &View3DPanel::layersChanged, this, [this] {
    // Layers removed in the panel are no longer refreshed.
    QStringList keys = view3D_->layerKeys();
    for (auto it = layers_.begin(); it != layers_.end();)
      it = keys.contains(it->first) ? std::next(it) : layers_.erase(it);
  });

  liveTimer_.setSingleShot(true);
  connect(&liveTimer_, &QTimer::timeout, this, [this] { showLive(); });
  if (runner_) {
    // Before each pass starts (a direct connection: the run's threads have not started yet).
    connect(runner_, &RunController::started, this, [this] {
      live_.clear();
      pending_.clear();
      updateWatched();
    });
    connect(runner_, &RunController::blockResult, this, &ResultViews::blockResult);
  }

  minimap_ = new Minimap(canvas, canvas);
  minimap_->setObjectName("overview");
  minimap_->setToolTip(tr("Overview of the net: click or drag to move the canvas there"));
  minimap_->hide();  // View > Overview map shows it
  canvas->viewport()->installEventFilter(this);  // resized after the canvas has laid out its scroll bars
  placeMinimap();
}

void ResultViews::setNet(Net* net, Keep keep) {
  // (The previous net may be gone already: only the new one is read.)
  net_ = net;
  if (keep == Keep::Ports) return;
  pending3D_.clear();
  for (ViewerWidget* v : viewers_) {
    const Block* b = keep == Keep::PortsOutOfDate && net_ && v->sourceBlock() ? net_->block(v->sourceBlock()) : nullptr;
    // The same block: same id, and the viewer's title is its name and the port.
    if (b && titleOf(b->id(), v->sourcePort()) == v->what() && b->outputIndex(v->sourcePort().toStdString()) >= 0) {
      v->setOutOfDate(tr("The net was loaded again: run it (F5) to see this value."));
      continue;
    }
    v->setPinned(false);
    v->setSource(0, {});
    v->clear();
  }
  layers_.clear();
  view3D_->clear();
}

bool ResultViews::outOfDate(int blockId) const {
  if (!net_) return true;
  std::set<int> seen;
  std::vector<int> todo{blockId};
  while (!todo.empty()) {  // the block and everything upstream of it
    const int id = todo.back();
    todo.pop_back();
    if (!seen.insert(id).second) continue;
    const Block* b = net_->block(id);
    if (!b) continue;
    if (b->isDirty()) return true;
    for (const PortSpec& in : b->inputs())
      if (const Link* l = net_->linkInto(id, in.name); l && !seen.count(l->fromBlock)) todo.push_back(l->fromBlock);
  }
  return false;
}

QString ResultViews::titleOf(int blockId, const QString& port) const {
  const Block* b = net_ ? net_->block(blockId) : nullptr;
  return b ? QString::fromStdString(b->name()) + "." + port : QString();
}

bool ResultViews::running() const { return runner_ && runner_->isRunning(); }

Value ResultViews::liveValue(int blockId, const std::string& port) const {
  const Block* b = net_ ? net_->block(blockId) : nullptr;
  auto it = live_.find(blockId);
  if (!b || it == live_.end()) return {};
  const int k = b->outputIndex(port);
  return k >= 0 && static_cast<std::size_t>(k) < it->second.size() ? it->second[static_cast<std::size_t>(k)] : Value();
}

Value ResultViews::valueOf(int blockId, const QString& port) const {
  const Block* b = net_ ? net_->block(blockId) : nullptr;
  if (!b) return {};
  if (running()) return liveValue(blockId, port.toStdString());
  if (b->outputIndex(port.toStdString()) >= 0) return b->output(port.toStdString());
  if (runner_)
    if (const Value* h = runner_->history(blockId)) return *h;
  return {};
}

Value ResultViews::imageUpstream(int blockId) const {
  if (!net_) return {};
  if (!running()) return nearestImageUpstream(*net_, blockId);
  // The run's threads write the outputs: the image output found before the pass, as far as
  // the pass has come.
  auto it = imageSource_.find(blockId);
  return it == imageSource_.end() || !it->second.first ? Value() : liveValue(it->second.first, it->second.second);
}

void ResultViews::show(ViewerWidget* viewer, int blockId, const QString& port) {
  QString what = titleOf(blockId, port);
  Value v = valueOf(blockId, port);
  viewer->setSource(blockId, port);
  if (v.empty() && running()) {
    viewer->showNote(what, tr("The net is running: the value appears when %1 has run.").arg(QString::fromStdString(net_->block(blockId)->name())));
    updateWatched();
    return;
  }
  const bool stale = !running() && outOfDate(blockId);
  const QString why = tr("Out of date: the net changed since this value was computed. Run the net (F5).");
  // A value the net no longer has: what the viewer shows of this port stays, greyed.
  if (stale && v.empty() && viewer->what() == what) {
    viewer->setOutOfDate(why);
    return;
  }
  if (isShapes(v))
    viewer->showOverlay(what, v, imageUpstream(blockId));
  else
    viewer->show(what, v);
  if (stale && !v.empty()) viewer->setOutOfDate(why);
}

void ResultViews::show3D(int blockId, const QString& port, const Value& v) {
  QString key = titleOf(blockId, port);
  view3D_->showValue(key, v);
  if (!view3D_->layerKeys().contains(key)) return;  // refused: the panel's status line says why
  layers_[key] = {blockId, port};
  if (std::strcmp(v.type(), type::Camera) == 0) {
    Value image = imageUpstream(blockId);
    if (!image.empty()) view3D_->setLayerImage(key, image);
  }
}

void ResultViews::showPort(int blockId, const QString& port, Show3D mode) {
  if (!net_ || !net_->block(blockId)) return;
  QString what = titleOf(blockId, port);
  ViewerWidget* target = nullptr;
  for (ViewerWidget* v : viewers_)
    if (v->what() == what) target = v;
  if (!target)
    for (ViewerWidget* v : viewers_)
      if (!v->isPinned()) {
        target = v;
        break;
      }
  if (!target) target = addViewer();
  show(target, blockId, port);
  if (auto* d = qobject_cast<QDockWidget*>(target->parentWidget())) d->raise();

  Value v = valueOf(blockId, port);
  if (v.empty() && mode != Show3D::No) pending3D_[what] = {{blockId, port}, mode};
  bool wanted = mode == Show3D::Force || (mode == Show3D::Spatial && Scene3D::isSpatial(v));
  if (!v.empty() && wanted && View3DPanel::canShow(v)) {
    show3D(blockId, port, v);
    view3DDock_->show();
    view3DDock_->raise();
  }
  updateWatched();  // (a net attached to an engine: the engine sends what is shown)
}

void ResultViews::updateWatched() {
  if (!runner_) return;
  std::set<int> ids;
  if (!running()) imageSource_.clear();  // found again from the values of the last run
  auto add = [&](int id) {
    if (!net_ || !net_->block(id)) return;
    ids.insert(id);
    if (!running()) imageSource_[id] = nearestImageOutput(*net_, id);
    auto it = imageSource_.find(id);
    if (it != imageSource_.end() && it->second.first) ids.insert(it->second.first);
  };
  for (ViewerWidget* v : viewers_)
    if (v->sourceBlock()) add(v->sourceBlock());
  for (const auto& [key, src] : layers_) add(src.first);
  for (const auto& [key, pending] : pending3D_) add(pending.first.first);
  runner_->setWatched(std::move(ids));
}

void ResultViews::blockResult(int blockId, const std::vector<Value>& outputs) {
  if (!net_ || !net_->block(blockId) || !running()) return;
  live_[blockId] = outputs;
  pending_.insert(blockId);
  if (!liveTimer_.isActive()) liveTimer_.start(kLiveInterval);
}

void ResultViews::showLive() {
  if (!running()) {  // the refresh after the run shows everything
    pending_.clear();
    return;
  }
  auto changed = [this](int id) { return pending_.count(id) > 0; };
  auto imageBlock = [this](int id) {  // the block of the image drawn under id's shapes or camera
    auto it = imageSource_.find(id);
    return it == imageSource_.end() ? 0 : it->second.first;
  };
  for (ViewerWidget* v : viewers_) {
    const int id = v->sourceBlock();
    if (!id || !net_->block(id)) continue;
    const int image = imageBlock(id);
    const bool own = changed(id), base = image && changed(image);
    if (!own && !base) continue;
    const QString what = titleOf(id, v->sourcePort());
    Value value = own ? liveValue(id, v->sourcePort().toStdString()) : v->shapes();
    if (value.empty()) continue;
    if (isShapes(value)) {
      Value on = imageUpstream(id);
      v->showOverlay(what, value, on.empty() ? v->value() : on);
    } else if (own && !isScalar(value)) {
      // Numbers wait for the end of the run: their plot has one sample per run, and a
      // feedback loop's iterations have a plot of their own (the history port).
      v->show(what, value);
    }
  }
  for (const auto& [key, src] : layers_) {
    if (!net_->block(src.first)) continue;
    if (changed(src.first)) {
      Value value = liveValue(src.first, src.second.toStdString());
      if (!value.empty()) view3D_->showValue(key, value);
    }
    const int image = imageBlock(src.first);
    if (image && changed(image)) {
      Value on = imageUpstream(src.first);
      if (!on.empty() && view3D_->layerKeys().contains(key)) view3D_->setLayerImage(key, on);
    }
  }
  pending_.clear();
}

void ResultViews::refresh() {
  live_.clear();
  pending_.clear();
  liveTimer_.stop();
  for (ViewerWidget* v : viewers_) {
    int id = v->sourceBlock();
    if (!id) continue;
    if (!net_ || !net_->block(id)) {
      const QString what = v->what();
      v->setSource(0, {});
      v->setOutOfDate(tr("%1 is no longer there: its block was removed from the net.").arg(what));
      continue;
    }
    show(v, id, v->sourcePort());
  }
  for (auto it = pending3D_.begin(); it != pending3D_.end();) {
    const auto& [src, mode] = it->second;
    const Value v = net_ && net_->block(src.first) ? valueOf(src.first, src.second) : Value();
    if (v.empty() && net_ && net_->block(src.first)) {
      ++it;
      continue;
    }
    if (!v.empty() && (mode == Show3D::Force || Scene3D::isSpatial(v)) && View3DPanel::canShow(v)) {
      show3D(src.first, src.second, v);
      view3DDock_->show();
      view3DDock_->raise();
    }
    it = pending3D_.erase(it);
  }
  auto layers = layers_;  // show3D() may change layers_
  for (const auto& [key, src] : layers) {
    if (!net_ || !net_->block(src.first) || titleOf(src.first, src.second) != key) {
      view3D_->removeLayer(key);
      layers_.erase(key);
      continue;
    }
    Value v = valueOf(src.first, src.second);
    const bool stale = !running() && outOfDate(src.first);
    if (!v.empty()) show3D(src.first, src.second, v);
    if (stale) view3D_->setLayerOutOfDate(key, true);
  }
}

ViewerWidget* ResultViews::addViewer() {
  auto* viewer = new ViewerWidget;
  auto* dock = new QDockWidget(tr("Viewer %1").arg(viewers_.size() + 1), window_);
  dock->setObjectName(QString("Viewer %1").arg(viewers_.size() + 1));
  dock->setAttribute(Qt::WA_DeleteOnClose);
  dock->setWidget(viewer);
  auto* first = qobject_cast<QDockWidget*>(viewers_.front()->parentWidget());
  if (first && !window_->tabifiedDockWidgets(first).isEmpty()) {
    // The first viewer shares its place with other docks (the 3D view): the new one becomes a
    // tab there (splitDockWidget() would leave it out of the layout).
    window_->tabifyDockWidget(first, dock);
  } else if (first) {
    window_->splitDockWidget(first, dock, Qt::Horizontal);
  } else {
    window_->addDockWidget(Qt::RightDockWidgetArea, dock);
  }
  connect(viewer, &ViewerWidget::newViewerRequested, this, [this] { addViewer(); });
  connect(viewer, &QObject::destroyed, this, [this, viewer] { std::erase(viewers_, viewer); });
  viewers_.push_back(viewer);
  dock->show();
  dock->raise();
  return viewer;
}

bool ResultViews::eventFilter(QObject* o, QEvent* e) {
  if (o == canvas_->viewport() && (e->type() == QEvent::Resize || e->type() == QEvent::Show)) placeMinimap();
  return QObject::eventFilter(o, e);
}

void ResultViews::placeMinimap() {
  // Bottom-right corner of the canvas, inside its scroll bars, a fifth of its width.
  QRect area = canvas_->viewport()->geometry();
  int w = std::clamp(area.width() / 5, 120, 260), h = w * 2 / 3;
  minimap_->setGeometry(area.right() - w - 8, area.bottom() - h - 8, w, h);
  minimap_->raise();
}

}  // namespace inet::designer
