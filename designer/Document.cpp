#include "Document.h"

#include <vector>

#include "Commands.h"
#include "logicnet/Events.h"

namespace inet::designer {

Document::Document(std::unique_ptr<Net> net, const QString& file)
    : net_(std::move(net)), file_(file), undo_(std::make_unique<QUndoStack>()) {}

Document::~Document() {
  undo_->clear();  // its steps hold the net's blocks they took out
}

void Document::setNet(std::unique_ptr<Net> net) {
  undo_->clear();  // the steps were made on the net that goes
  net_ = std::move(net);
}

bool Document::edit(const QString& what, int mergeId, const std::function<void()>& change) {
  if (editing_) {  // a signal of a widget the edit is taking down; the edit in progress wins
    emit refused(tr("One edit at a time: '%1' was not done").arg(what));
    return false;
  }
  struct Editing {
    bool& flag;
    explicit Editing(bool& f) : flag(f) { flag = true; }
    ~Editing() { flag = false; }
  } editing{editing_};
  // The net reports each change the edit makes, with what it replaced: that is the undo step.
  // A run goes on with the net as it was when its pass began: the edit reaches the run when
  // the pass ends (the next one has it).
  NetJournal journal(*net_);
  try {
    change();
  } catch (...) {
    // Nothing is recorded, and a change that failed half-way is taken back.
    std::vector<JournalStep> steps = journal.take();
    std::vector<std::string> notes;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) undoStep(*net_, *it, notes);
    throw;
  }
  const bool replaced = journal.replaced();
  std::vector<JournalStep> steps = journal.take();
  if (replaced) {  // (no edit replaces the net today; should one, it cannot be undone in steps)
    undo_->clear();
    emit logged(static_cast<int>(LogLevel::Warning), tr("'%1' cannot be undone").arg(what));
    emit edited();
    return true;
  }
  if (steps.empty()) return false;
  undo_->push(new JournalCommand(what, *net_, std::move(steps), mergeId, [this](const std::vector<std::string>& notes) {
    for (const std::string& n : notes) emit logged(static_cast<int>(LogLevel::Warning), QString::fromStdString(n));
    emit stepped();
  }));
  emit edited();
  return true;
}

}  // namespace inet::designer
