#include "Document.h"

#include <QFileInfo>
#include <vector>

#include "Commands.h"
#include "logicnet/Events.h"
#include "logicnet/NetFile.h"

namespace inet::designer {

Document::Document(std::unique_ptr<Net> net, const QString& file)
    : net_(std::move(net)), file_(file), undo_(std::make_unique<QUndoStack>()) {}

Document::~Document() = default;

void Document::applyText(const std::string& text) {
  std::string base = file_.isEmpty() ? std::string() : QFileInfo(file_).path().toStdString();
  std::unique_ptr<Net> n;
  const std::string source = file_.isEmpty() ? "untitled.inet" : file_.toStdString();
  // A snapshot can name parameters and ports a sub-net no longer has (its file was edited
  // since): take the net without them rather than not at all.
  std::vector<std::string> leftOut;
  try {
    n = loadNetFromStringKeepingWhatFits(text, source, base, leftOut);
  } catch (const std::exception& e) {
    emit logged(static_cast<int>(LogLevel::Error), QString::fromStdString(e.what()));
    return;
  }
  for (const std::string& d : leftOut) emit logged(static_cast<int>(LogLevel::Warning), QString::fromStdString(d));
  // In place: the run (if one goes on) takes the net restored with its next pass, and blocks
  // the step did not change keep their results.
  net_->assign(std::move(*n));
  emit applied();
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
  // A run goes on with the net as it was when its pass began: the edit reaches the run when
  // the pass ends (the next one has it).
  std::string before = saveNetToString(*net_);
  try {
    change();
  } catch (...) {
    // Nothing is recorded, and a change that failed half-way is taken back.
    if (saveNetToString(*net_) != before) applyText(before);
    throw;
  }
  std::string after = saveNetToString(*net_);
  if (after == before) return false;
  undo_->push(new NetEditCommand(what, before, after, mergeId, [this](const std::string& t) { applyText(t); }));
  emit edited();
  return true;
}

}  // namespace inet::designer
