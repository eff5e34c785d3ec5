#include "HistogramWidget.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace inet::designer {

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HistogramWidget::clear() {
  counts_.clear();
  ranges_.clear();
  update();
}

void HistogramWidget::setImage(const cv::Mat& image) {
  clear();
  if (image.empty() || image.dims != 2) return;
  cv::Mat src = image;
  // calcHist takes 8U, 16U and 32F; other depths are counted as float.
  if (src.depth() != CV_8U && src.depth() != CV_16U && src.depth() != CV_32F) image.convertTo(src, CV_32F);
  const int n = std::min(src.channels(), 4);
  for (int c = 0; c < n; ++c) {
    float range[2] = {0.f, 256.f};
    cv::Mat one = src, finite;
    int channel = c;
    if (src.depth() != CV_8U) {
      // The range (and the NaN mask) need the channel on its own; 8-bit images are counted in place.
      if (n > 1) cv::extractChannel(src, one, c);
      channel = 0;
      if (one.depth() == CV_32F) {
        finite = one == one;  // NaN is the one value that differs from itself; it is not counted
        finite &= cv::abs(one) <= std::numeric_limits<float>::max();
      }
      double lo = 0, hi = 0;
      cv::minMaxLoc(one, &lo, &hi, nullptr, nullptr, finite);
      range[0] = static_cast<float>(lo);
      // The upper bound is exclusive: widen it so that the maximum is counted.
      range[1] = hi > lo ? std::nextafter(static_cast<float>(hi), std::numeric_limits<float>::infinity()) : static_cast<float>(lo + 1);
    }
    const float* ranges[] = {range};
    int bins = kBins;
    cv::Mat hist;
    cv::calcHist(&one, 1, &channel, finite, hist, 1, &bins, ranges, true, false);
    std::vector<double> counts(kBins);
    for (int b = 0; b < kBins; ++b) counts[static_cast<std::size_t>(b)] = hist.at<float>(b);
    counts_.push_back(std::move(counts));
    ranges_.emplace_back(range[0], range[1]);
  }
  update();
}

void HistogramWidget::setBins(const std::vector<double>& bins, double low, double high) {
  clear();
  counts_.push_back(bins);
  ranges_.emplace_back(low, high);
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm(font());
  const QRectF a(6, 6, std::max(10, width() - 12), std::max(10, height() - 2 * fm.height() - 12));
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(a);
  if (counts_.empty()) return;
  double top = 0;
  for (const auto& c : counts_) top = std::max(top, *std::max_element(c.begin(), c.end()));
  if (top <= 0) top = 1;
  static const QColor bgra[4] = {QColor(40, 90, 230), QColor(30, 170, 60), QColor(220, 50, 40), QColor(120, 120, 120)};
  p.setRenderHint(QPainter::Antialiasing);
  for (std::size_t c = 0; c < counts_.size(); ++c) {
    const auto& counts = counts_[c];
    QColor colour = counts_.size() == 1 ? palette().color(QPalette::Text) : bgra[c];
    QPainterPath path(QPointF(a.left(), a.bottom()));
    const double w = a.width() / static_cast<double>(counts.size());
    for (std::size_t b = 0; b < counts.size(); ++b) {
      double y = a.bottom() - a.height() * counts[b] / top;
      path.lineTo(a.left() + w * static_cast<double>(b), y);
      path.lineTo(a.left() + w * static_cast<double>(b + 1), y);
    }
    path.lineTo(a.right(), a.bottom());
    QColor fill = colour;
    fill.setAlpha(counts_.size() == 1 ? 110 : 60);
    p.setPen(QPen(colour, 1.2));
    p.setBrush(fill);
    p.drawPath(path);
  }
  p.setPen(palette().color(QPalette::Text));
  auto num = [](double v) { return QString::number(v, 'g', 5); };
  p.drawText(QRectF(a.left(), a.bottom() + 2, a.width(), fm.height()), Qt::AlignLeft, num(ranges_[0].first));
  p.drawText(QRectF(a.left(), a.bottom() + 2, a.width(), fm.height()), Qt::AlignRight, num(ranges_[0].second));
  p.drawText(QRectF(a.left(), a.bottom() + 2 + fm.height(), a.width(), fm.height()), Qt::AlignHCenter,
             tr("%1 bins, highest count %2").arg(counts_[0].size()).arg(num(top)));
}

}  // namespace inet::designer
