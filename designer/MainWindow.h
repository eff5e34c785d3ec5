#pragma once
#include <QMainWindow>
#include <QSet>
#include <QTimer>
#include <QUndoGroup>
#include <QUndoStack>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "Autosave.h"
#include "DiskWatch.h"
#include "ResultViews.h"
#include "logicnet/ChildEngine.h"
#include "logicnet/Net.h"

class QTableWidget;
class QTextBrowser;
class QAction;
class QMenu;
class QCheckBox;
class QLabel;

namespace inet::designer {

class BlockSearchPopup;
class Clipboard;
class DemosMenu;
class Document;
class NetScene;
class NetView;
class PaletteWidget;
class PropertyWidget;
class EngineProcess;
class RemoteEngine;
class RunController;
class RunDisplay;
class SubNetNavigator;
class ViewerWidget;

class EventLogWidget;

/// The Designer's main window: the canvas, the palette, the property, documentation, viewer
/// and log docks, the menus. Owns the edited net.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow();
  ~MainWindow() override;

  /// Opens a net; false (with a message box unless quiet) when it cannot be loaded.
  bool openFile(const QString& path, bool quiet = false);
  /// File > Attach to engine: shows the net that runs on the engine at `address` (inet-run
  /// --serve, an application's server) as if it were opened here. Runs, parameter edits and
  /// other edits go to the engine; the viewers, the 3D view and the log show its results and
  /// events; the status bar says where the net runs. False (with a message box unless quiet)
  /// when the engine does not answer or refuses the token.
  bool attach(const QString& address, const QString& token, bool quiet = false);
  /// Leaves the engine: its net goes on running there; the net shown stays, as a net of this
  /// Designer's own.
  void detach();
  bool isAttached() const { return remote_ != nullptr; }
  RemoteEngine* remoteEngine() const { return remote_.get(); }
  /// The status bar's note of where the net runs ("" when it runs here).
  QString whereText() const;
  /// Run > Run in a separate process: nets run in an engine process of the Designer's own
  /// (EngineProcess), so that a block that crashes or hangs cannot take the Designer down.
  /// Setting "isolatedRuns" (on by default); the command line's --isolated and --in-process
  /// choose for one session. When the engine process does not start, runs are here.
  void setIsolatedRuns(bool on);
  bool isolatedRuns() const { return engineProcess_ != nullptr; }
  EngineProcess* engineProcess() const { return engineProcess_; }
  QAction* isolatedRunsAction() const { return isolatedAction_; }
  bool saveFile(const QString& path);
  Net* net() const;
  NetScene* scene() const { return scene_; }
  NetView* view() const { return view_; }
  PaletteWidget* palette() const { return palette_; }
  ViewerWidget* viewer() const { return viewer_; }
  DemosMenu* demosMenu() const { return demos_; }
  /// The viewers, the 3D view and the overview map.
  ResultViews* results() const { return results_; }
  RunController* runner() const { return runner_; }
  /// The undo stack of the level shown (each open sub-net level has its own).
  QUndoStack* undoStack();
  /// The file of the level shown ("" while the net was never saved).
  QString fileName() const;
  QTableWidget* logTable() const;
  EventLogWidget* eventLog() const { return eventLog_; }
  PropertyWidget* properties() const { return props_; }
  BlockSearchPopup* searchPopup() const { return search_; }
  /// Adds a block of `type` at `pos` as one undoable edit; returns its id (0 on failure).
  int addBlock(const QString& type, QPointF pos);
  /// Links as one undoable edit; returns "" or why it was refused.
  QString link(const Link& l);
  /// Sets a parameter from text as one undoable edit; returns "" or why it was refused.
  QString setParam(int blockId, const QString& param, const QString& value);
  /// The net shown differs from its file.
  bool isModified() const;
  /// Adds a block of `type` at `pos` with its first input that accepts output `fromPort` of
  /// `fromBlock` linked to it, as one undoable edit; returns its id (0 on failure).
  int addLinkedBlock(const QString& type, QPointF pos, int fromBlock, const QString& fromPort);
  /// Shows block.port in a viewer (see ResultViews::showPort); with `in3D`, 3D values (point
  /// clouds, poses, cameras, robots) also go to the 3D view, and with Shift held matrices and
  /// numbers too.
  void showPort(int blockId, const QString& port, bool in3D = false);

  /// The selection as .inet text; see Clipboard::selectionText().
  std::string selectionText() const;
  /// Adds the blocks of an .inet text as one undoable edit; see Clipboard::pasteText().
  std::vector<int> pasteText(const std::string& text, QPointF offset, const QString& what);
  /// Edit menu: the clipboard holds the selection as .inet text (see selectionText()).
  void copySelection();
  void cutSelection();
  void pasteClipboard();
  /// Pastes a copy of the selection next to it, leaving the clipboard alone.
  void duplicateSelection();
  /// Removes the selected blocks with their links, as one undoable edit.
  void deleteSelection();
  /// Opens the block search at `scenePos`; the block chosen is added there. With `fromBlock`,
  /// only blocks that can take output `fromPort` (of data type `typeId`) are offered, and the
  /// chosen one is linked to it.
  void openBlockSearch(QPointF scenePos, int fromBlock = 0, const QString& fromPort = {}, const QString& typeId = {});

  // ---- Sub-nets ----
  // (see SubNetNavigator)
  /// Moves the selected blocks into a new net saved as `file` and puts one Net/SubNet block
  /// running it in their place, linked as the blocks were; one undoable edit. Returns "" or
  /// why it was refused (also shown in the status bar). The net shown must have been saved.
  QString groupSelection(const QString& file);
  /// Shows the net of Net/SubNet block `blockId` for editing (one level deeper); false, with
  /// the reason in the status bar, when it cannot be loaded.
  bool enterSubNet(int blockId);
  /// Goes back to level `depth` (0: the outermost net), asking to save each level left that
  /// has unsaved changes; the Net/SubNet blocks of the level reached reload their nets. False
  /// when the user cancelled.
  bool leaveTo(int depth);
  /// How many sub-net levels deep the view is (0: the outermost net).
  int depth() const;
  /// The breadcrumb labels, outermost first (the last one is the level shown).
  QStringList breadcrumbs() const;
  /// The breadcrumb bar above the canvas (hidden at the outermost level).
  QWidget* breadcrumbBar() const;
  /// Exposes parameter `param` of block `blockId` of the net shown (as `as`, default: the
  /// parameter's name made unique), as one undoable edit; returns "" or why not.
  QString exposeParam(int blockId, const QString& param, const QString& as = {});
  /// Takes that exposure back, as one undoable edit; returns "" or why not.
  QString unexposeParam(int blockId, const QString& param);
  /// Adds a Net/SubNet block running `file` at `pos` (its path relative to the folder of the
  /// net shown, absolute while that was never saved), as one undoable edit; returns its id (0,
  /// with the reason in the status bar, when the file cannot be loaded as a net).
  int insertNetBlock(const QString& file, QPointF pos);

  // ---- Autosave (see Autosave) ----
  /// Seconds between autosaves (default 60, from the setting "autosaveSeconds"); 0 turns it off.
  void setAutosaveInterval(int seconds);
  int autosaveInterval() const;
  /// Writes every level with unsaved changes to its autosave file now; returns how many.
  int autosaveNow();
  static QString autosaveDirectory();
  static QString autosaveFileFor(const QString& path);
  /// The autosave files left by Designers that did not close cleanly; see Autosave::candidates().
  static std::vector<AutosaveCandidate> restoreCandidates();
  /// Lets go of the locks on this window's autosave files and forgets them, leaving the files
  /// as a process that dies leaves them (for tests of the restore).
  void abandonAutosaves();
  /// Opens the autosaved net of `c` as unsaved changes to its original file; false when it
  /// cannot be loaded.
  bool restore(const AutosaveCandidate& c);
  /// At start: when autosave files are left, asks whether to restore the newest one (the
  /// others are kept for a later start); "Discard" removes them all.
  void offerRestore();
  /// Plug-ins loaded after the window came up (PluginManager::loadDeferred on a thread of its
  /// own): the palette lists their blocks, the event log names those that failed.
  void pluginsLoaded();
  /// The levels with unsaved changes, outermost first: the net of each and its file.
  std::vector<std::pair<const Net*, QString>> unsavedLevels() const;
  /// Shows `n`, restored from an autosave, as the only level, with unsaved changes to
  /// `original` ("" for a net never saved).
  void showRestored(std::unique_ptr<Net> n, const QString& original);

  // ---- For the window's parts (Clipboard, SubNetNavigator, Autosave, RunDisplay) ----
  /// The edit funnel of the level shown (see Document::edit()); the canvas and the docks follow.
  bool edit(const QString& what, int mergeId, const std::function<void()>& change);
  /// The property, documentation and viewer docks follow the selection of the canvas.
  void selectionChanged();
  void updateTitle();
  /// The folder of the net shown ("" while it was never saved): its relative paths start there.
  QString baseDirectory() const;
  /// Where a block added from the palette goes: `pos`, moved right past the blocks already there.
  QPointF freeSpot(QPointF pos) const;
  /// Makes the blocks' thumbnails from their outputs (when thumbnails are on).
  void updateThumbnails();
  /// The first viewer shows nothing, and the next run chooses what it shows.
  void clearViewer();
  Autosave& autosave() { return *autosave_; }

  // ---- The level shown (for the sub-net navigator) ----
  /// Shows `next` in place of the level shown, which is returned (its undo stack stays in the
  /// window's undo group until it is destroyed).
  std::unique_ptr<Document> swapShown(std::unique_ptr<Document> next);

  // ---- Running ----
  /// Run > Run continuously (Ctrl+F5), checkable: on starts pass after pass, off stops.
  QAction* runContinuouslyAction() const { return continuousAction_; }
  /// View > Block thumbnails, checkable (setting "thumbnails", off by default).
  QAction* thumbnailsAction() const { return thumbnailsAction_; }
  /// The tool bar's Live check box: on, every edit re-runs what it changed at once.
  QCheckBox* liveCheckBox() const { return live_; }
  /// Run > Run (F5) and Run > Stop (Shift+F5).
  QAction* runAction() const { return runAction_; }
  QAction* stopAction() const { return stopAction_; }

 public slots:
  /// Starts one pass (F5). False when it did not start: a run goes on, or the net has
  /// problems (said in the event log, on the blocks and in the status bar).
  bool runNet();
  void stopNet();
  /// Starts (true) or stops (false) running continuously; see RunController::startContinuous().
  void runContinuously(bool on);

 signals:
  void runFinished();

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildMenus();
  void buildDocks();
  void newNet();
  bool maybeSave();
  void addRecent(const QString& path);
  void refreshRecent();
  /// In Live mode, re-runs what the edit just made changed (see MainWindow.cpp).
  void runLive();
  /// True when a block of the net shown has the Stream flag (a video, a camera).
  bool hasStreamSource() const;
  void appendLog(int level, int blockId, const QString& block, const QString& text);
  /// Replaces the edited net by `n` (the runner, the scene and the docks follow).
  void setNetShown(std::unique_ptr<Net> n, ResultViews::Keep keep = ResultViews::Keep::Nothing);
  /// The runner, the scene and the docks take the net of the level shown.
  void showNet(ResultViews::Keep keep);
  /// The canvas and the docks follow the edits of `doc` (the level shown).
  void listenTo(Document& doc);
  /// After an edit: once the edit's own consequences are done (a Live run started), the views
  /// show which of their values the net no longer has.
  void refreshViewsSoon();
  void showBlockMenu(int blockId, QPoint screenPos);

  // Declared first, so that it goes last: the levels above hold nets and undo stacks of the
  // undo group.
  std::unique_ptr<SubNetNavigator> navigator_;
  std::unique_ptr<Document> doc_;  // the level shown
  NetScene* scene_;
  NetView* view_;
  PaletteWidget* palette_;
  PropertyWidget* props_;
  QTextBrowser* docs_;
  ViewerWidget* viewer_;
  DemosMenu* demos_ = nullptr;
  ResultViews* results_ = nullptr;
  EventLogWidget* eventLog_ = nullptr;
  RunController* runner_;
  QUndoGroup undoGroup_;
  QMenu* recentMenu_ = nullptr;
  QAction* runAction_ = nullptr;
  QAction* stopAction_ = nullptr;
  QAction* continuousAction_ = nullptr;
  QAction* thumbnailsAction_ = nullptr;
  QCheckBox* live_ = nullptr;
  BlockSearchPopup* search_ = nullptr;
  QPointF searchAt_;
  int searchFromBlock_ = 0;
  QString searchFromPort_;
  std::unique_ptr<Clipboard> clipboard_;
  std::unique_ptr<Autosave> autosave_;
  DiskWatch* diskWatch_ = nullptr;  // the file of the net shown, changed by another program
  /// The file of the net shown was changed by another program: reload it, or keep this net.
  void askAboutDiskChange(const QString& file);
  std::unique_ptr<RunDisplay> runDisplay_;
  std::unique_ptr<RemoteEngine> remote_;
  QLabel* where_ = nullptr;
  QAction* detachAction_ = nullptr;
  void updateWhere();
  /// Isolated runs: the run controller on the engine process (started for the net shown when
  /// none runs). False when a run must not start (the engine does not start: said in the log).
  bool prepareRun();
  /// The engine process ended under the Designer: its block marked, the log told, a new one.
  void engineEnded(const remote::EngineExit& exit);
  EngineProcess* engineProcess_ = nullptr;
  QAction* isolatedAction_ = nullptr;
};


}  // namespace inet::designer
