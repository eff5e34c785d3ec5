#include "MainWindow.h"

#include <QApplication>
#include <cstdio>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QKeySequence>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QToolBar>

#include "Commands.h"
#include "NetScene.h"
#include "NetView.h"
#include "PaletteWidget.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/NetFile.h"

#include <opencv2/core.hpp>

namespace inet::designer {

QString demoDirectory() {
  QDir exe(QCoreApplication::applicationDirPath());
  for (const QString& rel : {QString("../share/imagenets/nets"), QString("../../../nets"), QString("../../nets")})
    if (QDir d(exe.filePath(rel)); d.exists() && !d.entryList({"*.inet"}).isEmpty()) return d.canonicalPath();
#ifdef INET_SOURCE_DIR
  return QString(INET_SOURCE_DIR) + "/nets";
#else
  return {};
#endif
}

MainWindow::MainWindow() : net_(std::make_unique<Net>()) {
  scene_ = new NetScene(this);
  view_ = new NetView;
  view_->setScene(scene_);
  setCentralWidget(view_);
  runner_ = new RunController(this);
  buildDocks();
  buildMenus();
  connect(scene_, &NetScene::requestLink, this, [this](Link l) { link(l); });
  connect(scene_, &NetScene::linkRefused, this, [this](QString why) { statusBar()->showMessage(tr("Link refused: ") + why, 8000); });
  connect(scene_, &NetScene::requestMove, this, [this](std::vector<std::pair<int, QPointF>> moves) {
    bool changed = false;
    for (auto& [id, p] : moves) changed = changed || net_->position(id) != std::pair{p.x(), p.y()};
    if (!changed) return;
    edit(tr("Move"), 1, [&] {
      for (auto& [id, p] : moves) net_->setPosition(id, p.x(), p.y());
    });
  });
  connect(scene_, &NetScene::portClicked, this, [this](int id, QString port) { showPort(id, port); });
  connect(scene_, &QGraphicsScene::selectionChanged, this, [this] { selectionChanged(); });
  connect(view_, &NetView::dropBlock, this, [this](QString type, QPointF at) { addBlock(type, at); });
  connect(runner_, &RunController::blockStatus, this, [this](int id, int s, qint64 ns) {
    scene_->setStatus(id, static_cast<BlockStatus>(s), ns);
  });
  connect(runner_, &RunController::finished, this, [this] { onRunFinished(); });
  connect(runner_, &RunController::logEvent, this, &MainWindow::appendLog);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  runner_->setNet(net_.get());
  scene_->setNet(net_.get());
  resize(1400, 860);
  updateTitle();
}

MainWindow::~MainWindow() {
  runner_->stop();
  runner_->setNet(nullptr);
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  palette_ = new PaletteWidget;
  connect(palette_, &PaletteWidget::addBlock, this, [this](QString type) {
    addBlock(type, view_->mapToScene(view_->viewport()->rect().center()));
  });
  dock(tr("Blocks"), palette_, Qt::LeftDockWidgetArea);
  props_ = new PropertyWidget;
  connect(props_, &PropertyWidget::paramEdited, this, [this](int id, QString p, QString v) {
    QString why = setParam(id, p, v);
    if (!why.isEmpty()) statusBar()->showMessage(why, 8000);
  });
  connect(props_, &PropertyWidget::renamed, this, [this](int id, QString name) {
    Block* b = net_->block(id);
    if (!b || b->name() == name.toStdString()) return;
    try {
      edit(tr("Rename"), -1, [&] { net_->renameBlock(id, name.toStdString()); });
    } catch (const std::exception& e) {
      statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
      props_->setBlock(b);
    }
  });
  QDockWidget* propDock = dock(tr("Properties"), props_, Qt::RightDockWidgetArea);
  docs_ = new QTextBrowser;
  QDockWidget* docDock = dock(tr("Documentation"), docs_, Qt::RightDockWidgetArea);
  tabifyDockWidget(propDock, docDock);
  propDock->raise();
  viewer_ = new ViewerWidget;
  QDockWidget* viewDock = dock(tr("Viewer"), viewer_, Qt::RightDockWidgetArea);
  resizeDocks({propDock, viewDock}, {260, 520}, Qt::Vertical);
  resizeDocks({viewDock}, {460}, Qt::Horizontal);
  log_ = new QTableWidget(0, 4);
  log_->setHorizontalHeaderLabels({tr("Time"), tr("Level"), tr("Block"), tr("Message")});
  log_->horizontalHeader()->setStretchLastSection(true);
  log_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  log_->setSelectionBehavior(QAbstractItemView::SelectRows);
  connect(log_, &QTableWidget::cellClicked, this, [this](int row, int) {
    int id = log_->item(row, 2)->data(Qt::UserRole).toInt();
    if (BlockItem* b = scene_->blockItem(id)) {
      scene_->clearSelection();
      b->setSelected(true);
      view_->centerOn(b);
    }
  });
  dock(tr("Event log"), log_, Qt::BottomDockWidgetArea);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (maybeSave()) newNet();
  });
  file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    QString f = QFileDialog::getOpenFileName(this, tr("Open net"), file_.isEmpty() ? demoDirectory() : QFileInfo(file_).path(),
                                             tr("ImageNets nets (*.inet)"));
    if (!f.isEmpty()) openFile(f);
  });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  refreshRecent();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (file_.isEmpty()) {
      QString f = QFileDialog::getSaveFileName(this, tr("Save net"), QString(), tr("ImageNets nets (*.inet)"));
      if (!f.isEmpty()) saveFile(f);
    } else {
      saveFile(file_);
    }
  });
  file->addAction(tr("Save &as..."), QKeySequence::SaveAs, this, [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Save net as"), file_, tr("ImageNets nets (*.inet)"));
    if (!f.isEmpty()) saveFile(f);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, [this] { close(); });

  QMenu* editMenu = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_.createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_.createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  editMenu->addAction(undo);
  editMenu->addAction(redo);
  editMenu->addSeparator();
  QAction* del = editMenu->addAction(tr("&Delete"), this, [this] { deleteSelection(); });
  del->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  editMenu->addAction(tr("Find &block..."), QKeySequence(Qt::CTRL | Qt::Key_F), this, [this] {
    palette_->filterEdit()->setFocus();
    palette_->filterEdit()->selectAll();
  });

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(tr("&Frame all"), QKeySequence(Qt::Key_F), this, [this] { view_->frameAll(); });

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  runAction_ = run->addAction(tr("&Run"), QKeySequence(Qt::Key_F5), this, [this] { runNet(); });
  stopAction_ = run->addAction(tr("&Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5), this, [this] { stopNet(); });
  stopAction_->setEnabled(false);

  QMenu* demos = menuBar()->addMenu(tr("&Demos"));
  QDir d(demoDirectory());
  for (const QFileInfo& fi : d.entryInfoList({"*.inet"}, QDir::Files, QDir::Name)) {
    QString path = fi.absoluteFilePath();
    QAction* a = demos->addAction(fi.completeBaseName(), this, [this, path] {
      if (maybeSave()) openFile(path);
    });
    try {
      auto n = loadNet(path.toStdString());
      a->setToolTip(QString::fromStdString(n->description()));
      a->setStatusTip(QString::fromStdString(n->description()));
    } catch (const std::exception&) {
    }
  }
  demos->setToolTipsVisible(true);

  QToolBar* tb = addToolBar(tr("Run"));
  tb->setObjectName("RunToolBar");
  tb->addAction(runAction_);
  tb->addAction(stopAction_);
  live_ = new QCheckBox(tr("Live"));
  live_->setToolTip(tr("Re-run the blocks a parameter change affects as soon as you change it"));
  tb->addWidget(live_);
  tb->addSeparator();
  tb->addAction(undo);
  tb->addAction(redo);
}

void MainWindow::newNet() {
  runner_->setNet(nullptr);
  net_ = std::make_unique<Net>();
  file_.clear();
  runner_->setNet(net_.get());
  scene_->setNet(net_.get());
  undo_.clear();
  viewer_->clear();
  props_->setBlock(nullptr);
  updateTitle();
}

bool MainWindow::openFile(const QString& path, bool quiet) {
  std::unique_ptr<Net> n;
  try {
    n = loadNet(path.toStdString());
  } catch (const std::exception& e) {
    if (quiet)
      std::fprintf(stderr, "imagenet-designer: %s\n", e.what());
    else
      QMessageBox::warning(this, tr("Cannot open the net"), QString::fromStdString(e.what()));
    appendLog(static_cast<int>(LogLevel::Error), -1, {}, QString::fromStdString(e.what()));
    return false;
  }
  runner_->setNet(nullptr);
  net_ = std::move(n);
  file_ = QFileInfo(path).absoluteFilePath();
  runner_->setNet(net_.get());
  scene_->setNet(net_.get());
  undo_.clear();
  viewer_->clear();
  viewerBlock_ = 0;
  props_->setBlock(nullptr);
  view_->frameAll();
  for (const Problem& p : net_->validate())
    appendLog(static_cast<int>(LogLevel::Warning), p.blockId, {}, QString::fromStdString(p.text));
  addRecent(file_);
  updateTitle();
  statusBar()->showMessage(QString::fromStdString(net_->description()), 15000);
  return true;
}

bool MainWindow::saveFile(const QString& path) {
  try {
    saveNet(*net_, path.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot save the net"), QString::fromStdString(e.what()));
    return false;
  }
  file_ = QFileInfo(path).absoluteFilePath();
  undo_.setClean();
  addRecent(file_);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(file_), 5000);
  return true;
}

bool MainWindow::maybeSave() {
  if (undo_.isClean()) return true;
  auto r = QMessageBox::question(this, tr("Unsaved changes"), tr("The net has unsaved changes. Save them?"),
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (r == QMessageBox::Cancel) return false;
  if (r == QMessageBox::Save) {
    if (file_.isEmpty()) {
      QString f = QFileDialog::getSaveFileName(this, tr("Save net"), QString(), tr("ImageNets nets (*.inet)"));
      return !f.isEmpty() && saveFile(f);
    }
    return saveFile(file_);
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (qApp->property("inetQuitting").toBool() || maybeSave()) {
    runner_->stop();
    e->accept();
  } else {
    e->ignore();
  }
}

void MainWindow::applyText(const std::string& text) {
  std::string base = file_.isEmpty() ? std::string() : QFileInfo(file_).path().toStdString();
  std::unique_ptr<Net> n;
  try {
    n = loadNetFromString(text, file_.isEmpty() ? "untitled.inet" : file_.toStdString(), base);
  } catch (const std::exception& e) {
    appendLog(static_cast<int>(LogLevel::Error), -1, {}, QString::fromStdString(e.what()));
    return;
  }
  runner_->setNet(nullptr);
  net_ = std::move(n);
  runner_->setNet(net_.get());
  scene_->setNet(net_.get());
  props_->setBlock(nullptr);
}

bool MainWindow::edit(const QString& what, int mergeId, const std::function<void()>& change) {
  if (runner_->isRunning()) {
    statusBar()->showMessage(tr("Stop the run before editing the net"), 5000);
    return false;
  }
  std::string before = saveNetToString(*net_);
  change();  // may throw; then nothing was recorded
  std::string after = saveNetToString(*net_);
  if (after == before) return false;
  undo_.push(new NetEditCommand(what, before, after, mergeId, [this](const std::string& t) { applyText(t); }));
  scene_->sync();
  selectionChanged();
  updateTitle();
  return true;
}

int MainWindow::addBlock(const QString& type, QPointF pos) {
  int id = 0;
  try {
    edit(tr("Add %1").arg(type), -1, [&] {
      id = net_->addBlock(type.toStdString());
      net_->setPosition(id, pos.x(), pos.y());
    });
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
    return 0;
  }
  if (BlockItem* b = scene_->blockItem(id)) {
    scene_->clearSelection();
    b->setSelected(true);
  }
  return id;
}

QString MainWindow::link(const Link& l) {
  std::string why;
  edit(tr("Link"), -1, [&] { why = net_->replaceLink(l); });
  if (!why.empty()) statusBar()->showMessage(tr("Link refused: ") + QString::fromStdString(why), 8000);
  return QString::fromStdString(why);
}

QString MainWindow::setParam(int blockId, const QString& param, const QString& value) {
  Block* b = net_->block(blockId);
  if (!b) return tr("no such block");
  QString why;
  try {
    edit(tr("Set %1.%2").arg(QString::fromStdString(b->name()), param), 1000 + blockId,
         [&] { b->setParamText(param.toStdString(), value.toStdString()); });
  } catch (const std::exception& e) {
    why = QString::fromStdString(e.what());
  }
  if (why.isEmpty() && live_ && live_->isChecked()) runNet();
  return why;
}

void MainWindow::deleteSelection() {
  std::vector<int> ids = scene_->selectedBlocks();
  if (ids.empty()) return;
  edit(tr("Delete"), -1, [&] {
    for (int id : ids) net_->removeBlock(id);
  });
}

void MainWindow::selectionChanged() {
  std::vector<int> ids = scene_->selectedBlocks();
  const Block* b = ids.size() == 1 ? net_->block(ids.front()) : nullptr;
  props_->setBlock(b);
  docs_->setHtml(b ? blockDocumentationHtml(b->info()) : QString());
  if (b && !b->outputs().empty()) showPort(b->id(), QString::fromStdString(b->outputs().front().name));
}

void MainWindow::showPort(int blockId, const QString& port) {
  Block* b = net_->block(blockId);
  if (!b) return;
  viewerBlock_ = blockId;
  viewerPort_ = port;
  QString what = QString::fromStdString(b->name()) + "." + port;
  if (b->outputIndex(port.toStdString()) >= 0) {
    viewer_->show(what, b->output(port.toStdString()));
  } else if (runner_->executor()) {
    if (const Value* h = runner_->executor()->history(blockId)) viewer_->show(what, *h);
  }
}

void MainWindow::runNet() {
  if (runner_->isRunning()) return;
  scene_->clearStatus();
  runAction_->setEnabled(false);
  stopAction_->setEnabled(true);
  statusBar()->showMessage(tr("Running..."));
  runner_->run();
}

void MainWindow::stopNet() { runner_->stop(); }

void MainWindow::onRunFinished() {
  runAction_->setEnabled(true);
  stopAction_->setEnabled(false);
  const RunResult& r = runner_->lastResult();
  for (const Problem& p : r.problems) appendLog(static_cast<int>(LogLevel::Error), p.blockId, {}, QString::fromStdString(p.text));
  for (const auto& f : r.feedback) {
    QString line = QString("feedback %1: %2 after %3 iterations (%4)")
                       .arg(QString::fromStdString(f.blockName), toString(f.outcome))
                       .arg(f.iterations)
                       .arg(QString::fromStdString(f.message));
    appendLog(static_cast<int>(LogLevel::Info), f.block, QString::fromStdString(f.blockName), line);
  }
  if (r.status == RunStatus::Invalid) {
    for (const Problem& p : r.problems)
      if (p.blockId > 0) scene_->setStatus(p.blockId, BlockStatus::Failed, 0);
  } else if (runner_->executor()) {
    for (int id : net_->blockIds()) scene_->setStatus(id, runner_->executor()->status(id), runner_->executor()->duration(id).count());
  }
  statusBar()->showMessage(tr("Run %1: %2 blocks ran in %3 ms")
                               .arg(toString(r.status))
                               .arg(r.blocksRun)
                               .arg(static_cast<double>(r.duration.count()) / 1e6, 0, 'f', 1),
                           10000);
  if (!viewerBlock_) {
    // Nothing chosen yet: show the last block whose first output is an image, the net's result.
    const std::vector<int> ids = net_->blockIds();
    for (auto it = ids.rbegin(); it != ids.rend(); ++it) {
      Block* b = net_->block(*it);
      if (!b->outputs().empty() && std::string(b->outputValues()[0].type()) == type::Image) {
        showPort(b->id(), QString::fromStdString(b->outputs()[0].name));
        break;
      }
    }
  }
  if (viewerBlock_) showPort(viewerBlock_, viewerPort_);
  emit runFinished();
}

void MainWindow::appendLog(int level, int blockId, const QString& block, const QString& text) {
  int row = log_->rowCount();
  log_->insertRow(row);
  log_->setItem(row, 0, new QTableWidgetItem(QDateTime::currentDateTime().toString("hh:mm:ss.zzz")));
  log_->setItem(row, 1, new QTableWidgetItem(toString(static_cast<LogLevel>(level))));
  auto* b = new QTableWidgetItem(block);
  b->setData(Qt::UserRole, blockId);
  log_->setItem(row, 2, b);
  log_->setItem(row, 3, new QTableWidgetItem(text));
  if (level >= static_cast<int>(LogLevel::Warning))
    for (int c = 0; c < 4; ++c) log_->item(row, c)->setForeground(level == static_cast<int>(LogLevel::Error) ? QColor("#e53935") : QColor("#fb8c00"));
  log_->scrollToBottom();
}

void MainWindow::updateTitle() {
  QString name = file_.isEmpty() ? tr("untitled") : QFileInfo(file_).fileName();
  setWindowTitle(name + (undo_.isClean() ? "" : " *") + " — ImageNet Designer");
}

void MainWindow::addRecent(const QString& path) {
  QSettings s("ImageNets", "Designer");
  QStringList r = s.value("recent").toStringList();
  r.removeAll(path);
  r.prepend(path);
  while (r.size() > 10) r.removeLast();
  s.setValue("recent", r);
  refreshRecent();
}

void MainWindow::refreshRecent() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  QSettings s("ImageNets", "Designer");
  for (const QString& p : s.value("recent").toStringList())
    recentMenu_->addAction(p, this, [this, p] {
      if (maybeSave()) openFile(p);
    });
}

}  // namespace inet::designer
