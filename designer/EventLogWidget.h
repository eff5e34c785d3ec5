#pragma once
// The Designer's event log: the messages of the blocks in a table sorted by time, a filter bar
// (level, block, text) and a small diagram of the message count per level.

#include <QHash>
#include <QString>
#include <QWidget>
#include <array>
#include <deque>
#include <functional>
#include <vector>

class QComboBox;
class QLineEdit;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace inet::designer {

/// The message count per level as three vertical bars (info, warning, error), each as high as
/// its count relative to the largest of the three (linear; a non-zero count gets at least one
/// pixel), with the count written beside it. The tooltip lists the counts per level and the
/// five blocks with the most messages. Drawn with QPainter from counters the EventLogWidget
/// keeps up to date; nothing is rescanned.
class LogCountDiagram : public QWidget {
  Q_OBJECT
 public:
  explicit LogCountDiagram(QWidget* parent = nullptr);
  /// The counts drawn, for info, warning and error.
  void setCounts(long long info, long long warning, long long error);
  long long count(int bar) const { return counts_.at(static_cast<std::size_t>(bar)); }
  /// The rectangle of bar 0 (info), 1 (warning) or 2 (error) in widget pixels, as painted.
  QRect barRect(int bar) const;
  /// The height in pixels of the tallest possible bar (the one with the largest count).
  int fullHeight() const;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override { return sizeHint(); }
  /// Makes the text of the tooltip when it is asked for (rich text).
  void setTooltipSource(std::function<QString()> source) { tipSource_ = std::move(source); }
  /// The bar colours: info, warning, error.
  static QColor colour(int bar);

 protected:
  void paintEvent(QPaintEvent*) override;
  bool event(QEvent* e) override;

 private:
  QRect barArea(int bar) const;
  std::array<long long, 3> counts_{};
  std::function<QString()> tipSource_;
};

/// The event log: a table with the columns Time (hh:mm:ss.zzz, stamped on arrival), Level,
/// Block (the block id in Qt::UserRole; -1 for messages about the whole net) and Message, in
/// the order the messages arrived. Errors are red, warnings orange. A click on a column header
/// sorts by that column (a click on Time goes back to arrival order). The filter bar above it
/// hides the rows (it does not remove them) that are below a level, of another block or
/// without a text; a click on a row emits blockActivated() with its block id.
class EventLogWidget : public QWidget {
  Q_OBJECT
 public:
  /// The level filter's choices, in the order of its combo box.
  enum LevelFilter { All, InfoAndAbove, WarningsAndErrors, ErrorsOnly };

  explicit EventLogWidget(QWidget* parent = nullptr);

  /// Adds a message. `level` is an inet::LogLevel (Debug 0, Info 1, Warning 2, Error 3; other
  /// values are clamped to that range), `blockId` -1 for the whole net; `block` is the block's
  /// name (when empty, "#id" is shown). The counters and the diagram count it at once. Its row
  /// is added at once too while no row is hidden and the filters show it; otherwise (a filter
  /// hides rows) it is added at the next turn of the event loop together with the messages that
  /// arrive meanwhile, or by flush(): the table spends time in proportion to its hidden rows on
  /// every insertion, so a burst is inserted in one go.
  void append(int level, int blockId, const QString& block, const QString& text);
  /// Removes every row and zeroes the counters.
  void clear();
  /// Adds the rows of the messages that wait for the next turn of the event loop (see append()).
  void flush();

  /// The table (columns Time, Level, Block, Message; column 2 has the block id in Qt::UserRole).
  QTableWidget* table() const { return table_; }
  QComboBox* levelFilterBox() const { return level_; }
  QComboBox* blockFilterBox() const { return block_; }
  QLineEdit* textFilterEdit() const { return text_; }
  QPushButton* clearButton() const { return clearButton_; }
  LogCountDiagram* diagram() const { return diagram_; }

  void setLevelFilter(LevelFilter f);
  LevelFilter levelFilter() const;
  /// Shows only the messages of this block; `allBlocks` (the default) shows every block.
  void setBlockFilter(int blockId);
  int blockFilter() const;
  /// Shows only the messages whose text or block name contains `text` (case-insensitive).
  void setTextFilter(const QString& text);
  static constexpr int allBlocks = -2;

  /// At most this many rows are kept (default 50 000; values below 1 are taken as 1). When a
  /// message would make one more, the oldest rows are dropped, a hundredth of the cap at once
  /// (so the table then holds 99 % of it; one row for caps below 200), and their counts are
  /// taken off the counters. A smaller cap set here drops down to it exactly.
  void setMaxRows(int n);
  int maxRows() const { return maxRows_; }

  /// The number of messages of a level in the log (hidden or not, and those still waiting).
  long long count(int level) const;
  /// The number of messages of a block in the table.
  long long blockCount(int blockId) const;
  /// The rows the filters leave visible.
  int visibleRows() const;
  /// The blocks with the most messages, most first (ties: smaller id first), at most `n`.
  std::vector<std::pair<int, long long>> topBlocks(int n) const;
  /// The diagram's tooltip: counts per level and the five blocks with the most messages.
  QString countsTooltip() const;
  /// The text shown for a block in the Block column and in the block filter.
  QString blockLabel(int blockId) const;

 signals:
  /// A row was clicked: the id of its block (-1 for messages about the whole net).
  void blockActivated(int blockId);

 private:
  struct BlockEntry {
    QString name;
    long long count = 0;
  };
  struct Row {
    QString time;
    int level;
    int blockId;
    QString block;  ///< as shown in the Block column
    QString text;
    long long sequence;
  };
  bool accepts(int row) const;
  bool accepts(int level, int blockId, const QString& block, const QString& text) const;
  static std::array<QTableWidgetItem*, 4> itemsOf(const Row& m);
  void applyFilters();
  void dropOldest(int n);
  void addBlockChoice(int blockId);
  void removeBlockChoice(int blockId);
  void updateDiagram();
  void scheduleScroll();

  QTableWidget* table_ = nullptr;
  QComboBox* level_ = nullptr;
  QComboBox* block_ = nullptr;
  QLineEdit* text_ = nullptr;
  QPushButton* clearButton_ = nullptr;
  LogCountDiagram* diagram_ = nullptr;
  std::array<long long, 4> counts_{};
  QHash<int, BlockEntry> blocks_;
  /// The Time items in arrival order, to find the oldest row when sorted by another column.
  std::deque<QTableWidgetItem*> arrival_;
  std::vector<Row> pending_;
  int hiddenRows_ = 0;
  bool flushScheduled_ = false;
  long long sequence_ = 0;
  int maxRows_ = 50000;
  int sortColumn_ = 0;
  bool sortAscending_ = true;
  bool scrollPending_ = false;
  QString textFilter_;
};

}  // namespace inet::designer
