#pragma once
// Sub-nets in the Designer: a Net/SubNet block runs an .inet file of its own. The navigator
// groups blocks into such a file, shows the net of a block for editing one level deeper (each
// level with its own file and undo stack) and leads back out along the breadcrumbs.

#include <QCoreApplication>
#include <QObject>
#include <QPointF>
#include <QStringList>
#include <QTransform>
#include <memory>
#include <utility>
#include <vector>

#include "Document.h"
#include "MainWindow.h"

class QHBoxLayout;
class QWidget;

namespace inet::designer {

/// The block type that runs a net of its own.
inline constexpr const char* kSubNetType = "Net/SubNet";
inline constexpr const char* kForEachType = "Net/ForEach";
/// True for the blocks that run a sub-net file (Net/SubNet, Net/ForEach): they can be entered.
inline bool runsSubNet(const std::string& type) { return type == kSubNetType || type == kForEachType; }

/// The levels of sub-nets entered in a window, and the edits that make and use sub-nets.
class SubNetNavigator : public QObject {
  Q_OBJECT
 public:
  /// Makes the breadcrumb bar (breadcrumbBar()), which the window places above the canvas.
  explicit SubNetNavigator(MainWindow& window);
  ~SubNetNavigator() override;

  /// Moves the selected blocks into a new net saved as `file` and puts one Net/SubNet block
  /// running it in their place, linked as the blocks were; one undoable edit. Returns "" or
  /// why it was refused (also shown in the status bar). The net shown must have been saved.
  QString groupSelection(const QString& file);
  /// Edit > Group into sub-net: offers to save a net never saved, then asks for the file.
  void groupSelectionWithDialog();
  /// Shows the net of Net/SubNet block `blockId` for editing (one level deeper); false, with
  /// the reason in the status bar, when it cannot be loaded.
  bool enterSubNet(int blockId);
  /// Goes back to level `depth` (0: the outermost net), asking to save each level left that
  /// has unsaved changes; the Net/SubNet blocks of the level reached reload their nets. False
  /// when the user cancelled.
  bool leaveTo(int depth);
  /// How many sub-net levels deep the view is (0: the outermost net).
  int depth() const { return static_cast<int>(outer_.size()); }
  /// The file of the outermost level ("" while it was never saved).
  QString outermostFile() const;
  /// The levels above the one shown with unsaved changes, outermost first: the net of each and
  /// its file.
  std::vector<std::pair<const Net*, QString>> unsavedLevelsAbove() const;
  /// Drops the levels above the one shown (a new net, another file, a restore replace them all;
  /// their unsaved changes were asked about before).
  void forgetLevels();
  /// The breadcrumb labels, outermost first (the last one is the level shown).
  QStringList breadcrumbs() const;
  /// The breadcrumb bar above the canvas (hidden at the outermost level).
  QWidget* breadcrumbBar() const { return crumbs_; }
  void updateBreadcrumbs();
  /// Exposes parameter `param` of block `blockId` of the net shown (as `as`, default: the
  /// parameter's name made unique), as one undoable edit; returns "" or why not.
  QString exposeParam(int blockId, const QString& param, const QString& as = {});
  /// Takes that exposure back, as one undoable edit; returns "" or why not.
  QString unexposeParam(int blockId, const QString& param);
  /// Adds a Net/SubNet block running `file` at `pos` (its path relative to the folder of the
  /// net shown, absolute while that was never saved), as one undoable edit; returns its id (0,
  /// with the reason in the status bar, when the file cannot be loaded as a net).
  int insertNetBlock(const QString& file, QPointF pos);
  /// File > Insert net as block: asks for the file and adds the block in a free spot.
  void insertNetWithDialog();

 private:
  /// Reloads every Net/SubNet block from its file and drops the links to ports it no longer has.
  void reloadSubNetBlocks();

  /// A level of sub-nets entered: the net it shows, its file and its own undo stack.
  struct Level {
    std::unique_ptr<Document> doc;
    QString label;
    int blockId = 0;  ///< the Net/SubNet block entered from this level
    QTransform view;
    QPointF centre;
  };
  MainWindow& window_;
  std::vector<Level> outer_;  // the levels above the one shown, outermost first
  QString label_;             // the breadcrumb of the level shown
  QWidget* crumbs_ = nullptr;
  QHBoxLayout* crumbLayout_ = nullptr;
};

}  // namespace inet::designer
