#pragma once
// Undo. An edit is recorded as the changes the net reports while it is made (NetChange, each
// with what it replaced), and undone by the inverse changes in reverse order; redo makes them
// again in order. An undo therefore touches only what its edit touched: the canvas updates
// those items, and every block it did not change keeps its result (a removed block comes back
// as the very object it was, results and all). Successive edits with the same merge key (a
// drag, a slider) merge into one step.

#include <QUndoCommand>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "logicnet/Net.h"

namespace inet::designer {

/// One change of an edit and what it takes to undo and redo it.
struct JournalStep {
  NetChange change;                  ///< as the net reported it (with the state before)
  ParamValue after;                  ///< ParamChanged: the value after
  bool afterSet = false;             ///< ParamChanged: set explicitly after
  std::string name;                  ///< BlockAdded/Removed: the block's name; BlockRenamed: the name after
  double x = 0, y = 0;               ///< BlockMoved: the position after; BlockAdded: its position once undone
  std::optional<FeedbackRule> rule;  ///< FeedbackChanged: the rule after
  std::vector<ExposedParam> exposed;  ///< ExposedChanged: the exposed parameters after
  std::unique_ptr<Block> block;      ///< BlockRemoved: the removed block; BlockAdded: the block once undone
};

/// Records the changes of `net` from construction to take(). A Replaced change (Net::assign)
/// cannot be undone step by step: replaced() is then true.
class NetJournal {
 public:
  explicit NetJournal(Net& net);
  ~NetJournal();
  NetJournal(const NetJournal&) = delete;
  NetJournal& operator=(const NetJournal&) = delete;
  bool replaced() const { return replaced_; }
  bool empty() const { return steps_.empty(); }
  std::vector<JournalStep> take();

 private:
  void record(const NetChange& c);
  Net& net_;
  int handle_ = 0;
  bool replaced_ = false;
  std::vector<JournalStep> steps_;
};

/// Undoes `step` on `net` (its inverse), or makes it again. What cannot be put back (a link to
/// a port a sub-net no longer has, a value of a parameter it lost) is left out, with a note.
void undoStep(Net& net, JournalStep& step, std::vector<std::string>& notes);
void redoStep(Net& net, JournalStep& step, std::vector<std::string>& notes);

/// An undo step made of the changes one edit made.
class JournalCommand : public QUndoCommand {
 public:
  /// `done` runs after each undo and redo with the notes of what was left out (the window
  /// refreshes what depends on the net and logs them).
  using Done = std::function<void(const std::vector<std::string>& notes)>;
  JournalCommand(const QString& text, Net& net, std::vector<JournalStep> steps, int mergeId, Done done);
  void undo() override;
  void redo() override;
  int id() const override { return mergeId_; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Net& net_;
  std::vector<JournalStep> steps_;
  int mergeId_;
  Done done_;
  bool first_ = true;
};

}  // namespace inet::designer
