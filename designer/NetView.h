#pragma once
#include <QGraphicsView>

namespace inet::designer {

/// The canvas view: wheel zooms about the cursor, the middle button (or Alt+left) pans,
/// dragging on empty canvas selects with a rubber band; palette entries can be dropped on it.
/// Tab asks for the block search at the cursor (searchRequested).
class NetView : public QGraphicsView {
  Q_OBJECT
 public:
  explicit NetView(QWidget* parent = nullptr);
  /// Zooms so that every block is visible.
  void frameAll();

 signals:
  void dropBlock(QString type, QPointF scenePos);
  /// Tab was pressed; `scenePos` is under the cursor (the centre of the view when the cursor is
  /// elsewhere).
  void searchRequested(QPointF scenePos);

 protected:
  bool event(QEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dragMoveEvent(QDragMoveEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  bool panning_ = false;
  QPoint last_;
};

}  // namespace inet::designer
