#include "SubNetNavigator.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <algorithm>
#include <cctype>

#include "Clipboard.h"
#include "DemosMenu.h"
#include "EventLogWidget.h"
#include "NetScene.h"
#include "NetView.h"
#include "RemoteEngine.h"
#include "RunController.h"
#include "logicnet/Error.h"
#include "logicnet/NetFile.h"
#include "logicnet/SubNetSplit.h"

namespace inet::designer {

SubNetNavigator::SubNetNavigator(MainWindow& window) : window_(window) {
  crumbs_ = new QWidget;
  crumbs_->setObjectName("breadcrumbs");
  crumbLayout_ = new QHBoxLayout(crumbs_);
  crumbLayout_->setContentsMargins(6, 2, 6, 2);
  crumbs_->hide();
}

SubNetNavigator::~SubNetNavigator() = default;

QString SubNetNavigator::outermostFile() const {
  return outer_.empty() ? window_.fileName() : outer_.front().doc->file();
}

std::vector<std::pair<const Net*, QString>> SubNetNavigator::unsavedLevelsAbove() const {
  std::vector<std::pair<const Net*, QString>> out;
  for (const Level& l : outer_)
    if (l.doc->isModified()) out.emplace_back(l.doc->net(), l.doc->file());
  return out;
}

void SubNetNavigator::forgetLevels() {
  outer_.clear();
  label_.clear();
}

QString SubNetNavigator::groupSelection(const QString& file) {
  auto refuse = [this](const QString& why) {
    window_.statusBar()->showMessage(why, 10000);
    return why;
  };
  Net& net = *window_.net();
  const QString shownFile = window_.fileName();
  std::vector<int> ids = window_.scene()->selectedBlocks();
  if (ids.empty()) return refuse(tr("Select the blocks to group into a sub-net first"));
  if (shownFile.isEmpty()) return refuse(tr("Save the net first: its sub-net is written next to it"));
  if (file.isEmpty()) return refuse(tr("No file named for the sub-net"));
  const QString inner = QFileInfo(file).absoluteFilePath();
  if (inner == shownFile) return refuse(tr("The sub-net cannot be saved over the net it is made from"));
  const QString base = window_.baseDirectory();
  const QString innerDir = QFileInfo(inner).absolutePath();
  if (!QDir().mkpath(innerDir)) return refuse(tr("Cannot create the folder %1").arg(innerDir));
  SubNetSplit split;
  try {
    split = splitSubNet(net, ids, base.toStdString(), innerDir.toStdString());
    std::string names;
    for (int id : split.grouped) names += (names.empty() ? "" : ", ") + net.block(id)->name();
    split.inner->setDescription("The blocks " + names + " of " + QFileInfo(shownFile).fileName().toStdString() +
                                ", grouped into a sub-net.");
    saveNet(*split.inner, inner.toStdString());
  } catch (const std::exception& e) {
    return refuse(QString::fromStdString(e.what()));
  }
  const std::string rel = QDir(base).relativeFilePath(inner).toStdString();
  std::string name = QFileInfo(inner).completeBaseName().toStdString();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  int id = 0;
  try {
    if (!window_.edit(tr("Group %n block(s) into a sub-net", nullptr, static_cast<int>(ids.size())), -1,
                      [&] { id = applySubNetSplit(net, split, rel, name, base.toStdString()); }))
      return refuse(tr("Nothing was grouped"));
  } catch (const std::exception& e) {
    return refuse(QString::fromStdString(e.what()));
  }
  window_.scene()->setNet(&net);  // the new block's ports
  window_.scene()->selectBlocks({id});
  window_.selectionChanged();
  window_.statusBar()->showMessage(
      tr("Grouped %n block(s) into %1 (double-click it to enter)", nullptr, static_cast<int>(ids.size()))
          .arg(QString::fromStdString(rel)),
      8000);
  return {};
}

void SubNetNavigator::groupSelectionWithDialog() {
  if (window_.scene()->selectedBlocks().empty()) {
    window_.statusBar()->showMessage(tr("Select the blocks to group into a sub-net first"), 5000);
    return;
  }
  if (window_.fileName().isEmpty()) {
    auto r = QMessageBox::question(&window_, tr("Save the net first"),
                                   tr("The sub-net is written next to the net, which was never saved. Save it now?"),
                                   QMessageBox::Save | QMessageBox::Cancel);
    if (r != QMessageBox::Save) return;
    QString f = QFileDialog::getSaveFileName(&window_, tr("Save net"), QString(), tr("ImageNets nets (*.inet)"));
    if (f.isEmpty() || !window_.saveFile(f)) return;
  }
  const QDir base(window_.baseDirectory());
  QString stem = "group";
  for (int k = 2; QFileInfo::exists(base.filePath("subnets/" + stem + ".inet")); ++k) stem = QString("group%1").arg(k);
  // The dialog opens in subnets/ beside the net; a folder made for it and not used goes again.
  const QString folder = base.filePath("subnets");
  const bool made = !QFileInfo::exists(folder) && QDir().mkpath(folder);
  QString f = QFileDialog::getSaveFileName(&window_, tr("Save the sub-net as"), QDir(folder).filePath(stem + ".inet"),
                                           tr("ImageNets nets (*.inet)"));
  if (f.isEmpty()) {
    if (made) QDir().rmdir(folder);
    return;
  }
  if (!f.endsWith(".inet")) f += ".inet";
  groupSelection(f);
  if (made) QDir().rmdir(folder);  // only when it stayed empty
}

bool SubNetNavigator::enterSubNet(int blockId) {
  QStatusBar* status = window_.statusBar();
  if (window_.isAttached()) {
    status->showMessage(tr("The sub-nets of a net that runs on an engine elsewhere are not opened here: detach first"), 8000);
    return false;
  }
  const Block* b = window_.net()->block(blockId);
  if (!b || !runsSubNet(b->type())) {
    status->showMessage(tr("Only a Net/SubNet or Net/ForEach block can be entered"), 5000);
    return false;
  }
  if (window_.runner()->isRunning()) {
    status->showMessage(tr("Stop the run before entering a sub-net"), 5000);
    return false;
  }
  const std::string rel = b->param<std::string>("net");
  if (rel.empty()) {
    status->showMessage(tr("'%1' names no .inet file").arg(QString::fromStdString(b->name())), 8000);
    return false;
  }
  const QString path =
      QFileInfo(QString::fromStdString(resolvePath(window_.baseDirectory().toStdString(), rel))).absoluteFilePath();
  for (const Level& l : outer_)
    if (l.doc->file() == path) {
      status->showMessage(tr("%1 is already open above this level").arg(path), 8000);
      return false;
    }
  std::unique_ptr<Net> inner;
  try {
    inner = loadNet(path.toStdString());
  } catch (const std::exception& e) {
    status->showMessage(tr("Cannot enter the sub-net: ") + QString::fromStdString(e.what()), 10000);
    return false;
  }
  // The blocks inside show what they computed in the outer net's last run (until this level
  // runs on its own).
  const Net* ran = subNetInner(*b);
  int adopted = ran ? inner->adoptOutputs(*ran) : 0;
  // Run in an engine process: the values are there; they come a moment after this level is shown.
  RemoteEngine* engine = window_.runner()->remote();
  if (engine && engine->isIsolated() && !b->isDirty()) {
    engine->showSubNetValues(b->name(), inner.get());
    adopted = 1;
  }
  NetView* view = window_.view();
  Level up;
  up.label = label_;
  up.blockId = blockId;
  up.view = view->transform();
  up.centre = view->mapToScene(view->viewport()->rect().center());
  label_ = QString::fromStdString(b->name());
  up.doc = window_.swapShown(std::make_unique<Document>(std::move(inner), path));
  outer_.push_back(std::move(up));
  window_.clearViewer();
  view->resetTransform();
  view->frameAll();
  updateBreadcrumbs();
  window_.updateTitle();
  window_.updateThumbnails();
  status->showMessage(adopted ? tr("Editing the sub-net %1; its blocks show the values of the outer net's last run "
                                   "(F5 runs it on its own); the breadcrumbs above the canvas lead back")
                                    .arg(path)
                              : tr("Editing the sub-net %1; the breadcrumbs above the canvas lead back").arg(path),
                      8000);
  return true;
}

bool SubNetNavigator::leaveTo(int level) {
  level = std::max(level, 0);
  while (depth() > level) {
    if (window_.runner()->isRunning()) {
      window_.statusBar()->showMessage(tr("Stop the run before leaving the sub-net"), 5000);
      return false;
    }
    const QString file = window_.fileName();
    if (!window_.undoStack()->isClean() && !qApp->property("inetQuitting").toBool()) {
      auto r = QMessageBox::question(&window_, tr("Unsaved changes"),
                                     tr("The sub-net %1 has unsaved changes. Save them before going back?").arg(file),
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
      if (r == QMessageBox::Cancel) return false;
      if (r == QMessageBox::Save && !window_.saveFile(file)) return false;
    }
    window_.autosave().remove(file);  // saved, or its changes given up
    Level up = std::move(outer_.back());
    outer_.pop_back();
    label_ = up.label;
    window_.swapShown(std::move(up.doc));  // the inner level goes, its undo stack with it
    reloadSubNetBlocks();
    Net& net = *window_.net();
    window_.scene()->setNet(&net);
    window_.view()->stopFraming();
    window_.view()->setTransform(up.view);
    window_.view()->centerOn(up.centre);
    window_.clearViewer();
    if (net.block(up.blockId)) window_.scene()->selectBlocks({up.blockId});
    window_.selectionChanged();
  }
  updateBreadcrumbs();
  window_.updateTitle();
  return true;
}

void SubNetNavigator::reloadSubNetBlocks() {
  Net& net = *window_.net();
  std::vector<int> subnets;
  for (int id : net.blockIds())
    if (runsSubNet(net.block(id)->type())) subnets.push_back(id);
  if (subnets.empty()) return;
  auto reload = [&net, subnets] {
    for (int id : subnets) {
      Block* b = net.block(id);
      std::vector<std::pair<std::string, ParamValue>> values;
      for (const ParamSpec& p : b->params()) values.emplace_back(p.name, b->paramValue(p.name));
      b->setParam("net", b->paramValue("net"));  // loads the file again: new ports, new parameters
      for (auto& [name, v] : values)             // the values set on this block go down into the reloaded net
        if (name != "net" && b->findParam(name)) {
          try {
            b->setParam(name, v);
          } catch (const std::exception&) {
          }
        }
      std::vector<Link> gone;
      for (const Link& l : net.links()) {
        if (l.toBlock == id && b->inputIndex(l.toPort) < 0 && l.toPort != FeedbackInput) gone.push_back(l);
        if (l.fromBlock == id && b->outputIndex(l.fromPort) < 0 && l.fromPort != HistoryOutput) gone.push_back(l);
      }
      for (const Link& l : gone) net.disconnect(l.toBlock, l.toPort);
    }
  };
  // When the sub-net lost ports, dropping their links is an edit of this level (undoable).
  try {
    if (!window_.edit(tr("Reload the sub-nets"), -1, reload)) net.markAllDirty();
  } catch (const std::exception& e) {
    window_.eventLog()->append(static_cast<int>(LogLevel::Error), -1, {}, QString::fromStdString(e.what()));
  }
}

QStringList SubNetNavigator::breadcrumbs() const {
  QStringList out;
  auto label = [](const QString& l, const QString& file) {
    return !l.isEmpty() ? l : file.isEmpty() ? tr("untitled") : QFileInfo(file).completeBaseName();
  };
  for (const Level& l : outer_) out << label(l.label, l.doc->file());
  out << label(label_, window_.fileName());
  return out;
}

void SubNetNavigator::updateBreadcrumbs() {
  while (QLayoutItem* item = crumbLayout_->takeAt(0)) {
    if (QWidget* w = item->widget()) {
      w->hide();
      w->setObjectName(QString());
      w->deleteLater();
    }
    delete item;
  }
  QStringList names = breadcrumbs();
  for (int i = 0; i < names.size(); ++i) {
    if (i > 0) crumbLayout_->addWidget(new QLabel(QString::fromUtf8("\u203a")));
    auto* b = new QToolButton;
    b->setText(names[i]);
    b->setObjectName(QString("crumb-%1").arg(i));
    b->setAutoRaise(true);
    const bool current = i == names.size() - 1;
    b->setEnabled(!current);
    b->setToolTip(current ? tr("The net shown") : tr("Go back to %1").arg(names[i]));
    if (current) {
      QFont f = b->font();
      f.setBold(true);
      b->setFont(f);
    }
    connect(b, &QToolButton::clicked, this, [this, i] { QTimer::singleShot(0, this, [this, i] { leaveTo(i); }); });
    crumbLayout_->addWidget(b);
  }
  crumbLayout_->addStretch(1);
  crumbs_->setVisible(!outer_.empty());
}

QString SubNetNavigator::exposeParam(int blockId, const QString& param, const QString& as) {
  Net& net = *window_.net();
  Block* b = net.block(blockId);
  if (!b) return tr("no such block");
  if (!b->findParam(param.toStdString()))
    return tr("'%1' has no parameter '%2'").arg(QString::fromStdString(b->name()), param);
  std::string name = as.isEmpty() ? param.toStdString() : as.toStdString();
  if (as.isEmpty()) {
    auto taken = [&net](const std::string& n) {
      for (const ExposedParam& e : net.exposedParams())
        if (e.as == n) return true;
      return n == "net";  // the sub-net block's own parameter
    };
    if (taken(name)) name = b->name() + "_" + param.toStdString();
    for (int k = 2; taken(name); ++k) name = b->name() + "_" + param.toStdString() + std::to_string(k);
  }
  if (name == "net") return tr("'net' is the sub-net block's own parameter; choose another name");
  QString why;
  try {
    window_.edit(tr("Expose %1.%2").arg(QString::fromStdString(b->name()), param), -1, [&] {
      std::string w = net.exposeParam({blockId, param.toStdString(), name});
      if (!w.empty()) throw Error(w);
    });
  } catch (const std::exception& e) {
    why = QString::fromStdString(e.what());
  }
  if (why.isEmpty())
    window_.statusBar()->showMessage(
        tr("%1.%2 is exposed as '%3': Net/SubNet blocks running this net show it once it is saved")
            .arg(QString::fromStdString(b->name()), param, QString::fromStdString(name)),
        8000);
  return why;
}

QString SubNetNavigator::unexposeParam(int blockId, const QString& param) {
  Net& net = *window_.net();
  Block* b = net.block(blockId);
  if (!b) return tr("no such block");
  QString as;
  for (const ExposedParam& e : net.exposedParams())
    if (e.block == blockId && e.param == param.toStdString()) as = QString::fromStdString(e.as);
  if (as.isEmpty()) return tr("%1.%2 is not exposed").arg(QString::fromStdString(b->name()), param);
  window_.edit(tr("Stop exposing %1.%2").arg(QString::fromStdString(b->name()), param), -1,
               [&] { net.unexposeParam(blockId, param.toStdString()); });
  window_.statusBar()->showMessage(
      tr("%1.%2 is no longer exposed: Net/SubNet blocks running this net lose '%3' once it is saved")
          .arg(QString::fromStdString(b->name()), param, as),
      8000);
  return {};
}

int SubNetNavigator::insertNetBlock(const QString& file, QPointF pos) {
  const QString abs = QFileInfo(file).absoluteFilePath();
  if (abs == window_.fileName()) {
    window_.statusBar()->showMessage(tr("A net cannot run itself as a block"), 8000);
    return 0;
  }
  try {
    loadNet(abs.toStdString());
  } catch (const std::exception& e) {
    window_.statusBar()->showMessage(tr("Cannot insert the net: ") + QString::fromStdString(e.what()), 10000);
    return 0;
  }
  const QString base = window_.baseDirectory();
  const std::string rel = (base.isEmpty() ? abs : QDir(base).relativeFilePath(abs)).toStdString();
  std::string name = QFileInfo(abs).completeBaseName().toStdString();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  Net& net = *window_.net();
  int id = 0;
  try {
    window_.edit(tr("Insert %1 as a block").arg(QFileInfo(abs).fileName()), -1, [&] {
      id = net.addBlock(kSubNetType, freeBlockName(net, name));
      Block* b = net.block(id);
      b->setBaseDir(base.toStdString());
      b->setParamText("net", rel);
      net.setPosition(id, pos.x(), pos.y());
    });
  } catch (const std::exception& e) {
    window_.statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
    return 0;
  }
  window_.scene()->setNet(&net);
  window_.scene()->selectBlocks({id});
  window_.selectionChanged();
  return id;
}

void SubNetNavigator::insertNetWithDialog() {
  QString f = QFileDialog::getOpenFileName(&window_, tr("Insert net as block"),
                                           window_.fileName().isEmpty() ? demoDirectory() : window_.baseDirectory(),
                                           tr("ImageNets nets (*.inet)"));
  if (f.isEmpty()) return;
  NetView* view = window_.view();
  int id = insertNetBlock(f, window_.freeSpot(view->mapToScene(view->viewport()->rect().center()) - QPointF(95, 40)));
  if (BlockItem* b = window_.scene()->blockItem(id)) view->ensureVisible(b);
}

}  // namespace inet::designer
