#include "NetView.h"

#include <QCursor>
#include <QDragEnterEvent>
#include <QKeyEvent>
#include <QMimeData>
#include <QScrollBar>
#include <QWheelEvent>

namespace inet::designer {

NetView::NetView(QWidget* parent) : QGraphicsView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setDragMode(QGraphicsView::RubberBandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
  setAcceptDrops(true);
  // The canvas is large and fixed (see NetScene); it is panned with the middle button or
  // Alt + drag, so scroll bars would only show a tiny thumb.
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void NetView::frameAll() {
  framed_ = true;
  fit();
}

void NetView::resizeEvent(QResizeEvent* e) {
  QGraphicsView::resizeEvent(e);
  if (framed_) fit();
}

void NetView::fit() {
  if (!scene()) return;
  QRectF r = scene()->itemsBoundingRect().adjusted(-40, -40, 40, 40);
  if (r.isEmpty()) r = QRectF(-200, -150, 400, 300);
  fitInView(r, Qt::KeepAspectRatio);
  if (transform().m11() > 1.5) setTransform(QTransform::fromScale(1.5, 1.5));
  centerOn(r.center());
}

bool NetView::event(QEvent* e) {
  // Tab would move the keyboard focus to the next widget; on the canvas it opens the search.
  if (e->type() == QEvent::KeyPress) {
    framed_ = false;
    auto* k = static_cast<QKeyEvent*>(e);
    if (k->key() == Qt::Key_Tab && !(k->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::ShiftModifier))) {
      QPoint at = viewport()->mapFromGlobal(QCursor::pos());
      if (!viewport()->rect().contains(at)) at = viewport()->rect().center();
      emit searchRequested(mapToScene(at));
      return true;
    }
  }
  return QGraphicsView::event(e);
}

void NetView::wheelEvent(QWheelEvent* e) {
  framed_ = false;
  double f = e->angleDelta().y() > 0 ? 1.15 : 1 / 1.15;
  double s = transform().m11() * f;
  if (s < 0.05 || s > 8) return;
  scale(f, f);
}

void NetView::mousePressEvent(QMouseEvent* e) {
  framed_ = false;  // the user works on the canvas: it stays where it is
  if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && e->modifiers() & Qt::AltModifier)) {
    panning_ = true;
    last_ = e->pos();
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  QGraphicsView::mousePressEvent(e);
}

void NetView::mouseMoveEvent(QMouseEvent* e) {
  if (panning_) {
    QPoint d = e->pos() - last_;
    last_ = e->pos();
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
    return;
  }
  QGraphicsView::mouseMoveEvent(e);
}

void NetView::mouseReleaseEvent(QMouseEvent* e) {
  if (panning_) {
    panning_ = false;
    unsetCursor();
    return;
  }
  QGraphicsView::mouseReleaseEvent(e);
}

void NetView::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasFormat("application/x-inet-block")) e->acceptProposedAction();
}

void NetView::dragMoveEvent(QDragMoveEvent* e) {
  if (e->mimeData()->hasFormat("application/x-inet-block")) e->acceptProposedAction();
}

void NetView::dropEvent(QDropEvent* e) {
  if (!e->mimeData()->hasFormat("application/x-inet-block")) return;
  emit dropBlock(QString::fromUtf8(e->mimeData()->data("application/x-inet-block")), mapToScene(e->position().toPoint()));
  e->acceptProposedAction();
}

}  // namespace inet::designer
