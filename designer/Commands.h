#pragma once
// Undo: every edit is one command holding the net's text before and after, so undo and redo
// work the same for adding, deleting, moving, linking, parameters and grouping. Successive
// edits with the same merge key (a drag, a slider) merge into one step.

#include <QUndoCommand>
#include <functional>
#include <string>

namespace inet::designer {

class NetEditCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const std::string& netText)>;
  NetEditCommand(const QString& text, std::string before, std::string after, int mergeId, Apply apply);
  void undo() override;
  void redo() override;
  int id() const override { return mergeId_; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  std::string before_, after_;
  int mergeId_;
  Apply apply_;
  bool first_ = true;
};

}  // namespace inet::designer
