#pragma once
// The block search at the cursor: a small popup with a search line and the matching blocks.
// Tab on the canvas opens it at the cursor; a link dragged onto empty canvas opens it too,
// showing only the blocks with an input that accepts the link's data type.

#include <QFrame>
#include <string>

class QLineEdit;
class QListWidget;

namespace inet::designer {

class BlockSearchPopup : public QFrame {
  Q_OBJECT
 public:
  explicit BlockSearchPopup(QWidget* parent = nullptr);
  /// Shows the popup with its top-left corner at `globalPos`, the search line empty and
  /// focused. A non-empty `acceptType` lists only blocks with an input that accepts it.
  void open(QPoint globalPos, const std::string& acceptType = {});
  QLineEdit* filterEdit() const { return filter_; }
  QListWidget* list() const { return list_; }
  /// The types listed, best match first.
  QStringList shownTypes() const;
  const std::string& acceptType() const { return accept_; }

 signals:
  /// The user chose `type` (Enter, or a click on it). The popup has closed.
  void chosen(QString type);
  /// The popup closed without a choice (Escape, a click elsewhere).
  void dismissed();

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;
  void hideEvent(QHideEvent* e) override;

 private:
  void refill();
  void choose(const QString& type);
  QLineEdit* filter_;
  QListWidget* list_;
  std::string accept_;
  bool chose_ = false;
};

}  // namespace inet::designer
