#pragma once
#include <QTreeWidget>
#include <QWidget>

class QLineEdit;

namespace inet::designer {

/// Every block of every loaded plug-in as a tree by category, filtered as you type by name,
/// category, description, or port type ("in:image", "out:double"). Double-click or drag a block
/// onto the canvas to add it.
class PaletteWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PaletteWidget(QWidget* parent = nullptr);
  void reload();
  void setFilter(const QString& text);
  QLineEdit* filterEdit() const { return filter_; }
  /// Types shown by the current filter.
  QStringList visibleTypes() const;

 signals:
  void addBlock(QString type);

 private:
  void applyFilter();
  QLineEdit* filter_;
  QTreeWidget* tree_;
};

}  // namespace inet::designer
