#include "PlotWidget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

namespace inet::designer {

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMouseTracking(true);
}

void PlotWidget::setSeries(std::vector<double> samples) {
  samples_ = std::move(samples);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double s : samples_)
    if (std::isfinite(s)) {
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  if (!std::isfinite(lo)) {
    lo_ = 0;
    hi_ = 1;
  } else if (hi == lo) {
    lo_ = lo - 1;
    hi_ = hi + 1;
  } else {
    lo_ = lo;
    hi_ = hi;
  }
  update();
}

void PlotWidget::setLabels(const QString& x, const QString& y) {
  xLabel_ = x;
  yLabel_ = y;
  update();
}

QRectF PlotWidget::plotArea() const {
  const QFontMetrics fm(font());
  double left = fm.horizontalAdvance("-0.000000e+00") + 8.0;
  return QRectF(left, fm.height() + 6.0, std::max(10.0, width() - left - 12.0), std::max(10.0, height() - 3.0 * fm.height() - 16.0));
}

QPointF PlotWidget::pointOf(std::size_t i) const {
  QRectF a = plotArea();
  double n = static_cast<double>(std::max<std::size_t>(samples_.size(), 2) - 1);
  double x = a.left() + (samples_.size() <= 1 ? 0.5 * a.width() : a.width() * static_cast<double>(i) / n);
  double v = i < samples_.size() ? samples_[i] : lo_;
  double y = a.bottom() - a.height() * (v - lo_) / (hi_ - lo_);
  return {x, y};
}

int PlotWidget::sampleAt(QPointF p) const {
  if (samples_.empty()) return -1;
  if (samples_.size() == 1) return 0;
  const QRectF a = plotArea();
  const double n = static_cast<double>(samples_.size() - 1);
  return static_cast<int>(std::clamp(std::lround((p.x() - a.left()) / a.width() * n), 0L, static_cast<long>(samples_.size() - 1)));
}

void PlotWidget::mouseMoveEvent(QMouseEvent* e) {
  const int i = sampleAt(e->position());
  const QString tip = i < 0 ? QString() : QString("%1 %2: %3").arg(xLabel_).arg(i + 1).arg(samples_[static_cast<std::size_t>(i)], 0, 'g', 8);
  setToolTip(tip);
  if (!tip.isEmpty()) QToolTip::showText(e->globalPosition().toPoint(), tip, this);
}

void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF a = plotArea();
  const QFontMetrics fm(font());
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(a);
  p.setPen(palette().color(QPalette::Text));
  auto num = [](double v) { return QString::number(v, 'g', 6); };
  p.drawText(QRectF(0, a.top() - fm.height() / 2.0, a.left() - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter, num(hi_));
  p.drawText(QRectF(0, a.bottom() - fm.height() / 2.0, a.left() - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter, num(lo_));
  p.drawText(QRectF(a.left(), 0, a.width(), fm.height() + 4), Qt::AlignLeft | Qt::AlignVCenter, yLabel_);
  const double n = static_cast<double>(samples_.size());
  p.drawText(QRectF(a.left(), a.bottom() + 2, a.width(), fm.height() + 2), Qt::AlignLeft | Qt::AlignTop, "1");
  p.drawText(QRectF(a.left(), a.bottom() + 2, a.width(), fm.height() + 2), Qt::AlignRight | Qt::AlignTop, num(std::max(1.0, n)));
  p.drawText(QRectF(a.left(), a.bottom() + 2, a.width(), 2 * fm.height() + 6), Qt::AlignHCenter | Qt::AlignBottom, xLabel_);
  if (samples_.empty()) return;
  QPainterPath path;
  bool open = false;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (!std::isfinite(samples_[i])) {
      open = false;
      continue;
    }
    QPointF q = pointOf(i);
    if (open) path.lineTo(q); else path.moveTo(q);
    open = true;
  }
  p.setPen(QPen(QColor(40, 120, 220), 1.6));
  p.drawPath(path);
  p.setBrush(QColor(40, 120, 220));
  if (samples_.size() <= 200)
    for (std::size_t i = 0; i < samples_.size(); ++i)
      if (std::isfinite(samples_[i])) p.drawEllipse(pointOf(i), 2.2, 2.2);
  if (std::isfinite(samples_.back())) {
    p.setBrush(QColor(230, 80, 40));
    p.setPen(Qt::NoPen);
    p.drawEllipse(pointOf(samples_.size() - 1), 4, 4);
  }
}

}  // namespace inet::designer
