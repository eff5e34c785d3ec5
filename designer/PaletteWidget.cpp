#include "PaletteWidget.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QMimeData>
#include <QVBoxLayout>
#include <map>

#include "logicnet/BlockRegistry.h"
#include "logicnet/Types.h"

namespace inet::designer {

namespace {
class BlockTree : public QTreeWidget {
 public:
  using QTreeWidget::QTreeWidget;

 protected:
  QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override {
    auto* m = new QMimeData;
    if (!items.isEmpty()) m->setData("application/x-inet-block", items.first()->data(0, Qt::UserRole).toString().toUtf8());
    return m;
  }
  QStringList mimeTypes() const override { return {"application/x-inet-block"}; }
};

}  // namespace

bool blockMatches(const BlockInfo& b, const QString& f) {
  if (f.isEmpty()) return true;
  auto has = [&](const std::string& s) { return QString::fromStdString(s).contains(f, Qt::CaseInsensitive); };
  if (f.startsWith("in:") || f.startsWith("out:")) {
    bool in = f.startsWith("in:");
    QString t = f.mid(in ? 3 : 4);
    for (const auto& p : in ? b.documentedInputs() : b.outputs)
      if (QString::fromStdString(p.type).compare(t, Qt::CaseInsensitive) == 0) return true;
    return false;
  }
  return has(b.type) || has(b.description);
}

int matchRank(const BlockInfo& b, const QString& f) {
  if (!blockMatches(b, f)) return -1;
  QString name = QString::fromStdString(b.name()), t = f.trimmed();
  if (t.isEmpty() || t.startsWith("in:") || t.startsWith("out:")) return 3;
  if (name.compare(t, Qt::CaseInsensitive) == 0 || QString::fromStdString(b.type).compare(t, Qt::CaseInsensitive) == 0) return 0;
  if (name.startsWith(t, Qt::CaseInsensitive)) return 1;
  if (name.contains(t, Qt::CaseInsensitive)) return 2;
  return 3;
}

bool hasInputAccepting(const BlockInfo& b, const std::string& typeId) {
  for (const PortSpec& p : b.documentedInputs())
    if (TypeRegistry::instance().accepts(p.type, typeId)) return true;
  return false;
}

PaletteWidget::PaletteWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  filter_ = new QLineEdit;
  filter_->setPlaceholderText(tr("Search blocks (name, category, words, in:image, out:double)"));
  filter_->setClearButtonEnabled(true);
  tree_ = new BlockTree;
  tree_->setHeaderHidden(true);
  tree_->setDragEnabled(true);
  tree_->setDragDropMode(QAbstractItemView::DragOnly);
  lay->addWidget(filter_);
  lay->addWidget(tree_);
  connect(filter_, &QLineEdit::textChanged, this, [this] { applyFilter(); });
  connect(filter_, &QLineEdit::returnPressed, this, [this] {
    if (QString best = bestMatch(); !best.isEmpty()) emit addBlock(best);
  });
  connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* it, int) {
    QString t = it->data(0, Qt::UserRole).toString();
    if (!t.isEmpty()) emit addBlock(t);
  });
  reload();
}

void PaletteWidget::reload() {
  tree_->clear();
  std::map<std::string, QTreeWidgetItem*> cats;
  for (const BlockInfo* b : BlockRegistry::global().all()) {
    std::string cat = b->category();
    QTreeWidgetItem*& parent = cats[cat];
    if (!parent) {
      parent = new QTreeWidgetItem(tree_, {QString::fromStdString(cat)});
      parent->setFlags(Qt::ItemIsEnabled);
    }
    auto* it = new QTreeWidgetItem(parent, {QString::fromStdString(b->name())});
    it->setData(0, Qt::UserRole, QString::fromStdString(b->type));
    std::string tip = b->type + "\n" + b->description;
    it->setToolTip(0, QString::fromStdString(tip));
  }
  applyFilter();
}

void PaletteWidget::setFilter(const QString& text) { filter_->setText(text); }

void PaletteWidget::applyFilter() {
  QString f = filter_->text().trimmed();
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* cat = tree_->topLevelItem(i);
    int shown = 0;
    for (int k = 0; k < cat->childCount(); ++k) {
      QTreeWidgetItem* it = cat->child(k);
      const BlockInfo* b = BlockRegistry::global().find(it->data(0, Qt::UserRole).toString().toStdString());
      bool ok = b && blockMatches(*b, f);
      it->setHidden(!ok);
      shown += ok;
    }
    cat->setHidden(shown == 0);
    cat->setExpanded(!f.isEmpty());
  }
}

QStringList PaletteWidget::visibleTypes() const {
  QStringList out;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    for (int k = 0; k < tree_->topLevelItem(i)->childCount(); ++k) {
      QTreeWidgetItem* it = tree_->topLevelItem(i)->child(k);
      if (!it->isHidden()) out << it->data(0, Qt::UserRole).toString();
    }
  return out;
}

}  // namespace inet::designer

namespace inet::designer {

QString PaletteWidget::bestMatch() const {
  QString best;
  int bestRank = 99;
  QString f = filter_->text().trimmed();
  for (const QString& t : visibleTypes()) {
    const BlockInfo* b = BlockRegistry::global().find(t.toStdString());
    int r = b ? matchRank(*b, f) : -1;
    if (r >= 0 && r < bestRank) {
      best = t;
      bestRank = r;
    }
  }
  return best;
}

}  // namespace inet::designer
