#pragma once
#include <QTreeWidget>
#include <QWidget>

class QLineEdit;

namespace inet {
struct BlockInfo;
}

namespace inet::designer {

/// True when block `b` matches the search text `filter`: "" matches every block, "in:TYPE" and
/// "out:TYPE" blocks with such an input or output, other text a part of the type
/// ("Category/Name") or of the description, ignoring case.
bool blockMatches(const BlockInfo& b, const QString& filter);
/// How well `b` matches `filter`, for ordering: 0 the name equals it, 1 the name starts with
/// it, 2 the name contains it, 3 anything else that matches; -1 no match.
int matchRank(const BlockInfo& b, const QString& filter);
/// True when an input of `b` accepts data of type `typeId` (a link from such an output).
bool hasInputAccepting(const BlockInfo& b, const std::string& typeId);

/// Every block of every loaded plug-in as a tree by category, filtered as you type by name,
/// category, description, or port type ("in:image", "out:double"). Double-click or drag a block
/// onto the canvas to add it; Enter in the search line adds the block that
/// matches best (the one whose name is the text typed, or starts with it).
class PaletteWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PaletteWidget(QWidget* parent = nullptr);
  void reload();
  void setFilter(const QString& text);
  QLineEdit* filterEdit() const { return filter_; }
  QTreeWidget* tree() const { return tree_; }
  /// Types shown by the current filter.
  QStringList visibleTypes() const;
  /// The shown type that matches the filter best (what Enter adds), "" when none is shown.
  QString bestMatch() const;

 signals:
  void addBlock(QString type);

 private:
  void applyFilter();
  QLineEdit* filter_;
  QTreeWidget* tree_;
};

}  // namespace inet::designer
