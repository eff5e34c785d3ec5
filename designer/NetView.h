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
  /// Zooms so that every block is visible, and keeps them so when the view is resized (the
  /// window's docks settling, a dock shown) until the user zooms, pans or clicks the canvas.
  void frameAll();
  /// True while the view keeps every block framed (see frameAll()).
  bool isFramed() const { return framed_; }
  /// The view stays as it is from now on (it was moved on purpose: a search result, the minimap).
  void stopFraming() { framed_ = false; }

 signals:
  void dropBlock(QString type, QPointF scenePos);
  /// Tab was pressed; `scenePos` is under the cursor (the centre of the view when the cursor is
  /// elsewhere).
  void searchRequested(QPointF scenePos);

 protected:
  bool event(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dragMoveEvent(QDragMoveEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void fit();
  bool panning_ = false;
  bool framed_ = false;
  QPoint last_;
};

}  // namespace inet::designer
