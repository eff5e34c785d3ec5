#include "Minimap.h"

#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>

#include "NetView.h"

namespace inet::designer {

Minimap::Minimap(NetView* main, QWidget* parent) : QGraphicsView(parent), main_(main) {
  setScene(main->scene());
  setInteractive(false);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setRenderHint(QPainter::Antialiasing, false);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
  setFrameShape(QFrame::Box);
  setToolTip(tr("Overview of the net: click or drag to move the canvas there"));
  setCursor(Qt::PointingHandCursor);
  // The net changes often while it is edited or run: refit at most every 250 ms.
  refit_.setSingleShot(true);
  refit_.setInterval(250);
  connect(&refit_, &QTimer::timeout, this, &Minimap::refit);
  if (scene()) connect(scene(), &QGraphicsScene::changed, this, [this] {
      if (!refit_.isActive()) refit_.start();
    });
  // Pans arrive as scroll bar moves, zooms as repaints of the main view.
  connect(main->horizontalScrollBar(), &QScrollBar::valueChanged, this, &Minimap::follow);
  connect(main->verticalScrollBar(), &QScrollBar::valueChanged, this, &Minimap::follow);
  main->viewport()->installEventFilter(this);
  refit();
}

QRectF Minimap::visibleArea() const {
  if (!main_) return {};
  return main_->mapToScene(main_->viewport()->rect()).boundingRect();
}

void Minimap::refit() {
  if (!scene()) return;
  QRectF r = scene()->itemsBoundingRect();
  if (r.isEmpty()) r = QRectF(-200, -150, 400, 300);
  r = r.adjusted(-40, -40, 40, 40);
  fitInView(r, Qt::KeepAspectRatio);
  centerOn(r.center());
  stale_ = true;
  viewport()->update();
}

void Minimap::paintEvent(QPaintEvent*) {
  const qreal dpr = viewport()->devicePixelRatioF();
  const QSize size = viewport()->size() * dpr;
  if (stale_ || picture_.size() != size) {
    picture_ = QPixmap(size);
    picture_.setDevicePixelRatio(dpr);
    picture_.fill(scene() ? scene()->backgroundBrush().color() : palette().color(QPalette::Base));
    if (scene()) {
      QPainter p(&picture_);
      const QRectF target(QPointF(0, 0), QSizeF(viewport()->size()));
      scene()->render(&p, target, mapToScene(viewport()->rect()).boundingRect(), Qt::IgnoreAspectRatio);
    }
    stale_ = false;
    ++renders_;
  }
  QPainter p(viewport());
  p.drawPixmap(0, 0, picture_);
  p.setTransform(viewportTransform());
  drawForeground(&p, mapToScene(viewport()->rect()).boundingRect());
}

void Minimap::follow() {
  QRectF v = visibleArea();
  if (v == shown_) return;
  viewport()->update();
}

void Minimap::drawForeground(QPainter* p, const QRectF&) {
  shown_ = visibleArea();
  if (shown_.isEmpty()) return;
  p->save();
  QPen pen(QColor(255, 200, 40), 0);  // cosmetic: one pixel at any scale
  pen.setCosmetic(true);
  pen.setWidthF(2);
  p->setPen(pen);
  p->setBrush(QColor(255, 200, 40, 40));
  p->drawRect(shown_);
  p->restore();
}

void Minimap::moveMainTo(QPoint at) {
  if (!main_) return;
  main_->stopFraming();
  main_->centerOn(mapToScene(at));
  follow();
}

void Minimap::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  dragging_ = true;
  moveMainTo(e->position().toPoint());
}

void Minimap::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_) moveMainTo(e->position().toPoint());
}

void Minimap::mouseReleaseEvent(QMouseEvent*) { dragging_ = false; }

void Minimap::wheelEvent(QWheelEvent* e) { e->accept(); }  // the overview does not zoom

void Minimap::resizeEvent(QResizeEvent* e) {
  QGraphicsView::resizeEvent(e);
  refit();
}

bool Minimap::eventFilter(QObject* o, QEvent* e) {
  if (main_ && o == main_->viewport() && (e->type() == QEvent::Paint || e->type() == QEvent::Resize)) follow();
  return QGraphicsView::eventFilter(o, e);
}

}  // namespace inet::designer
