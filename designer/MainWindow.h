#pragma once
#include <QMainWindow>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "logicnet/Net.h"

class QTableWidget;
class QTextBrowser;
class QAction;
class QMenu;
class QCheckBox;

namespace inet::designer {

class BlockSearchPopup;
class NetScene;
class NetView;
class PaletteWidget;
class PropertyWidget;
class RunController;
class ViewerWidget;

/// The Designer's main window: the canvas, the palette, the property, documentation, viewer
/// and log docks, the menus. Owns the edited net.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow();
  ~MainWindow() override;

  /// Opens a net; false (with a message box unless quiet) when it cannot be loaded.
  bool openFile(const QString& path, bool quiet = false);
  bool saveFile(const QString& path);
  Net* net() const { return net_.get(); }
  NetScene* scene() const { return scene_; }
  NetView* view() const { return view_; }
  PaletteWidget* palette() const { return palette_; }
  ViewerWidget* viewer() const { return viewer_; }
  RunController* runner() const { return runner_; }
  QUndoStack* undoStack() { return &undo_; }
  QTableWidget* logTable() const { return log_; }
  PropertyWidget* properties() const { return props_; }
  BlockSearchPopup* searchPopup() const { return search_; }
  /// Adds a block of `type` at `pos` as one undoable edit; returns its id (0 on failure).
  int addBlock(const QString& type, QPointF pos);
  /// Links as one undoable edit; returns "" or why it was refused.
  QString link(const Link& l);
  /// Sets a parameter from text as one undoable edit; returns "" or why it was refused.
  QString setParam(int blockId, const QString& param, const QString& value);
  /// Adds a block of `type` at `pos` with its first input that accepts output `fromPort` of
  /// `fromBlock` linked to it, as one undoable edit; returns its id (0 on failure).
  int addLinkedBlock(const QString& type, QPointF pos, int fromBlock, const QString& fromPort);
  /// Shows block.port in the viewer.
  void showPort(int blockId, const QString& port);

  /// The selected blocks with the links and feedback rules among them, as .inet text ("" when
  /// nothing is selected).
  std::string selectionText() const;
  /// Adds the blocks of the .inet text `text` to the net as one undoable edit named `what`:
  /// fresh ids, names made unique, positions moved by `offset`, the links among them kept.
  /// Selects and returns the new blocks (none, with the reason in the status bar, on failure).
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

 public slots:
  void runNet();
  void stopNet();

 signals:
  void runFinished();

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildMenus();
  void buildDocks();
  void newNet();
  bool maybeSave();
  void applyText(const std::string& text);
  /// Performs `change` on the net and records it for undo; `mergeId` >= 0 merges successive edits.
  bool edit(const QString& what, int mergeId, const std::function<void()>& change);
  void selectionChanged();
  void updateTitle();
  /// Where a block added from the palette goes: `pos`, moved right past the blocks already there.
  QPointF freeSpot(QPointF pos) const;
  void addRecent(const QString& path);
  void refreshRecent();
  void onRunFinished();
  void appendLog(int level, int blockId, const QString& block, const QString& text);

  std::unique_ptr<Net> net_;
  QString file_;
  NetScene* scene_;
  NetView* view_;
  PaletteWidget* palette_;
  PropertyWidget* props_;
  QTextBrowser* docs_;
  ViewerWidget* viewer_;
  QTableWidget* log_;
  RunController* runner_;
  QUndoStack undo_;
  QMenu* recentMenu_ = nullptr;
  QAction* runAction_ = nullptr;
  QAction* stopAction_ = nullptr;
  QCheckBox* live_ = nullptr;
  int viewerBlock_ = 0;
  QString viewerPort_;
  BlockSearchPopup* search_ = nullptr;
  QPointF searchAt_;
  int searchFromBlock_ = 0;
  QString searchFromPort_;
  std::string lastClip_;  // the clipboard text last pasted, to offset successive pastes
  int pasteCount_ = 0;
};

/// Where the demo nets are: nets/ of the source tree in a build, share/imagenets/nets installed.
QString demoDirectory();

}  // namespace inet::designer
