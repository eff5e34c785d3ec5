#include "BlockSearchPopup.h"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QScreen>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "PaletteWidget.h"
#include "logicnet/BlockRegistry.h"

namespace inet::designer {

BlockSearchPopup::BlockSearchPopup(QWidget* parent) : QFrame(parent, Qt::Popup) {
  setFrameStyle(QFrame::StyledPanel | QFrame::Raised);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(4, 4, 4, 4);
  lay->setSpacing(3);
  filter_ = new QLineEdit;
  filter_->setObjectName("blockSearchFilter");
  filter_->setPlaceholderText(tr("Add a block: type a name, a word, in:image ..."));
  list_ = new QListWidget;
  list_->setObjectName("blockSearchList");
  list_->setUniformItemSizes(true);
  list_->setFocusPolicy(Qt::NoFocus);  // the keys stay in the search line
  lay->addWidget(filter_);
  lay->addWidget(list_);
  resize(340, 300);
  filter_->installEventFilter(this);
  connect(filter_, &QLineEdit::textChanged, this, [this] { refill(); });
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* it) { choose(it->data(Qt::UserRole).toString()); });
}

void BlockSearchPopup::open(QPoint globalPos, const std::string& acceptType) {
  accept_ = acceptType;
  chose_ = false;
  filter_->clear();
  refill();
  // Inside the screen, also when opened near its edge.
  if (QScreen* sc = QGuiApplication::screenAt(globalPos)) {
    QRect room = sc->availableGeometry();
    globalPos.setX(std::clamp(globalPos.x(), room.left(), std::max(room.left(), room.right() - width())));
    globalPos.setY(std::clamp(globalPos.y(), room.top(), std::max(room.top(), room.bottom() - height())));
  }
  move(globalPos);
  show();
  raise();
  activateWindow();
  filter_->setFocus();
}

void BlockSearchPopup::refill() {
  QString f = filter_->text().trimmed();
  std::vector<std::pair<int, const BlockInfo*>> found;
  for (const BlockInfo* b : BlockRegistry::global().all()) {
    if (!accept_.empty() && !hasInputAccepting(*b, accept_)) continue;
    if (int r = matchRank(*b, f); r >= 0) found.emplace_back(r, b);
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second->type < b.second->type;
  });
  list_->clear();
  for (const auto& [rank, b] : found) {
    auto* it = new QListWidgetItem(QString::fromStdString(b->name() + "   " + b->category()), list_);
    it->setData(Qt::UserRole, QString::fromStdString(b->type));
    it->setToolTip(QString::fromStdString(b->type + "\n" + b->description));
  }
  if (list_->count() > 0) list_->setCurrentRow(0);
}

QStringList BlockSearchPopup::shownTypes() const {
  QStringList out;
  for (int i = 0; i < list_->count(); ++i) out << list_->item(i)->data(Qt::UserRole).toString();
  return out;
}

void BlockSearchPopup::choose(const QString& type) {
  if (type.isEmpty()) return;
  chose_ = true;
  hide();
  emit chosen(type);
}

bool BlockSearchPopup::eventFilter(QObject* o, QEvent* e) {
  if (o == filter_ && e->type() == QEvent::KeyPress) {
    auto* k = static_cast<QKeyEvent*>(e);
    int row = list_->currentRow();
    switch (k->key()) {
      case Qt::Key_Down:
        if (row + 1 < list_->count()) list_->setCurrentRow(row + 1);
        return true;
      case Qt::Key_Up:
        if (row > 0) list_->setCurrentRow(row - 1);
        return true;
      case Qt::Key_Return:
      case Qt::Key_Enter:
        if (QListWidgetItem* it = list_->currentItem()) choose(it->data(Qt::UserRole).toString());
        return true;
      case Qt::Key_Escape:
        hide();
        return true;
      default: break;
    }
  }
  return QFrame::eventFilter(o, e);
}

void BlockSearchPopup::hideEvent(QHideEvent* e) {
  QFrame::hideEvent(e);
  if (!chose_) emit dismissed();
}

}  // namespace inet::designer
