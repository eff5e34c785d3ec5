#include "MainWindow.h"

#include <QApplication>
#include <cstdio>
#include <QCheckBox>
#include <QCursor>
#include <QTimer>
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
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>
#include <QMenu>
#include <QUndoGroup>
#include <QInputDialog>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>

#include "Autosave.h"
#include "BlockSearchPopup.h"
#include "Clipboard.h"
#include "DemosMenu.h"
#include "Document.h"
#include "NetScene.h"
#include "NetView.h"
#include "PaletteWidget.h"
#include "PropertyWidget.h"
#include "EngineProcess.h"
#include "RemoteEngine.h"
#include "EventLogWidget.h"
#include "Minimap.h"
#include "ResultViews.h"
#include "RunController.h"
#include "RunDisplay.h"
#include "SubNetNavigator.h"
#include "ViewerWidget.h"
#include "logicnet/PluginManager.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Error.h"
#include "logicnet/NetFile.h"

#include <algorithm>
#include <utility>

namespace inet::designer {

MainWindow::MainWindow() : doc_(std::make_unique<Document>(std::make_unique<Net>())) {
  listenTo(*doc_);
  undoGroup_.addStack(doc_->undoStack());
  undoGroup_.setActiveStack(doc_->undoStack());
  scene_ = new NetScene(this);
  view_ = new NetView;
  view_->setScene(scene_);
  auto* central = new QWidget;
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  navigator_ = std::make_unique<SubNetNavigator>(*this);
  column->addWidget(navigator_->breadcrumbBar());
  column->addWidget(view_, 1);
  setCentralWidget(central);
  runner_ = new RunController(this);
  clipboard_ = std::make_unique<Clipboard>(*this);
  autosave_ = std::make_unique<Autosave>(*this);
  diskWatch_ = new DiskWatch(this);
  diskWatch_->setBusy([this] { return runner_->isRunning() || runner_->isContinuous() || QApplication::activeModalWidget(); });
  connect(diskWatch_, &DiskWatch::changed, this, &MainWindow::askAboutDiskChange);
  connect(diskWatch_, &DiskWatch::removed, this, [this](const QString& file) {
    const QString text = tr("%1 was removed or renamed on disk: the net stays open here, and Save writes it again").arg(file);
    appendLog(static_cast<int>(LogLevel::Warning), -1, {}, text);
    statusBar()->showMessage(text, 15000);
  });
  runDisplay_ = std::make_unique<RunDisplay>(*this);
  buildDocks();
  buildMenus();
  // The scene's requests come from inside its mouse handlers; each edit rebuilds the scene's
  // items, so the edits run once the event is done.
  connect(scene_, &NetScene::requestLink, this, [this](Link l) { QTimer::singleShot(0, this, [this, l] { link(l); }); });
  connect(scene_, &NetScene::linkDroppedOnCanvas, this, [this](int block, QString port, QString typeId, QPointF at) {
    QTimer::singleShot(0, this, [=, this] { openBlockSearch(at, block, port, typeId); });
  });
  connect(view_, &NetView::searchRequested, this, [this](QPointF at) { openBlockSearch(at); });
  search_ = new BlockSearchPopup(this);
  connect(search_, &BlockSearchPopup::chosen, this, [this](QString type) {
    if (searchFromBlock_)
      addLinkedBlock(type, searchAt_, searchFromBlock_, searchFromPort_);
    else
      addBlock(type, searchAt_);
    searchFromBlock_ = 0;
  });
  connect(search_, &BlockSearchPopup::dismissed, this, [this] { searchFromBlock_ = 0; });
  connect(scene_, &NetScene::linkRefused, this, [this](QString why) { statusBar()->showMessage(tr("Link refused: ") + why, 8000); });
  connect(scene_, &NetScene::requestMove, this, [this](std::vector<std::pair<int, QPointF>> moves) {
    QTimer::singleShot(0, this, [this, moves] {
      bool changed = false;
      for (auto& [id, p] : moves) changed = changed || (net()->block(id) && net()->position(id) != std::pair{p.x(), p.y()});
      if (!changed) return;
      const bool moved = edit(tr("Move"), 1, [&] {
        for (auto& [id, p] : moves)
          if (net()->block(id)) net()->setPosition(id, p.x(), p.y());
      });
      if (!moved && !doc_->isEditing()) scene_->sync();  // refused (a run): the blocks go back where the net has them
    });
  });
  connect(scene_, &NetScene::portClicked, this, [this](int id, QString port) { showPort(id, port, true); });
  connect(scene_, &QGraphicsScene::selectionChanged, this, [this] { selectionChanged(); });
  connect(view_, &NetView::dropBlock, this, [this](QString type, QPointF at) { addBlock(type, at); });
  connect(runner_, &RunController::blockStatus, this, [this](int id, int s, qint64 ns) {
    scene_->setStatus(id, static_cast<BlockStatus>(s), ns);
  });
  connect(runner_, &RunController::finished, this, [this] { runDisplay_->passFinished(); });
  // Attached: results of passes this Designer did not start (the engine's application runs them).
  connect(runner_, &RunController::resultsArrived, this, [this] {
    results_->refresh();
    updateThumbnails();
  });
  connect(runner_, &RunController::continuousEnded, this, [this] { runDisplay_->continuousEnded(); });
  connect(runDisplay_.get(), &RunDisplay::passShown, this, &MainWindow::runFinished);
  connect(runner_, &RunController::logEvent, this, &MainWindow::appendLog);
  connect(&undoGroup_, &QUndoGroup::cleanChanged, this, [this] { updateTitle(); });
  connect(scene_, &NetScene::blockDoubleClicked, this, [this](int id) {
    const Block* b = net()->block(id);
    if (b && runsSubNet(b->type())) QTimer::singleShot(0, this, [this, id] { enterSubNet(id); });
  });
  connect(scene_, &NetScene::blockContextMenu, this, [this](int id, QPoint at) {
    QTimer::singleShot(0, this, [this, id, at] { showBlockMenu(id, at); });
  });
  runner_->setNet(net());
  scene_->setNet(net());
  results_->setNet(net());
  setIsolatedRuns(QSettings("ImageNets", "Designer").value("isolatedRuns", true).toBool());
  resize(1400, 860);
  updateTitle();
}

Net* MainWindow::net() const { return doc_->net(); }

QUndoStack* MainWindow::undoStack() { return doc_->undoStack(); }

QString MainWindow::fileName() const { return doc_->file(); }

MainWindow::~MainWindow() {
  detach();  // the engine's run goes on
  runner_->stop();
  // The scene goes after the net: it must not report the loss of its items to this window.
  disconnect(scene_, nullptr, this, nullptr);
  scene_->setNet(nullptr);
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
    int id = addBlock(type, freeSpot(view_->mapToScene(view_->viewport()->rect().center()) - QPointF(95, 40)));
    if (BlockItem* b = scene_->blockItem(id)) view_->ensureVisible(b);
  });
  dock(tr("Blocks"), palette_, Qt::LeftDockWidgetArea);
  props_ = new PropertyWidget;
  // Queued: the edit rebuilds the scene and the editors, and an editor that loses the focus
  // while it goes reports its value once more; that must not start an edit inside this one.
  connect(props_, &PropertyWidget::paramEdited, this, [this](int id, QString p, QString v) {
    QString why = setParam(id, p, v);
    if (!why.isEmpty()) statusBar()->showMessage(why, 8000);
  }, Qt::QueuedConnection);
  connect(props_, &PropertyWidget::feedbackEdited, this, [this](FeedbackRule r) {
    Block* b = net()->block(r.block);
    if (!b) return;
    try {
      edit(tr("Feedback on %1").arg(QString::fromStdString(b->name())), -1, [&] {
        std::string why = net()->setFeedback(r);
        if (!why.empty()) throw Error(why);
      });
    } catch (const std::exception& e) {
      statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
      selectionChanged();  // the editors show the rule as it still is
    }
  }, Qt::QueuedConnection);  // after the editor's own event: the edit rebuilds the editors
  connect(props_, &PropertyWidget::feedbackRemoved, this, [this](int id) {
    Block* b = net()->block(id);
    if (!b) return;
    edit(tr("Remove the feedback loop on %1").arg(QString::fromStdString(b->name())), -1,
         [&] { net()->removeFeedback(id); });
  }, Qt::QueuedConnection);
  connect(props_, &PropertyWidget::renamed, this, [this](int id, QString name) {
    Block* b = net()->block(id);
    if (!b || b->name() == name.toStdString()) return;
    try {
      edit(tr("Rename"), -1, [&] { net()->renameBlock(id, name.toStdString()); });
    } catch (const std::exception& e) {
      statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
      props_->setNet(net());
  props_->setBlock(b);
    }
  });
  connect(props_, &PropertyWidget::exposeRequested, this, [this](int id, QString param) {
    QString why = exposeParam(id, param);
    if (!why.isEmpty()) statusBar()->showMessage(why, 8000);
  }, Qt::QueuedConnection);
  connect(props_, &PropertyWidget::unexposeRequested, this, [this](int id, QString param) {
    QString why = unexposeParam(id, param);
    if (!why.isEmpty()) statusBar()->showMessage(why, 8000);
  }, Qt::QueuedConnection);
  QDockWidget* propDock = dock(tr("Properties"), props_, Qt::RightDockWidgetArea);
  docs_ = new QTextBrowser;
  QDockWidget* docDock = dock(tr("Documentation"), docs_, Qt::RightDockWidgetArea);
  tabifyDockWidget(propDock, docDock);
  propDock->raise();
  viewer_ = new ViewerWidget;
  QDockWidget* viewDock = dock(tr("Viewer"), viewer_, Qt::RightDockWidgetArea);
  resizeDocks({propDock, viewDock}, {260, 520}, Qt::Vertical);
  resizeDocks({viewDock}, {460}, Qt::Horizontal);
  results_ = new ResultViews(this, viewer_, view_, runner_);
  eventLog_ = new EventLogWidget;
  connect(eventLog_, &EventLogWidget::blockActivated, this, [this](int id) {
    if (BlockItem* b = scene_->blockItem(id)) {
      scene_->clearSelection();
      b->setSelected(true);
      view_->stopFraming();
      view_->centerOn(b);
    }
  });
  dock(tr("Event log"), eventLog_, Qt::BottomDockWidgetArea);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (maybeSave()) newNet();
  });
  file->addAction(tr("&Open..."), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString& shown = doc_->file();
    QString f = QFileDialog::getOpenFileName(this, tr("Open net"), shown.isEmpty() ? demoDirectory() : QFileInfo(shown).path(),
                                             tr("ImageNets nets (*.inet)"));
    if (!f.isEmpty()) openFile(f);
  });
  recentMenu_ = file->addMenu(tr("Open &recent"));
  refreshRecent();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (doc_->file().isEmpty()) {
      QString f = QFileDialog::getSaveFileName(this, tr("Save net"), QString(), tr("ImageNets nets (*.inet)"));
      if (!f.isEmpty()) saveFile(f);
    } else {
      saveFile(doc_->file());
    }
  });
  file->addAction(tr("Save &as..."), QKeySequence::SaveAs, this, [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Save net as"), doc_->file(), tr("ImageNets nets (*.inet)"));
    if (!f.isEmpty()) saveFile(f);
  });
  file->addSeparator();
  QAction* autosave = file->addAction(tr("Auto&save every..."), this, [this] {
    bool ok = false;
    int s = QInputDialog::getInt(this, tr("Autosave"), tr("Seconds between autosaves of unsaved changes (0: never)"),
                                 autosave_->interval(), 0, 3600, 10, &ok);
    if (!ok) return;
    setAutosaveInterval(s);
    QSettings("ImageNets", "Designer").setValue("autosaveSeconds", s);
  });
  autosave->setStatusTip(tr("How often unsaved changes are written to the autosave folder"));
  file->addSeparator();
  file->addAction(tr("Attach to &engine..."), this, [this] {
    QDialog d(this);
    d.setWindowTitle(tr("Attach to engine"));
    auto* form = new QFormLayout(&d);
    auto* address = new QLineEdit(QSettings("ImageNets", "Designer").value("engineAddress", "127.0.0.1:50051").toString());
    auto* token = new QLineEdit;
    token->setEchoMode(QLineEdit::Password);
    token->setPlaceholderText(tr("needed unless the engine listens on loopback"));
    form->addRow(new QLabel(tr("The net that runs on an engine (inet-run NET --serve ADDRESS, or an application's\n"
                               "server) is shown here; runs and edits go to the engine.")));
    form->addRow(tr("&Address:"), address);
    form->addRow(tr("&Token:"), token);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (d.exec() != QDialog::Accepted || !maybeSave()) return;
    QSettings("ImageNets", "Designer").setValue("engineAddress", address->text());
    attach(address->text().trimmed(), token->text());
  });
  detachAction_ = file->addAction(tr("&Detach from engine"), this, [this] { detach(); });
  detachAction_->setEnabled(false);
  detachAction_->setStatusTip(tr("Leave the engine: its net goes on running there, and stays here as a net of your own"));
  file->addSeparator();
  QAction* insert = file->addAction(tr("&Insert net as block..."), this, [this] { navigator_->insertNetWithDialog(); });
  insert->setStatusTip(tr("Add a Net/SubNet block that runs an .inet file"));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, [this] { close(); });

  QMenu* editMenu = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoGroup_.createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoGroup_.createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  editMenu->addAction(undo);
  editMenu->addAction(redo);
  editMenu->addSeparator();
  QAction* cut = editMenu->addAction(tr("Cu&t"), QKeySequence::Cut, this, [this] { cutSelection(); });
  cut->setStatusTip(tr("Remove the selected blocks and put them, with the links among them, on the clipboard"));
  QAction* copy = editMenu->addAction(tr("&Copy"), QKeySequence::Copy, this, [this] { copySelection(); });
  copy->setStatusTip(tr("Put the selected blocks, with the links among them, on the clipboard as .inet text"));
  QAction* paste = editMenu->addAction(tr("&Paste"), QKeySequence::Paste, this, [this] { pasteClipboard(); });
  paste->setStatusTip(tr("Add the blocks on the clipboard, with new names, next to where they were"));
  QAction* dup = editMenu->addAction(tr("D&uplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), this, [this] { duplicateSelection(); });
  dup->setStatusTip(tr("Add a copy of the selected blocks next to them"));
  QAction* del = editMenu->addAction(tr("&Delete"), this, [this] { deleteSelection(); });
  editMenu->addAction(tr("Select &all"), QKeySequence::SelectAll, this, [this] { scene_->selectBlocks(net()->blockIds()); });
  del->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  editMenu->addSeparator();
  QAction* group = editMenu->addAction(tr("&Group into sub-net..."), QKeySequence(Qt::CTRL | Qt::Key_G), this,
                                       [this] { navigator_->groupSelectionWithDialog(); });
  group->setStatusTip(tr("Move the selected blocks into a new net run by one Net/SubNet block"));
  QAction* enter = editMenu->addAction(tr("&Enter sub-net"), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
    std::vector<int> ids = scene_->selectedBlocks();
    if (ids.size() == 1) enterSubNet(ids.front());
    else statusBar()->showMessage(tr("Select one Net/SubNet block to enter"), 5000);
  });
  enter->setStatusTip(tr("Show the net of the selected Net/SubNet block (also: double-click it)"));
  QAction* up = editMenu->addAction(tr("&Leave sub-net"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), this, [this] {
    if (depth() > 0) leaveTo(depth() - 1);
  });
  up->setStatusTip(tr("Go back to the net that contains this sub-net"));
  editMenu->addSeparator();
  editMenu->addAction(tr("&Add block at the cursor (Tab on the canvas)"), this, [this] {
    QPoint at = view_->viewport()->mapFromGlobal(QCursor::pos());
    if (!view_->viewport()->rect().contains(at)) at = view_->viewport()->rect().center();
    openBlockSearch(view_->mapToScene(at));
  });
  editMenu->addAction(tr("Find &block..."), QKeySequence(Qt::CTRL | Qt::Key_F), this, [this] {
    palette_->filterEdit()->setFocus();
    palette_->filterEdit()->selectAll();
  });

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(tr("&Frame all"), QKeySequence(Qt::Key_F), this, [this] { view_->frameAll(); });
  viewMenu->addSeparator();
  QAction* overview = viewMenu->addAction(tr("&Overview map"));
  overview->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  overview->setCheckable(true);
  overview->setChecked(false);  // it covers a corner of the canvas: shown on request
  connect(overview, &QAction::toggled, results_->minimap(), &QWidget::setVisible);
  viewMenu->addAction(results_->view3DDock()->toggleViewAction());
  viewMenu->addAction(tr("New &viewer"), this, [this] { results_->addViewer(); });
  viewMenu->addSeparator();
  thumbnailsAction_ = viewMenu->addAction(tr("Block &thumbnails"));
  thumbnailsAction_->setCheckable(true);
  thumbnailsAction_->setStatusTip(tr("Show a small picture of each block's image output under its ports, made after each run"));
  thumbnailsAction_->setChecked(QSettings("ImageNets", "Designer").value("thumbnails", false).toBool());
  scene_->setThumbnails(thumbnailsAction_->isChecked());
  connect(thumbnailsAction_, &QAction::toggled, this, [this](bool on) {
    QSettings("ImageNets", "Designer").setValue("thumbnails", on);
    scene_->setThumbnails(on);
    if (on && !runner_->isRunning()) updateThumbnails();
  });

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  runAction_ = run->addAction(tr("&Run"), QKeySequence(Qt::Key_F5), this, [this] { runNet(); });
  stopAction_ = run->addAction(tr("&Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5), this, [this] { stopNet(); });
  stopAction_->setEnabled(false);
  continuousAction_ = run->addAction(tr("Run &continuously"));
  continuousAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F5));
  continuousAction_->setCheckable(true);
  continuousAction_->setToolTip(tr("Run pass after pass (a video frame by frame) until Stop, a failure or the end of the stream"));
  continuousAction_->setStatusTip(continuousAction_->toolTip());
  connect(continuousAction_, &QAction::toggled, this, [this](bool on) { runContinuously(on); });
  run->addSeparator();
  isolatedAction_ = run->addAction(tr("Run in a separate &process"));
  isolatedAction_->setCheckable(true);
  isolatedAction_->setChecked(isolatedRuns());
  isolatedAction_->setStatusTip(tr("Nets run in an engine process of their own: a block that crashes, hangs or exhausts the "
                                   "memory takes that process down, never the Designer"));
  connect(isolatedAction_, &QAction::toggled, this, [this](bool on) {
    setIsolatedRuns(on);
    QSettings("ImageNets", "Designer").setValue("isolatedRuns", isolatedRuns());
  });
  run->addAction(tr("Engine &limits..."), this, [this] {
    QDialog d(this);
    d.setWindowTitle(tr("Engine limits"));
    auto* form = new QFormLayout(&d);
    const EngineProcess::Limits now = engineProcess_ ? engineProcess_->limits() : EngineProcess::savedLimits();
    form->addRow(new QLabel(tr("Limits of the engine process that runs the nets (Run in a separate process).\n"
                               "A block that exhausts the memory fails; one that runs too long ends the process.")));
    auto* memory = new QSpinBox;
    memory->setRange(0, 1 << 24);
    memory->setSuffix(tr(" MiB"));
    memory->setSpecialValueText(tr("3/4 of the machine (%1 MiB)").arg(EngineProcess::defaultMemoryLimitMiB()));
    memory->setValue(now.memoryLimitMiB);
    auto* time = new QSpinBox;
    time->setRange(0, 24 * 3600);
    time->setSuffix(tr(" s"));
    time->setSpecialValueText(tr("none"));
    time->setValue(now.blockTimeLimitSeconds);
    form->addRow(tr("&Memory:"), memory);
    form->addRow(tr("A block may run for at &most:"), time);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (d.exec() != QDialog::Accepted) return;
    const EngineProcess::Limits l{memory->value(), time->value()};
    EngineProcess::saveLimits(l);
    if (engineProcess_ && !runner_->isRunning() && !runner_->isContinuous()) {
      if (runner_->remote() && runner_->remote() == engineProcess_->current()) runner_->attach(nullptr);
      engineProcess_->setLimits(l);  // the next run starts an engine with them
    }
  });

  demos_ = new DemosMenu(demoDirectory(), this);
  menuBar()->addMenu(demos_);
  connect(demos_, &DemosMenu::openRequested, this, [this](const QString& path) {
    if (maybeSave()) openFile(path);
  });

  QToolBar* tb = addToolBar(tr("Run"));
  tb->setObjectName("RunToolBar");
  tb->addAction(runAction_);
  tb->addAction(continuousAction_);
  tb->addAction(stopAction_);
  live_ = new QCheckBox(tr("Live"));
  live_->setToolTip(tr("Re-run the blocks a parameter change affects as soon as you change it"));
  tb->addWidget(live_);
  tb->addSeparator();
  tb->addAction(undo);
  tb->addAction(redo);
}

void MainWindow::setNetShown(std::unique_ptr<Net> n, ResultViews::Keep keep) {
  runner_->setNet(nullptr);
  doc_->setNet(std::move(n));
  showNet(keep);
}

void MainWindow::showNet(ResultViews::Keep keep) {
  runner_->setNet(net());
  scene_->setNet(net());
  results_->setNet(net(), keep);
  props_->setNet(net());
  props_->setBlock(nullptr);
}

void MainWindow::newNet() {
  if (runner_->isRunning() || runner_->isContinuous()) {
    statusBar()->showMessage(tr("Stop the run before starting a new net"), 5000);
    return;
  }
  // Unsaved levels were asked about before (maybeSave); their edits go.
  detach();
  runner_->setNet(nullptr);
  navigator_->forgetLevels();
  doc_->undoStack()->clear();
  undoGroup_.setActiveStack(doc_->undoStack());
  setNetShown(std::make_unique<Net>());
  doc_->setFile({});
  clearViewer();
  navigator_->updateBreadcrumbs();
  updateTitle();
}

bool MainWindow::openFile(const QString& path, bool quiet) {
  if (runner_->isRunning() || runner_->isContinuous()) {  // the run reads the net shown
    statusBar()->showMessage(tr("Stop the run before opening another net"), 5000);
    return false;
  }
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
  detach();
  runner_->setNet(nullptr);
  // The same file again (File > Open of the net shown): the viewers keep their ports, shown
  // out of date until the net runs.
  const bool again =
      navigator_->depth() == 0 && !doc_->file().isEmpty() && QFileInfo(path).absoluteFilePath() == doc_->file();
  navigator_->forgetLevels();  // open replaces every level (maybeSave asked about them before)
  undoGroup_.setActiveStack(doc_->undoStack());
  setNetShown(std::move(n), again ? ResultViews::Keep::PortsOutOfDate : ResultViews::Keep::Nothing);
  doc_->setFile(QFileInfo(path).absoluteFilePath());
  doc_->undoStack()->clear();
  diskWatch_->watch(doc_->file());
  diskWatch_->takeAsKnown();  // (the same file opened again: as it is now)
  if (!again) clearViewer();
  navigator_->updateBreadcrumbs();
  view_->frameAll();
  for (const Problem& p : net()->validate()) runDisplay_->logProblem(LogLevel::Warning, p);
  addRecent(doc_->file());
  updateTitle();
  statusBar()->showMessage(QString::fromStdString(net()->description()), 15000);
  return true;
}

bool MainWindow::saveFile(const QString& path) {
  try {
    saveNet(*net(), path.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot save the net"), QString::fromStdString(e.what()));
    return false;
  }
  const QString was = doc_->file();
  doc_->setFile(QFileInfo(path).absoluteFilePath());
  doc_->setSaved();
  diskWatch_->watch(doc_->file());
  diskWatch_->takeAsKnown();  // (this window's own bytes: no question about them)
  autosave_->remove(was);
  autosave_->remove(doc_->file());
  addRecent(doc_->file());
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(doc_->file()), 5000);
  return true;
}

bool MainWindow::maybeSave() {
  if (!leaveTo(0)) return false;
  if (!doc_->isModified()) return true;
  auto r = QMessageBox::question(this, tr("Unsaved changes"), tr("The net has unsaved changes. Save them?"),
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (r == QMessageBox::Cancel) return false;
  if (r == QMessageBox::Save) {
    if (doc_->file().isEmpty()) {
      QString f = QFileDialog::getSaveFileName(this, tr("Save net"), QString(), tr("ImageNets nets (*.inet)"));
      return !f.isEmpty() && saveFile(f);
    }
    return saveFile(doc_->file());
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (qApp->property("inetQuitting").toBool() || maybeSave()) {
    detach();  // the engine's run goes on
    runner_->stop();
    e->accept();
    autosave_->removeAll();  // a clean exit: what was autosaved is either saved or given up now
  } else {
    e->ignore();
  }
}

bool MainWindow::attach(const QString& address, const QString& token, bool quiet) {
  auto fail = [&](const QString& why) {
    if (quiet)
      std::fprintf(stderr, "imagenet-designer: %s\n", why.toUtf8().constData());
    else
      QMessageBox::warning(this, tr("Cannot attach to the engine"), why);
    appendLog(static_cast<int>(LogLevel::Error), -1, {}, why);
    return false;
  };
  if (!remote_ && (runner_->isRunning() || runner_->isContinuous())) return fail(tr("Stop the run before attaching to an engine"));
  std::unique_ptr<RemoteEngine> engine;
  std::unique_ptr<Net> n;
  std::vector<std::string> leftOut;
  try {
    engine = std::make_unique<RemoteEngine>(address, token);
    // Sub-nets and relative paths resolve as on the engine's machine, where they exist here.
    const std::string file = engine->net().fileName;
    const std::string dir = file.empty() ? std::string() : QFileInfo(QString::fromStdString(file)).absolutePath().toStdString();
    n = loadNetFromStringKeepingWhatFits(engine->net().text, address.toStdString(), dir, leftOut);
  } catch (const std::exception& e) {
    return fail(tr("The engine at %1: %2").arg(address, QString::fromStdString(e.what())));
  }
  detach();
  runner_->setNet(nullptr);
  navigator_->forgetLevels();
  undoGroup_.setActiveStack(doc_->undoStack());
  remote_ = std::move(engine);
  runner_->attach(remote_.get());
  setNetShown(std::move(n));
  doc_->setFile({});
  doc_->undoStack()->clear();
  clearViewer();
  navigator_->updateBreadcrumbs();
  connect(remote_.get(), &RemoteEngine::connectionChanged, this, [this](bool connected, const QString& why) {
    updateWhere();
    appendLog(static_cast<int>(connected ? LogLevel::Info : LogLevel::Warning), -1, {},
              connected ? tr("Connected again to the engine at %1").arg(remote_->address())
                        : tr("Lost the engine at %1 (%2): retrying every second; the net shown is kept").arg(remote_->address(), why));
  });
  for (const std::string& l : leftOut) appendLog(static_cast<int>(LogLevel::Warning), -1, {}, QString::fromStdString(l));
  appendLog(static_cast<int>(LogLevel::Info), -1, {},
            tr("Attached to the engine at %1, %2: the net runs there%3")
                .arg(remote_->address(), remote_->host(), remote_->net().running ? tr(" (running now)") : QString()));
  detachAction_->setEnabled(true);
  updateWhere();
  updateTitle();
  return true;
}

void MainWindow::detach() {
  if (!remote_) return;
  const QString address = remote_->address();
  runner_->attach(nullptr);
  remote_.reset();
  runner_->setNet(net());
  if (detachAction_) detachAction_->setEnabled(false);
  appendLog(static_cast<int>(LogLevel::Info), -1, {}, tr("Detached from the engine at %1: its net goes on running there").arg(address));
  updateWhere();
  updateTitle();
}

QString MainWindow::whereText() const {
  if (!remote_) return {};
  return remote_->isConnected() ? tr("Runs on %1 at %2").arg(remote_->host(), remote_->address())
                                : tr("Lost the engine at %1: retrying").arg(remote_->address());
}

void MainWindow::updateWhere() {
  if (!where_) {
    where_ = new QLabel;
    statusBar()->addPermanentWidget(where_);
  }
  where_->setText(whereText());
  where_->setStyleSheet(remote_ && !remote_->isConnected() ? "color: #c62828; font-weight: bold" : "");
  where_->setVisible(remote_ != nullptr);
}

void MainWindow::refreshViewsSoon() {
  QTimer::singleShot(0, this, [this] {
    if (!runner_->isRunning()) results_->refresh();  // a run refreshes them when it ends
  });
}

bool MainWindow::edit(const QString& what, int mergeId, const std::function<void()>& change) {
  return doc_->edit(what, mergeId, change);
}

void MainWindow::listenTo(Document& doc) {
  connect(&doc, &Document::refused, this, [this](const QString& why) { statusBar()->showMessage(why, 5000); });
  connect(&doc, &Document::edited, this, [this] {
    scene_->sync();
    selectionChanged();
    updateTitle();
    refreshViewsSoon();
  });
  connect(&doc, &Document::stepped, this, [this] {
    // The step changed only what it names: the canvas updates those items (the net told it),
    // every other block keeps its result.
    scene_->sync();
    selectionChanged();
    updateTitle();
    runLive();  // an undo or redo is an edit like any other
    // No viewer goes on showing a value the net does not have as if it were current: a block
    // the step changed, or one after it, is out of date until it runs again; one the step
    // removed says so.
    refreshViewsSoon();
  });
  connect(&doc, &Document::logged, this, [this](int level, const QString& text) { appendLog(level, -1, {}, text); });
}

int MainWindow::addBlock(const QString& type, QPointF pos) {
  int id = 0;
  try {
    edit(tr("Add %1").arg(type), -1, [&] {
      id = net()->addBlock(type.toStdString());
      net()->setPosition(id, pos.x(), pos.y());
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
  edit(tr("Link"), -1, [&] { why = net()->replaceLink(l); });
  if (!why.empty()) statusBar()->showMessage(tr("Link refused: ") + QString::fromStdString(why), 8000);
  return QString::fromStdString(why);
}

QString MainWindow::setParam(int blockId, const QString& param, const QString& value) {
  Block* b = net()->block(blockId);
  if (!b) return tr("no such block");
  const ParamSpec* spec = b->findParam(param.toStdString());
  if (!spec) return tr("'%1' has no parameter '%2'").arg(QString::fromStdString(b->name()), param);
  std::string error;
  std::optional<ParamValue> v = spec->parse(value.toStdString(), error);
  // An editor that reports the value the parameter already has (it lost the focus, or Return
  // was pressed twice) is not an edit: no undo step, and a default is not written out.
  if (v && *v == b->paramValue(spec->name)) return {};
  QString why;
  bool done = false;
  try {
    done = edit(tr("Set %1.%2").arg(QString::fromStdString(b->name()), param), 1000 + blockId,
                [&] { b->setParamText(param.toStdString(), value.toStdString()); });
  } catch (const std::exception& e) {
    why = QString::fromStdString(e.what());
  }
  if (done && runner_->isRunning())
    statusBar()->showMessage(tr("%1.%2 = %3 from the next pass on").arg(QString::fromStdString(b->name()), param, value), 3000);
  if (done) runLive();
  return why;
}

int MainWindow::addLinkedBlock(const QString& type, QPointF pos, int fromBlock, const QString& fromPort) {
  Block* from = net()->block(fromBlock);
  if (!from) return 0;
  int id = 0;
  try {
    bool done = edit(tr("Add %1 linked to %2.%3").arg(type, QString::fromStdString(from->name()), fromPort), -1, [&] {
      id = net()->addBlock(type.toStdString());
      net()->setPosition(id, pos.x(), pos.y() - 38);  // its first input about where the link was dropped
      for (const PortSpec& p : net()->block(id)->inputs()) {
        Link l{fromBlock, fromPort.toStdString(), id, p.name, false};
        if (net()->checkLink(l).empty() && net()->connect(l).empty()) return;
      }
      throw Error("no input of " + type.toStdString() + " accepts " + from->name() + "." + fromPort.toStdString());
    });
    if (!done) return 0;
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
    return 0;
  }
  scene_->selectBlocks({id});
  return id;
}

QPointF MainWindow::freeSpot(QPointF pos) const {
  for (int tries = 0; tries < 200; ++tries) {
    QRectF want(pos - QPointF(30, 30), QSizeF(190 + 60, 90 + 60));
    bool taken = false;
    for (int id : net()->blockIds())
      if (BlockItem* b = scene_->blockItem(id); b && b->sceneBoundingRect().intersects(want)) taken = true;
    if (!taken) return pos;
    pos.rx() += 250;
  }
  return pos;
}

std::string MainWindow::selectionText() const { return clipboard_->selectionText(); }

std::vector<int> MainWindow::pasteText(const std::string& text, QPointF offset, const QString& what) {
  return clipboard_->pasteText(text, offset, what);
}

void MainWindow::copySelection() { clipboard_->copy(); }

void MainWindow::cutSelection() { clipboard_->cut(); }

void MainWindow::pasteClipboard() { clipboard_->paste(); }

void MainWindow::duplicateSelection() { clipboard_->duplicate(); }

void MainWindow::openBlockSearch(QPointF scenePos, int fromBlock, const QString& fromPort, const QString& typeId) {
  searchAt_ = scenePos;
  searchFromBlock_ = fromBlock;
  searchFromPort_ = fromPort;
  QPoint at = view_->viewport()->mapToGlobal(view_->mapFromScene(scenePos));
  search_->open(at, typeId.toStdString());
  if (fromBlock) statusBar()->showMessage(tr("Choose a block that takes %1 (%2)").arg(fromPort, typeId), 8000);
}

void MainWindow::deleteSelection() {
  std::vector<int> ids = scene_->selectedBlocks();
  std::vector<Link> links = scene_->selectedLinks();
  if (ids.empty() && links.empty()) return;
  edit(ids.empty() ? (links.size() == 1 ? tr("Remove link") : tr("Remove links")) : tr("Delete"), -1, [&] {
    for (const Link& l : links) net()->disconnect(l.toBlock, l.toPort);
    for (int id : ids) net()->removeBlock(id);
  });
}

void MainWindow::selectionChanged() {
  std::vector<int> ids = scene_->selectedBlocks();
  const Block* b = ids.size() == 1 ? net()->block(ids.front()) : nullptr;
  props_->setNet(net());
  props_->setBlock(b);
  docs_->setHtml(b ? blockDocumentationHtml(b->info()) : QString());
  if (b && !b->outputs().empty()) showPort(b->id(), QString::fromStdString(b->outputs().front().name));
}

void MainWindow::showPort(int blockId, const QString& port, bool in3D) {
  if (!net()->block(blockId)) return;
  runDisplay_->setViewerBlock(blockId);
  using Mode = ResultViews::Show3D;
  Mode mode = !in3D ? Mode::No : (QGuiApplication::keyboardModifiers() & Qt::ShiftModifier) ? Mode::Force : Mode::Spatial;
  results_->showPort(blockId, port, mode);
}

bool MainWindow::runNet() {
  if (runner_->isRunning() || runner_->isContinuous()) return false;
  if (!runDisplay_->checkBeforeRun()) return false;
  if (!prepareRun()) return false;
  runDisplay_->passStarting();
  runner_->run();
  return true;
}

void MainWindow::runLive() {
  // Live: the blocks an edit affects run again at once; a single pass going on is cancelled and
  // started again with the edit (a continuous run takes it with its next pass).
  if (!live_ || !live_->isChecked() || runner_->isContinuous()) return;
  if (runner_->isRunning())
    runner_->restart();
  else
    runNet();
}

void MainWindow::stopNet() {
  runDisplay_->stopping();
  runner_->stop();
}

bool MainWindow::hasStreamSource() const {
  for (int id : net()->blockIds())
    if (net()->block(id)->info().has(Stream)) return true;
  return false;
}

void MainWindow::runContinuously(bool on) {
  if (!on) {
    if (runner_->isContinuous()) stopNet();
    return;
  }
  if (runner_->isContinuous()) return;
  if (runner_->isRunning()) {  // a single pass is going on
    runDisplay_->showContinuous(false);
    statusBar()->showMessage(tr("Wait for the pass to end (or stop it) before running continuously"), 5000);
    return;
  }
  if (!runDisplay_->checkBeforeRun() || !prepareRun()) {
    runDisplay_->showContinuous(false);
    return;
  }
  // A net without a stream source gives the same result every pass until a parameter changes:
  // at most 50 passes a second then, so that it does not keep a core busy for nothing.
  runner_->setMinimumPeriod(hasStreamSource() ? 0 : 20);
  runDisplay_->continuousStarting();
  runner_->startContinuous();
}

void MainWindow::updateThumbnails() { runDisplay_->updateThumbnails(); }

void MainWindow::setIsolatedRuns(bool on) {
  if (on == isolatedRuns()) return;
  if (runner_->isRunning() || runner_->isContinuous()) {
    statusBar()->showMessage(tr("Stop the run before changing where nets run"), 5000);
    if (isolatedAction_) isolatedAction_->setChecked(isolatedRuns());
    return;
  }
  if (on) {
    engineProcess_ = new EngineProcess(this);
    connect(engineProcess_, &EngineProcess::ended, this, &MainWindow::engineEnded);
    connect(engineProcess_, &EngineProcess::failed, this, [this](const QString& why) {
      appendLog(static_cast<int>(LogLevel::Warning), -1, {},
                tr("The engine process does not start (%1): the first run tries again").arg(why));
    });
    // The first run finds it serving (started once the event loop runs: a choice made on the
    // command line right after the window is made starts none). Not later: a run that came
    // first would wait for the start on the GUI thread.
    QTimer::singleShot(0, engineProcess_, &EngineProcess::startInBackground);
  } else {
    if (engineProcess_ && runner_->remote() && runner_->remote() == engineProcess_->current()) runner_->attach(nullptr);
    delete engineProcess_;
    engineProcess_ = nullptr;
  }
  if (isolatedAction_) isolatedAction_->setChecked(on);
}

bool MainWindow::prepareRun() {
  if (remote_ || !engineProcess_) return true;  // attached to an engine elsewhere, or runs here
  const QString file = doc_->file().isEmpty() ? QString() : QFileInfo(doc_->file()).absoluteFilePath();
  RemoteEngine* current = engineProcess_->current();
  if (current && runner_->remote() == current) {
    current->setFileName(file);
    return true;
  }
  try {
    const bool starting = current == nullptr || !runner_->remote();
    RemoteEngine* engine = engineProcess_->engine(net(), file);
    runner_->attach(engine);
    if (starting)
      appendLog(static_cast<int>(LogLevel::Info), -1, {},
                tr("Nets run in an engine process of their own (pid %1, started in %2 ms): a block that crashes cannot "
                   "take the Designer down")
                    .arg(engineProcess_->pid())
                    .arg(engineProcess_->lastStartMs()));
    return true;
  } catch (const std::exception& e) {
    // The run goes on here rather than not at all.
    if (runner_->remote()) runner_->attach(nullptr);
    appendLog(static_cast<int>(LogLevel::Warning), -1, {},
              tr("The engine process does not start (%1): this run is in the Designer's own process, where a block "
                 "that crashes takes the Designer down")
                  .arg(QString::fromStdString(e.what())));
    statusBar()->showMessage(tr("The engine process does not start: the net runs in the Designer's own process"), 8000);
    return true;
  }
}

void MainWindow::engineEnded(const remote::EngineExit& x) {
  const bool ours = engineProcess_->current() && runner_->remote() == engineProcess_->current();
  const Block* b = x.block.empty() ? nullptr : net()->blockByName(x.block);
  const int id = b && b->type() == x.blockType ? b->id() : 0;
  QString why;
  RemoteEngine* next = ours ? engineProcess_->restart(&why) : nullptr;
  QString text = QString::fromStdString(x.text());
  if (ours)
    text += next ? tr("; the engine process was started again (%1 ms)").arg(engineProcess_->lastStartMs())
                 : tr("; the engine process does not start again (%1)").arg(why);
  if (!x.lastLines.empty() && x.kind == remote::EngineExit::Kind::Exited)
    text += tr(" - its last words: %1").arg(QString::fromStdString(x.lastLines.back()));
  if (ours) {
    runner_->engineLost(id, text);
    runner_->attach(next);  // nullptr (it does not start): runs are in this process until it does
  } else {
    appendLog(static_cast<int>(LogLevel::Warning), id ? id : -1, b ? QString::fromStdString(b->name()) : QString(), text);
    engineProcess_->stop();
  }
  if (id) {
    const QString note = x.kind == remote::EngineExit::Kind::Hung          ? tr("hung: past the time limit")
                         : x.kind == remote::EngineExit::Kind::OutOfMemory ? tr("out of memory")
                         : x.kind == remote::EngineExit::Kind::Crashed
                             ? tr("crashed: %1").arg(QString::fromStdString(x.reason).section(' ', 0, 0))
                             : tr("its engine ended");
    scene_->setNote(id, note, text);
  }
  statusBar()->showMessage(text, 15000);
  // Also where a terminal sees it (the Designer started from one, or by a script).
  std::fprintf(stderr, "imagenet-designer: %s\n", text.toUtf8().constData());
}

QTableWidget* MainWindow::logTable() const { return eventLog_->table(); }

void MainWindow::appendLog(int level, int blockId, const QString& block, const QString& text) {
  runDisplay_->appendLog(level, blockId, block, text);
}

void MainWindow::updateTitle() {
  QString name = doc_->file().isEmpty() ? tr("untitled") : QFileInfo(doc_->file()).fileName();
  if (remote_) name = tr("%1 on %2").arg(QFileInfo(QString::fromStdString(remote_->net().fileName)).fileName(), remote_->address());
  if (navigator_->depth() > 0) {
    const QString root = navigator_->outermostFile();
    name += tr(" (sub-net of %1)").arg(root.isEmpty() ? tr("untitled") : QFileInfo(root).fileName());
  }
  setWindowTitle(name + (doc_->isModified() ? " *" : "") + " — ImageNet Designer");
  diskWatch_->watch(remote_ ? QString() : doc_->file());  // (the level shown: its own file)
}

bool MainWindow::isModified() const { return doc_->isModified(); }

void MainWindow::askAboutDiskChange(const QString& file) {
  if (remote_ || file != doc_->file()) return;
  QMessageBox box(QMessageBox::Question, tr("The net changed on disk"),
                  tr("%1 was changed by another program.").arg(QFileInfo(file).fileName()), QMessageBox::NoButton, this);
  box.setInformativeText(doc_->isModified()
                             ? tr("Reload it from the disk? The changes made here since it was last saved are lost.")
                             : tr("Reload it from the disk?"));
  QPushButton* reload = box.addButton(tr("Reload"), QMessageBox::AcceptRole);
  box.addButton(tr("Keep this version"), QMessageBox::RejectRole);
  box.setDefaultButton(reload);
  box.exec();
  if (box.clickedButton() == reload) {
    if (openFile(file, false)) appendLog(static_cast<int>(LogLevel::Info), -1, {}, tr("reloaded %1, changed on disk").arg(file));
    return;
  }
  // The disk's version is not taken: the net here differs from its file, and Save writes it.
  doc_->setUnsaved();
  updateTitle();
  appendLog(static_cast<int>(LogLevel::Warning), -1, {},
            tr("%1 was changed on disk; this window keeps its own version (Save writes it over the other)").arg(file));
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

// ---- Sub-nets -------------------------------------------------------------------------------

QString MainWindow::baseDirectory() const {
  return doc_->file().isEmpty() ? QString() : QFileInfo(doc_->file()).absolutePath();
}

QString MainWindow::groupSelection(const QString& file) { return navigator_->groupSelection(file); }

bool MainWindow::enterSubNet(int blockId) { return navigator_->enterSubNet(blockId); }

bool MainWindow::leaveTo(int depth) { return navigator_->leaveTo(depth); }

int MainWindow::depth() const { return navigator_->depth(); }

QStringList MainWindow::breadcrumbs() const { return navigator_->breadcrumbs(); }

QWidget* MainWindow::breadcrumbBar() const { return navigator_->breadcrumbBar(); }

QString MainWindow::exposeParam(int blockId, const QString& param, const QString& as) {
  return navigator_->exposeParam(blockId, param, as);
}

QString MainWindow::unexposeParam(int blockId, const QString& param) {
  return navigator_->unexposeParam(blockId, param);
}

int MainWindow::insertNetBlock(const QString& file, QPointF pos) { return navigator_->insertNetBlock(file, pos); }

std::unique_ptr<Document> MainWindow::swapShown(std::unique_ptr<Document> next) {
  runner_->setNet(nullptr);
  disconnect(doc_.get(), nullptr, this, nullptr);  // a level above is not edited
  std::unique_ptr<Document> was = std::exchange(doc_, std::move(next));
  listenTo(*doc_);
  undoGroup_.addStack(doc_->undoStack());
  undoGroup_.setActiveStack(doc_->undoStack());
  showNet(ResultViews::Keep::Nothing);
  return was;
}

void MainWindow::clearViewer() {
  viewer_->clear();
  runDisplay_->setViewerBlock(0);
}

void MainWindow::showBlockMenu(int blockId, QPoint screenPos) {
  const Block* b = net()->block(blockId);
  if (!b) return;
  auto* m = new QMenu(this);
  m->setAttribute(Qt::WA_DeleteOnClose);
  if (runsSubNet(b->type())) m->addAction(tr("&Enter sub-net"), this, [this, blockId] { enterSubNet(blockId); });
  m->addAction(tr("&Group into sub-net..."), this, [this] { navigator_->groupSelectionWithDialog(); });
  m->addSeparator();
  m->addAction(tr("&Copy"), this, [this] { copySelection(); });
  m->addAction(tr("&Delete"), this, [this] { deleteSelection(); });
  m->popup(screenPos);
}

// ---- Autosave -------------------------------------------------------------------------------

void MainWindow::setAutosaveInterval(int seconds) { autosave_->setInterval(seconds); }

int MainWindow::autosaveInterval() const { return autosave_->interval(); }

int MainWindow::autosaveNow() { return autosave_->now(); }

QString MainWindow::autosaveDirectory() { return Autosave::directory(); }

QString MainWindow::autosaveFileFor(const QString& path) { return Autosave::fileFor(path); }

std::vector<AutosaveCandidate> MainWindow::restoreCandidates() { return Autosave::candidates(); }

void MainWindow::abandonAutosaves() { autosave_->abandon(); }

bool MainWindow::restore(const AutosaveCandidate& c) { return autosave_->restore(c); }

void MainWindow::offerRestore() { autosave_->offerRestore(); }

void MainWindow::pluginsLoaded() {
  palette_->reload();
  for (const auto& f : PluginManager::loadGlobalOnce().failures())
    eventLog_->append(static_cast<int>(LogLevel::Warning), 0, {},
                      tr("plug-in %1 not loaded: %2").arg(QString::fromStdString(f.path), QString::fromStdString(f.error)));
}

std::vector<std::pair<const Net*, QString>> MainWindow::unsavedLevels() const {
  std::vector<std::pair<const Net*, QString>> out = navigator_->unsavedLevelsAbove();
  if (doc_->isModified()) out.emplace_back(net(), doc_->file());
  return out;
}

void MainWindow::showRestored(std::unique_ptr<Net> n, const QString& original) {
  runner_->setNet(nullptr);
  navigator_->forgetLevels();
  undoGroup_.setActiveStack(doc_->undoStack());
  doc_->undoStack()->clear();
  setNetShown(std::move(n));
  if (!original.isEmpty()) net()->setFileName(original.toStdString());
  doc_->setFile(original);
  doc_->setUnsaved();  // unsaved changes to the original file
  clearViewer();
  navigator_->updateBreadcrumbs();
  view_->frameAll();
  updateTitle();
}

}  // namespace inet::designer
