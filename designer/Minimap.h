#pragma once
#include <QGraphicsView>
#include <QPixmap>
#include <QPointer>
#include <QTimer>

namespace inet::designer {

class NetView;

/// An overview of the whole net: a QGraphicsView on the main view's scene, scaled so that every
/// block fits, with a rectangle showing the part the main view shows. A click or a drag moves
/// the main view there (its centre goes to the scene point under the cursor). It follows the
/// main view's pan and zoom and the net's changes by itself; the window only places it, for
/// example in a corner of the canvas or in a dock. The overview of the net is drawn once into a
/// picture after each change of the net (at most every 250 ms) and only the rectangle is drawn
/// when the main view moves, so that it adds next to nothing to a pan or a zoom:
///
///   auto* map = new Minimap(view, dock);   // view: the window's NetView
class Minimap : public QGraphicsView {
  Q_OBJECT
 public:
  Minimap(NetView* main, QWidget* parent = nullptr);
  /// The scene rectangle the main view shows (drawn as the rectangle).
  QRectF visibleArea() const;
  /// Scales the overview so that every item fits and draws it again (called by itself when the
  /// net changes).
  void refit();
  /// Times the overview was drawn from the scene (for tests and benchmarks).
  int renders() const { return renders_; }
  QSize sizeHint() const override { return {240, 160}; }

 protected:
  void paintEvent(QPaintEvent* e) override;
  void drawForeground(QPainter* p, const QRectF& rect) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void moveMainTo(QPoint at);
  void follow();
  QPointer<NetView> main_;
  QRectF shown_;  // the visible area last drawn
  QTimer refit_;
  QPixmap picture_;      // the overview of the scene at the current fit
  bool stale_ = true;    // picture_ must be drawn again
  int renders_ = 0;
  bool dragging_ = false;
};

}  // namespace inet::designer
