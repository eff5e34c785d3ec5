#pragma once
#include <QWidget>
#include <opencv2/core.hpp>
#include <vector>

namespace inet::designer {

/// Histograms of an image's channels, computed with cv::calcHist (256 bins: over 0..256 for
/// 8-bit images, over the channel's finite min..max for other depths) and drawn with QPainter,
/// one curve per channel in its colour (blue, green, red, alpha for 3 and 4 channels; gray for 1).
class HistogramWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// Computes the histograms of `image` (1..4 channels, any depth).
  void setImage(const cv::Mat& image);
  /// Shows ready-made bins over [low, high) (an inet::Histogram value).
  void setBins(const std::vector<double>& bins, double low, double high);
  void clear();
  int channels() const { return static_cast<int>(counts_.size()); }
  /// The counts of channel `c`, one per bin.
  const std::vector<double>& counts(int c) const { return counts_.at(static_cast<std::size_t>(c)); }
  /// The value range [low, high) the bins cover, for channel `c`.
  double low(int c) const { return ranges_.at(static_cast<std::size_t>(c)).first; }
  double high(int c) const { return ranges_.at(static_cast<std::size_t>(c)).second; }
  static constexpr int kBins = 256;
  QSize sizeHint() const override { return {320, 200}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::vector<std::vector<double>> counts_;
  std::vector<std::pair<double, double>> ranges_;
};

}  // namespace inet::designer
