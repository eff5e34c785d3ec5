#include "Clipboard.h"

#include <QClipboard>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMimeData>
#include <QStatusBar>
#include <algorithm>
#include <cctype>
#include <map>

#include "MainWindow.h"
#include "NetScene.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Error.h"
#include "logicnet/NetFile.h"

namespace inet::designer {

namespace {
constexpr const char* kNetMime = "application/x-inet-net";
}  // namespace

std::string freeBlockName(const Net& net, const std::string& want) {
  if (!net.blockByName(want)) return want;
  std::string stem = want;
  while (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem.back()))) stem.pop_back();
  if (stem.empty()) stem = want;
  for (int k = 2;; ++k)
    if (std::string c = stem + std::to_string(k); !net.blockByName(c)) return c;
}

std::string Clipboard::selectionText() const {
  std::vector<int> ids = window_.scene()->selectedBlocks();
  if (ids.empty()) return {};
  const QString file = window_.fileName();
  std::string base = file.isEmpty() ? std::string() : QFileInfo(file).path().toStdString();
  std::unique_ptr<Net> part = loadNetFromString(saveNetToString(*window_.net()), "selection.inet", base);
  for (int id : part->blockIds())
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) part->removeBlock(id);
  part->setDescription({});
  part->setDesignerState({});
  return saveNetToString(*part);
}

std::vector<int> Clipboard::pasteText(const std::string& text, QPointF offset, const QString& what) {
  QStatusBar* status = window_.statusBar();
  const QString file = window_.fileName();
  std::string base = file.isEmpty() ? std::string() : QFileInfo(file).path().toStdString();
  std::unique_ptr<Net> part;
  try {
    part = loadNetFromString(text, "clipboard", base);
  } catch (const std::exception& e) {
    status->showMessage(tr("The clipboard holds no ImageNets blocks: ") + QString::fromStdString(e.what()), 8000);
    return {};
  }
  if (part->blockCount() == 0) {
    status->showMessage(tr("The clipboard holds no ImageNets blocks"), 8000);
    return {};
  }
  for (int id : part->blockIds())
    if (isPlaceholder(*part->block(id))) {
      status->showMessage(
          tr("Cannot paste '%1': no loaded plug-in provides %2")
              .arg(QString::fromStdString(part->block(id)->name()), QString::fromStdString(part->block(id)->type())),
          8000);
      return {};
    }
  Net& net = *window_.net();
  std::map<int, int> ids;  // id on the clipboard -> id in the net
  try {
    if (!window_.edit(what, -1, [&] {
          for (int old : part->blockIds()) {
            const Block* b = part->block(old);
            int id = net.addBlock(b->type(), freeBlockName(net, b->name()));
            Block* copy = net.block(id);
            for (const ParamSpec& p : b->params()) copy->setParamText(p.name, formatParam(b->paramValue(p.name)));
            auto [x, y] = part->position(old);
            net.setPosition(id, x + offset.x(), y + offset.y());
            ids[old] = id;
          }
          for (FeedbackRule r : part->feedbackRules()) {
            r.block = ids.at(r.block);
            for (FeedbackParam& p : r.params)
              if (p.block) p.block = ids.at(p.block);
            if (std::string why = net.setFeedback(r); !why.empty()) throw Error(why);
          }
          for (Link l : part->links()) {
            l.fromBlock = ids.at(l.fromBlock);
            l.toBlock = ids.at(l.toBlock);
            if (std::string why = net.connect(l); !why.empty()) throw Error(why);
          }
        }))
      return {};  // refused (a run is going on); the status bar says why
  } catch (const std::exception& e) {
    status->showMessage(tr("Cannot paste: ") + QString::fromStdString(e.what()), 8000);
    return {};
  }
  std::vector<int> added;
  for (auto& [old, id] : ids) added.push_back(id);
  window_.scene()->selectBlocks(added);
  window_.selectionChanged();
  status->showMessage(tr("%1: %n block(s)", nullptr, static_cast<int>(added.size())).arg(what), 5000);
  return added;
}

void Clipboard::copy() {
  std::string text = selectionText();
  if (text.empty()) {
    window_.statusBar()->showMessage(tr("Select the blocks to copy first"), 5000);
    return;
  }
  auto* m = new QMimeData;
  m->setData(kNetMime, QByteArray::fromStdString(text));
  m->setText(QString::fromStdString(text));
  QGuiApplication::clipboard()->setMimeData(m);
  lastClip_ = text;
  pasteCount_ = 0;
  window_.statusBar()->showMessage(
      tr("Copied %n block(s)", nullptr, static_cast<int>(window_.scene()->selectedBlocks().size())), 5000);
}

void Clipboard::cut() {
  std::vector<int> ids = window_.scene()->selectedBlocks();
  copy();
  if (ids.empty()) return;
  pasteCount_ = -1;  // the first paste puts the blocks back where they were
  Net& net = *window_.net();
  window_.edit(tr("Cut"), -1, [&] {
    for (int id : ids) net.removeBlock(id);
  });
}

void Clipboard::paste() {
  const QMimeData* m = QGuiApplication::clipboard()->mimeData();
  std::string text;
  if (m && m->hasFormat(kNetMime))
    text = m->data(kNetMime).toStdString();
  else if (m && m->hasText())
    text = m->text().toStdString();
  if (text.empty()) {
    window_.statusBar()->showMessage(tr("The clipboard is empty"), 5000);
    return;
  }
  if (text == lastClip_) {
    ++pasteCount_;
  } else {
    lastClip_ = text;
    pasteCount_ = 1;
  }
  pasteText(text, QPointF(40, 40) * pasteCount_, tr("Paste"));
}

void Clipboard::duplicate() {
  std::string text = selectionText();
  if (text.empty()) {
    window_.statusBar()->showMessage(tr("Select the blocks to duplicate first"), 5000);
    return;
  }
  pasteText(text, QPointF(40, 40), tr("Duplicate"));
}

}  // namespace inet::designer
