#pragma once
#include <QString>
#include <QWidget>
#include <vector>

namespace inet::designer {

/// A line plot of a series drawn with QPainter: sample i at x = i + 1 (a run or an iteration),
/// the y axis from the smallest to the largest finite sample (one unit either side when they
/// are equal), labelled at both ends. NaN samples are gaps. The last sample is marked. The
/// cursor's sample (the nearest in x) is named in the tooltip: "run 3: 0.25".
class PlotWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PlotWidget(QWidget* parent = nullptr);
  void setSeries(std::vector<double> samples);
  const std::vector<double>& series() const { return samples_; }
  std::size_t sampleCount() const { return samples_.size(); }
  /// Axis names, e.g. "run" and "value".
  void setLabels(const QString& x, const QString& y);
  /// The y axis range (the finite samples' min and max; widened when they are equal).
  double yMin() const { return lo_; }
  double yMax() const { return hi_; }
  /// The widget point of sample `i` (for tests and tooltips).
  QPointF pointOf(std::size_t i) const;
  /// The index of the sample nearest in x to widget point `p` (-1 when there are none).
  int sampleAt(QPointF p) const;
  QSize sizeHint() const override { return {320, 180}; }
  QSize minimumSizeHint() const override { return {120, 80}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  QRectF plotArea() const;
  std::vector<double> samples_;
  double lo_ = 0, hi_ = 1;
  QString xLabel_ = "run", yLabel_;
};

}  // namespace inet::designer
