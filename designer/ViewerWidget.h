#pragma once
#include <QImage>
#include <QWidget>

#include "logicnet/Value.h"

class QLabel;
class QScrollArea;

namespace inet::designer {

/// Shows one value: images with zoom (Ctrl+wheel, or the +/- keys) and the pixel value and
/// coordinates under the cursor; numbers, text and lists as text.
class ViewerWidget : public QWidget {
  Q_OBJECT
 public:
  explicit ViewerWidget(QWidget* parent = nullptr);
  /// Shows `v`, titled `what` ("threshold.image").
  void show(const QString& what, const Value& v);
  void clear();
  QString title() const;
  /// The displayed image (8-bit RGB), for tests.
  const QImage& image() const { return shown_; }

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void rescale();
  QLabel* title_;
  QLabel* picture_;
  QLabel* info_;
  QScrollArea* scroll_;
  QImage shown_;
  Value value_;
  double zoom_ = 1.0;
  bool fitted_ = false;
};

/// An 8-bit RGB rendering of an image of any depth and channel count (float and 16-bit
/// images are scaled from their minimum to their maximum).
QImage toQImage(const Value& image);

}  // namespace inet::designer
