#include "Commands.h"

namespace inet::designer {

NetEditCommand::NetEditCommand(const QString& text, std::string before, std::string after, int mergeId, Apply apply)
    : QUndoCommand(text), before_(std::move(before)), after_(std::move(after)), mergeId_(mergeId), apply_(std::move(apply)) {}

void NetEditCommand::undo() { apply_(before_); }

void NetEditCommand::redo() {
  if (first_) {  // the edit is already done when the command is pushed
    first_ = false;
    return;
  }
  apply_(after_);
}

bool NetEditCommand::mergeWith(const QUndoCommand* other) {
  auto* o = dynamic_cast<const NetEditCommand*>(other);
  if (!o || o->mergeId_ != mergeId_ || mergeId_ < 0) return false;
  after_ = o->after_;
  return true;
}

}  // namespace inet::designer
