#pragma once
#include <QWidget>

#include "logicnet/Net.h"

class QFormLayout;
class QMenu;
class QLabel;

namespace inet::designer {

/// The selected block's parameters, as editors generated from their descriptions: spin boxes
/// bounded by the hard range, combo boxes for choices, check boxes, file pickers. An invalid
/// value cannot be entered; every field has its documentation as tooltip.
class PropertyWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PropertyWidget(QWidget* parent = nullptr);
  /// Shows the parameters of `block` (nullptr: nothing), and its feedback rule in the net set
  /// with setNet().
  void setBlock(const Block* block);
  void setNet(const Net* net) { net_ = net; }
  int blockId() const { return blockId_; }
  /// The context menu of parameter `param` of the shown block (right-click on its label or
  /// editor): "Expose on the sub-net block". The caller owns it.
  QMenu* paramMenu(const QString& param);

 signals:
  void paramEdited(int blockId, QString param, QString value);
  void renamed(int blockId, QString name);
  /// The block's feedback rule as edited (rule.block is the block), or removed.
  void feedbackEdited(FeedbackRule rule);
  void feedbackRemoved(int blockId);
  /// "Expose on the sub-net block" was chosen for `param` of `blockId`.
  void exposeRequested(int blockId, QString param);
  /// The user took an exposure back ("Stop exposing" in the parameter's menu).
  void unexposeRequested(int blockId, QString param);

 private:
  void addFeedbackRows(const Block& block);
  const Net* net_ = nullptr;
  bool rebuilding_ = false;  // setBlock() is taking the editors down and making new ones
  QFormLayout* form_;
  QLabel* title_;
  int blockId_ = 0;
};

/// The selected block's documentation: description, ports and parameters.
QString blockDocumentationHtml(const BlockInfo& info);

}  // namespace inet::designer
