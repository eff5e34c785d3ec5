#pragma once
#include <QMainWindow>
#include <QUndoStack>
#include <functional>
#include <memory>

#include "logicnet/Net.h"

class QTableWidget;
class QTextBrowser;
class QAction;
class QMenu;
class QCheckBox;

namespace inet::designer {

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
  /// Adds a block of `type` at `pos` as one undoable edit; returns its id (0 on failure).
  int addBlock(const QString& type, QPointF pos);
  /// Links as one undoable edit; returns "" or why it was refused.
  QString link(const Link& l);
  /// Sets a parameter from text as one undoable edit; returns "" or why it was refused.
  QString setParam(int blockId, const QString& param, const QString& value);
  /// Shows block.port in the viewer.
  void showPort(int blockId, const QString& port);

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
  void deleteSelection();
  void updateTitle();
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
};

/// Where the demo nets are: nets/ of the source tree in a build, share/imagenets/nets installed.
QString demoDirectory();

}  // namespace inet::designer
