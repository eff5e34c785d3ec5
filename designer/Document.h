#pragma once
// The net edited at one level of the Designer: the net, the file it is saved as, its undo
// stack and whether it is saved. Every edit goes through edit(), which records the changes the
// net reports as one undo step (Commands.h); undo and redo change only what the step names.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <string>

#include "logicnet/Net.h"

namespace inet::designer {

class Document : public QObject {
  Q_OBJECT
 public:
  /// `net` saved as `file` ("" for a net never saved), with nothing to undo.
  explicit Document(std::unique_ptr<Net> net, const QString& file = {});
  ~Document() override;

  Net* net() const { return net_.get(); }
  /// Replaces the net (a new net, another file), and empties the undo stack: its steps were
  /// made on the net that goes.
  void setNet(std::unique_ptr<Net> net);
  /// The file the net is saved as (absolute; "" while it was never saved).
  const QString& file() const { return file_; }
  void setFile(const QString& file) { file_ = file; }
  QUndoStack* undoStack() const { return undo_.get(); }
  /// Inside edit().
  bool isEditing() const { return editing_; }
  /// True when the net differs from its file (or was never saved and has edits).
  bool isModified() const { return !undo_->isClean(); }
  /// The net is as its file now (saved, or just opened).
  void setSaved() { undo_->setClean(); }
  /// The net differs from its file although no edit was made here (restored from an autosave).
  void setUnsaved() { undo_->resetClean(); }

  /// Performs `change` on the net and records it for undo; `mergeId` >= 0 merges successive
  /// edits. False when nothing changed or the edit was refused (refused() says why); what
  /// `change` throws goes on, the net taken back to how it was.
  bool edit(const QString& what, int mergeId, const std::function<void()>& change);

 signals:
  /// An edit was refused: another one is in progress.
  void refused(const QString& why);
  /// An edit was recorded.
  void edited();
  /// An undo or redo step changed what it names.
  void stepped();
  /// Something for the event log (a LogLevel and the text).
  void logged(int level, const QString& text);

 private:
  std::unique_ptr<Net> net_;
  QString file_;
  std::unique_ptr<QUndoStack> undo_;
  bool editing_ = false;  // inside edit()
};

}  // namespace inet::designer
