#include "EventLogWidget.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHelpEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QTime>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "logicnet/Events.h"

namespace inet::designer {

namespace {

constexpr int kSortKey = Qt::UserRole + 1;  // the arrival number (Time) or the level (Level)
const QColor kErrorColour("#e53935");
const QColor kWarningColour("#fb8c00");
const QColor kInfoColour("#1e88e5");

/// A cell that sorts by kSortKey when it has one (arrival order, level) and by its text
/// otherwise.
class LogItem : public QTableWidgetItem {
 public:
  explicit LogItem(const QString& text) : QTableWidgetItem(text) {}
  bool operator<(const QTableWidgetItem& other) const override {
    const QVariant a = data(kSortKey), b = other.data(kSortKey);
    if (a.isValid() && b.isValid()) return a.toLongLong() < b.toLongLong();
    return text().compare(other.text(), Qt::CaseInsensitive) < 0;
  }
};

constexpr int kBarWidth = 7;
constexpr int kBarGap = 3;
constexpr int kMargin = 2;

}  // namespace

// ---------------------------------------------------------------------------------------------

LogCountDiagram::LogCountDiagram(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  setToolTip(tr("Messages per level"));
}

QColor LogCountDiagram::colour(int bar) {
  return bar == 0 ? kInfoColour : bar == 1 ? kWarningColour : kErrorColour;
}

QSize LogCountDiagram::sizeHint() const {
  const QFontMetrics fm(font());
  const int label = fm.horizontalAdvance("00000");
  return {3 * (kBarWidth + kBarGap + label) + 2 * kMargin, std::max(24, fm.height() + 2 * kMargin + 6)};
}

int LogCountDiagram::fullHeight() const { return std::max(1, height() - 2 * kMargin); }

QRect LogCountDiagram::barArea(int bar) const {
  const int slot = (width() - 2 * kMargin) / 3;
  return {kMargin + bar * slot, kMargin, kBarWidth, fullHeight()};
}

QRect LogCountDiagram::barRect(int bar) const {
  const QRect area = barArea(bar);
  const long long top = std::max({counts_[0], counts_[1], counts_[2]});
  const long long c = counts_.at(static_cast<std::size_t>(bar));
  if (top <= 0 || c <= 0) return {area.left(), area.bottom() + 1, area.width(), 0};
  int h = static_cast<int>(std::lround(static_cast<double>(c) * area.height() / static_cast<double>(top)));
  h = std::clamp(h, 1, area.height());
  return {area.left(), area.bottom() + 1 - h, area.width(), h};
}

void LogCountDiagram::setCounts(long long info, long long warning, long long error) {
  if (counts_[0] == info && counts_[1] == warning && counts_[2] == error) return;
  counts_ = {info, warning, error};
  update();
}

void LogCountDiagram::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QFontMetrics fm(font());
  for (int b = 0; b < 3; ++b) {
    const QRect area = barArea(b);
    // The bar's track, then the bar.
    p.fillRect(area, palette().color(QPalette::Mid).lighter(150));
    const QRect r = barRect(b);
    if (r.height() > 0) p.fillRect(r, colour(b));
    const long long c = counts_[static_cast<std::size_t>(b)];
    const QString text = c >= 100000 ? QString::number(c / 1000) + "k" : QString::number(c);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(area.right() + 1 + kBarGap, 0, (width() - 2 * kMargin) / 3 - kBarWidth - kBarGap, height()),
               Qt::AlignLeft | Qt::AlignVCenter, text);
  }
}

bool LogCountDiagram::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip && tipSource_) {
    QToolTip::showText(static_cast<QHelpEvent*>(e)->globalPos(), tipSource_(), this);
    return true;
  }
  return QWidget::event(e);
}

// ---------------------------------------------------------------------------------------------

EventLogWidget::EventLogWidget(QWidget* parent) : QWidget(parent) {
  level_ = new QComboBox;
  level_->addItem(tr("All levels"), All);
  level_->addItem(tr("Info and above"), InfoAndAbove);
  level_->addItem(tr("Warnings and errors"), WarningsAndErrors);
  level_->addItem(tr("Errors only"), ErrorsOnly);
  level_->setToolTip(tr("Show only the messages of this level or above"));
  block_ = new QComboBox;
  block_->addItem(tr("all blocks"), allBlocks);
  block_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  block_->setToolTip(tr("Show only the messages of one block"));
  text_ = new QLineEdit;
  text_->setPlaceholderText(tr("filter text"));
  text_->setClearButtonEnabled(true);
  text_->setToolTip(tr("Show only the messages whose text or block contains this (upper and lower case alike)"));
  clearButton_ = new QPushButton(tr("Clear"));
  clearButton_->setToolTip(tr("Remove every message from the log"));
  diagram_ = new LogCountDiagram;
  diagram_->setTooltipSource([this] { return countsTooltip(); });

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(0, 0, 0, 0);
  bar->addWidget(new QLabel(tr("Level")));
  bar->addWidget(level_);
  bar->addWidget(new QLabel(tr("Block")));
  bar->addWidget(block_);
  bar->addWidget(text_, 1);
  bar->addWidget(clearButton_);
  bar->addWidget(diagram_);

  table_ = new QTableWidget(0, 4);
  table_->setHorizontalHeaderLabels({tr("Time"), tr("Level"), tr("Block"), tr("Message")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionsClickable(true);
  table_->horizontalHeader()->setSortIndicatorShown(true);
  table_->horizontalHeader()->setSortIndicator(0, Qt::AscendingOrder);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setWordWrap(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->setSpacing(2);
  layout->addLayout(bar);
  layout->addWidget(table_, 1);

  connect(level_, &QComboBox::currentIndexChanged, this, [this] { applyFilters(); });
  connect(block_, &QComboBox::currentIndexChanged, this, [this] { applyFilters(); });
  connect(text_, &QLineEdit::textChanged, this, [this](const QString& t) {
    textFilter_ = t;
    applyFilters();
  });
  connect(clearButton_, &QPushButton::clicked, this, &EventLogWidget::clear);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (QTableWidgetItem* b = table_->item(row, 2)) emit blockActivated(b->data(Qt::UserRole).toInt());
  });
  connect(table_->horizontalHeader(), &QHeaderView::sectionClicked, this, [this](int column) {
    flush();
    sortAscending_ = column == sortColumn_ ? !sortAscending_ : true;
    sortColumn_ = column;
    const Qt::SortOrder order = sortAscending_ ? Qt::AscendingOrder : Qt::DescendingOrder;
    table_->sortItems(column, order);
    table_->horizontalHeader()->setSortIndicator(column, order);
  });
  updateDiagram();
}

QString EventLogWidget::blockLabel(int blockId) const {
  if (blockId < 0) return tr("net");
  auto it = blocks_.constFind(blockId);
  if (it != blocks_.constEnd() && !it->name.isEmpty()) return it->name;
  return QStringLiteral("#%1").arg(blockId);
}

void EventLogWidget::append(int level, int blockId, const QString& block, const QString& text) {
  level = std::clamp(level, static_cast<int>(LogLevel::Debug), static_cast<int>(LogLevel::Error));
  if (blockId < -1) blockId = -1;
  ++counts_[static_cast<std::size_t>(level)];
  BlockEntry& entry = blocks_[blockId];
  const bool newBlock = entry.count == 0 && block_->findData(blockId) < 0;
  if (entry.name.isEmpty() && !block.isEmpty()) {
    entry.name = block;
    const int at = block_->findData(blockId);
    if (at >= 0) block_->setItemText(at, block);
  }
  ++entry.count;
  if (newBlock) addBlockChoice(blockId);

  updateDiagram();

  Row row{{}, level, blockId, block.isEmpty() ? (blockId < 0 ? QString() : QStringLiteral("#%1").arg(blockId)) : block, text,
          ++sequence_};
  row.time = QTime::currentTime().toString(QStringLiteral("hh:mm:ss.zzz"));
  // With no row hidden and this one shown, the row is added now. Otherwise it waits for the
  // next turn of the event loop with the others that come meanwhile: the table spends time in
  // proportion to its hidden rows on every insertion, so a burst is inserted in one go.
  if (pending_.empty() && hiddenRows_ == 0 && accepts(level, blockId, row.block, text)) {
    pending_.push_back(std::move(row));
    flush();
    return;
  }
  pending_.push_back(std::move(row));
  if (!flushScheduled_) {
    flushScheduled_ = true;
    QTimer::singleShot(0, this, [this] { flush(); });
  }
}

std::array<QTableWidgetItem*, 4> EventLogWidget::itemsOf(const Row& m) {
  auto* time = new LogItem(m.time);
  time->setData(kSortKey, m.sequence);
  auto* lv = new LogItem(QString::fromLatin1(toString(static_cast<LogLevel>(m.level))));
  lv->setData(kSortKey, m.level);
  auto* b = new LogItem(m.block);
  b->setData(Qt::UserRole, m.blockId);
  auto* msg = new LogItem(m.text);
  std::array<QTableWidgetItem*, 4> items{time, lv, b, msg};
  if (m.level >= static_cast<int>(LogLevel::Warning)) {
    const QColor c = m.level == static_cast<int>(LogLevel::Error) ? kErrorColour : kWarningColour;
    for (QTableWidgetItem* i : items) i->setForeground(c);
  }
  return items;
}

void EventLogWidget::flush() {
  flushScheduled_ = false;
  if (pending_.empty()) return;
  const bool inArrivalOrder = sortColumn_ == 0 && sortAscending_;
  if (inArrivalOrder) {
    // At the end, all in one insertion.
    const int first = table_->rowCount();
    table_->model()->insertRows(first, static_cast<int>(pending_.size()));
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      const int r = first + static_cast<int>(k);
      const auto items = itemsOf(pending_[k]);
      for (int c = 0; c < 4; ++c) table_->setItem(r, c, items[static_cast<std::size_t>(c)]);
      arrival_.push_back(items[0]);
      if (!accepts(r)) {
        table_->setRowHidden(r, true);
        ++hiddenRows_;
      }
    }
  } else {
    // Sorted by another column: each row to its place (after the rows that compare equal, as
    // the stable sort of a header click puts them).
    for (const Row& m : pending_) {
      const auto items = itemsOf(m);
      const QTableWidgetItem* key = items[static_cast<std::size_t>(sortColumn_)];
      int lo = 0, hi = table_->rowCount();
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        const QTableWidgetItem* there = table_->item(mid, sortColumn_);
        const bool before = sortAscending_ ? (*key < *there) : (*there < *key);
        if (before) hi = mid;
        else lo = mid + 1;
      }
      table_->insertRow(lo);
      for (int c = 0; c < 4; ++c) table_->setItem(lo, c, items[static_cast<std::size_t>(c)]);
      arrival_.push_back(items[0]);
      if (!accepts(lo)) {
        table_->setRowHidden(lo, true);
        ++hiddenRows_;
      }
    }
  }
  pending_.clear();
  // Over the cap: the oldest rows go, a hundredth of the cap at a time.
  if (table_->rowCount() > maxRows_) {
    dropOldest(table_->rowCount() - maxRows_ + std::max(1, maxRows_ / 100) - 1);
    updateDiagram();
  }
  if (inArrivalOrder) scheduleScroll();
}

void EventLogWidget::dropOldest(int n) {
  n = std::min(n, static_cast<int>(arrival_.size()));
  if (n <= 0) return;
  const bool inArrivalOrder = sortColumn_ == 0 && sortAscending_;
  std::vector<int> emptied;
  for (int k = 0; k < n; ++k) {
    QTableWidgetItem* oldest = arrival_[static_cast<std::size_t>(k)];
    const int row = inArrivalOrder ? k : table_->row(oldest);
    const int level = table_->item(row, 1)->data(kSortKey).toInt();
    const int id = table_->item(row, 2)->data(Qt::UserRole).toInt();
    if (table_->isRowHidden(row)) --hiddenRows_;
    --counts_[static_cast<std::size_t>(level)];
    auto it = blocks_.find(id);
    if (it != blocks_.end() && --it->count == 0) emptied.push_back(id);
    // Sorted by another column the oldest rows are scattered: one at a time.
    if (!inArrivalOrder) table_->removeRow(row);
  }
  // In arrival order they are the first rows: removed in one go (the table's header rebuilds
  // its list of hidden rows once per removal, not once per row).
  if (inArrivalOrder) table_->model()->removeRows(0, n);
  arrival_.erase(arrival_.begin(), arrival_.begin() + n);
  for (int id : emptied) removeBlockChoice(id);
}

void EventLogWidget::clear() {
  pending_.clear();
  table_->setRowCount(0);
  hiddenRows_ = 0;
  arrival_.clear();
  counts_ = {};
  const int keep = blockFilter();
  for (auto it = blocks_.begin(); it != blocks_.end();) {
    if (it.key() == keep) {
      it->count = 0;
      ++it;
    } else {
      it = blocks_.erase(it);
    }
  }
  const QSignalBlocker same(block_);
  for (int i = block_->count() - 1; i >= 1; --i)
    if (block_->itemData(i).toInt() != keep) block_->removeItem(i);
  updateDiagram();
}

void EventLogWidget::addBlockChoice(int blockId) {
  block_->addItem(blockLabel(blockId), blockId);
}

void EventLogWidget::removeBlockChoice(int blockId) {
  if (blockId == blockFilter()) return;  // the choice in use stays, with no rows
  const int at = block_->findData(blockId);
  const QSignalBlocker same(block_);  // the current choice stays what it was: no new filtering
  if (at > 0) block_->removeItem(at);
  blocks_.remove(blockId);
}

void EventLogWidget::setMaxRows(int n) {
  flush();
  maxRows_ = std::max(1, n);
  if (table_->rowCount() > maxRows_) {
    dropOldest(table_->rowCount() - maxRows_);
    updateDiagram();
  }
}

void EventLogWidget::setLevelFilter(LevelFilter f) { level_->setCurrentIndex(level_->findData(f)); }

EventLogWidget::LevelFilter EventLogWidget::levelFilter() const {
  return static_cast<LevelFilter>(level_->currentData().toInt());
}

void EventLogWidget::setBlockFilter(int blockId) {
  int at = block_->findData(blockId);
  if (at < 0) {
    // A block with no messages yet: a choice for it, kept until other messages come.
    blocks_[blockId];
    addBlockChoice(blockId);
    at = block_->count() - 1;
  }
  block_->setCurrentIndex(at);
}

int EventLogWidget::blockFilter() const { return block_->currentData().toInt(); }

void EventLogWidget::setTextFilter(const QString& text) { text_->setText(text); }

bool EventLogWidget::accepts(int level, int blockId, const QString& block, const QString& text) const {
  const int minimum = levelFilter() == All                 ? static_cast<int>(LogLevel::Debug)
                      : levelFilter() == InfoAndAbove      ? static_cast<int>(LogLevel::Info)
                      : levelFilter() == WarningsAndErrors ? static_cast<int>(LogLevel::Warning)
                                                           : static_cast<int>(LogLevel::Error);
  if (level < minimum) return false;
  const int wanted = blockFilter();
  if (wanted != allBlocks && blockId != wanted) return false;
  if (!textFilter_.isEmpty() && !text.contains(textFilter_, Qt::CaseInsensitive) && !block.contains(textFilter_, Qt::CaseInsensitive))
    return false;
  return true;
}

bool EventLogWidget::accepts(int row) const {
  const QTableWidgetItem* b = table_->item(row, 2);
  return accepts(table_->item(row, 1)->data(kSortKey).toInt(), b->data(Qt::UserRole).toInt(), b->text(), table_->item(row, 3)->text());
}

void EventLogWidget::applyFilters() {
  flush();
  table_->setUpdatesEnabled(false);
  hiddenRows_ = 0;
  for (int r = 0; r < table_->rowCount(); ++r) {
    const bool hide = !accepts(r);
    if (table_->isRowHidden(r) != hide) table_->setRowHidden(r, hide);
    hiddenRows_ += hide ? 1 : 0;
  }
  table_->setUpdatesEnabled(true);
}

int EventLogWidget::visibleRows() const {
  int n = 0;
  for (int r = 0; r < table_->rowCount(); ++r) n += table_->isRowHidden(r) ? 0 : 1;
  return n;
}

long long EventLogWidget::count(int level) const {
  if (level < 0 || level >= static_cast<int>(counts_.size())) return 0;
  return counts_[static_cast<std::size_t>(level)];
}

long long EventLogWidget::blockCount(int blockId) const {
  auto it = blocks_.constFind(blockId);
  return it == blocks_.constEnd() ? 0 : it->count;
}

std::vector<std::pair<int, long long>> EventLogWidget::topBlocks(int n) const {
  std::vector<std::pair<int, long long>> all;
  all.reserve(static_cast<std::size_t>(blocks_.size()));
  for (auto it = blocks_.constBegin(); it != blocks_.constEnd(); ++it)
    if (it->count > 0) all.emplace_back(it.key(), it->count);
  const auto most = [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; };
  const std::size_t k = std::min(all.size(), static_cast<std::size_t>(std::max(0, n)));
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end(), most);
  all.resize(k);
  return all;
}

QString EventLogWidget::countsTooltip() const {
  QString tip = tr("<b>%1</b> info, <b>%2</b> warnings, <b>%3</b> errors")
                    .arg(counts_[1])
                    .arg(counts_[2])
                    .arg(counts_[3]);
  if (counts_[0] > 0) tip += tr(", %1 debug").arg(counts_[0]);
  const auto top = topBlocks(5);
  if (!top.empty()) {
    tip += tr("<br>Most messages:");
    for (const auto& [id, n] : top) tip += QStringLiteral("<br>%1: %2").arg(blockLabel(id).toHtmlEscaped()).arg(n);
  }
  return tip;
}

void EventLogWidget::updateDiagram() { diagram_->setCounts(counts_[1], counts_[2], counts_[3]); }

void EventLogWidget::scheduleScroll() {
  if (scrollPending_) return;
  scrollPending_ = true;
  QTimer::singleShot(0, this, [this] {
    scrollPending_ = false;
    table_->scrollToBottom();
  });
}

}  // namespace inet::designer
