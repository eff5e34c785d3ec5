#pragma once
// Edit > Cut, Copy, Paste, Duplicate: blocks travel as .inet text, so a copy can be pasted into
// another Designer, another net, or a text editor and back.

#include <QCoreApplication>
#include <QPointF>
#include <string>
#include <vector>

namespace inet {
class Net;
}

namespace inet::designer {

class MainWindow;

/// `want` if no block of `net` has that name, otherwise its stem with the first free number
/// ("load2").
std::string freeBlockName(const Net& net, const std::string& want);

/// The clipboard of a window: its edits go through the window's edit() like any other, so they
/// are undoable and refused while the window refuses edits.
class Clipboard {
  Q_DECLARE_TR_FUNCTIONS(Clipboard)

 public:
  explicit Clipboard(MainWindow& window) : window_(window) {}

  /// The selected blocks with the links and feedback rules among them, as .inet text ("" when
  /// nothing is selected).
  std::string selectionText() const;
  /// Adds the blocks of the .inet text `text` to the net as one undoable edit named `what`:
  /// fresh ids, names made unique, positions moved by `offset`, the links among them kept.
  /// Selects and returns the new blocks (none, with the reason in the status bar, on failure).
  std::vector<int> pasteText(const std::string& text, QPointF offset, const QString& what);
  void copy();
  void cut();
  void paste();
  /// Pastes a copy of the selection next to it, leaving the clipboard alone.
  void duplicate();

 private:
  MainWindow& window_;
  std::string lastClip_;  // the clipboard text last pasted, to offset successive pastes
  int pasteCount_ = 0;
};

}  // namespace inet::designer
