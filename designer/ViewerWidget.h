#pragma once
// The viewer of one value (an output port's latest value): images with zoom, pan, the pixel
// under the cursor, channel and histogram views and colour maps; shapes drawn on their image;
// numbers large with a plot over runs; feedback histories as a criterion curve; camera models,
// poses and matrices as tables; text.
//
// How a main window uses it (every ViewerWidget is self-contained, so any number of them can
// live in docks side by side):
//   - show(what, value) after a click on a port and after every run; `what` is "block.port".
//     Each show() of a new number value appends one sample to the plot of `what` (its series
//     over runs); showing the same value again (the same payload, e.g. a second click on the
//     port before the next run) adds none.
//   - showOverlay(what, shapes, image) for points2d, keypoints, contours, rects, rotatedrects,
//     circles and segments values, with the image they belong to (for example the nearest
//     image input upstream of the block); an empty image draws them on a black canvas.
//   - setSource(blockId, port) tells the viewer which port it shows; sourceBlock() and
//     sourcePort() give it back, so that after a run the window can refresh every viewer with
//     the value of its own port.
//   - The pin button (setPinned, isPinned, pinnedChanged): a pinned viewer keeps its port:
//     show() and showOverlay() of another title are refused (they return false), so the window
//     sends clicks to an unpinned viewer, or makes a new one (newViewerRequested is emitted by
//     the viewer's "new viewer" button).

#include <QImage>
#include <QWidget>
#include <map>
#include <utility>
#include <opencv2/core.hpp>
#include <vector>

#include "logicnet/Types.h"
#include "logicnet/Value.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QStackedWidget;
class QTableWidget;
class QToolButton;

namespace inet {
class Net;
}

namespace inet::designer {

class HistogramWidget;
class PlotWidget;

/// An image on a canvas that zooms (Ctrl + wheel, + and - keys, about the cursor), pans (drag
/// with the left or middle button, or the arrow keys) and fits the widget (fit(), the F key).
/// It reports the image pixel under the cursor.
class ImageCanvas : public QWidget {
  Q_OBJECT
 public:
  explicit ImageCanvas(QWidget* parent = nullptr);
  /// Shows `image`; keeps the zoom and pan when the size is the same as before, fits otherwise.
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  /// Zooms so that the whole image is visible (at most 100 %), centred.
  void fit();
  /// Zoom factor (1 = one image pixel per screen pixel) and the widget position of the image's
  /// top-left corner.
  double zoom() const { return zoom_; }
  QPointF offset() const { return offset_; }
  /// Zooms by `factor` keeping the image point under widget point `at` in place.
  void zoomBy(double factor, QPointF at);
  void setZoom(double zoom);
  /// Moves the image by `d` widget pixels.
  void panBy(QPointF d);
  /// The image coordinates at widget point `p` (may be outside the image).
  QPointF toImage(QPointF p) const;
  QPointF toWidget(QPointF imagePoint) const;

 signals:
  /// The cursor is over image pixel (x, y) (inside the image).
  void hovered(int x, int y);
  void left();
  void zoomChanged(double zoom);

 protected:
  bool event(QEvent* e) override;
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  QImage image_;
  double zoom_ = 1.0;
  QPointF offset_;
  bool fitted_ = false;  // fit() was the last zoom: a resize fits again
  bool dragging_ = false;
  QPointF last_;
};

/// A vertical colour bar of a colour map with the values at its ends.
class ColourBar : public QWidget {
  Q_OBJECT
 public:
  explicit ColourBar(QWidget* parent = nullptr);
  /// `map` is a cv::ColormapTypes value; low and high the values at the bottom and the top.
  void setRange(int map, double low, double high);
  double low() const { return low_; }
  double high() const { return high_; }
  QSize sizeHint() const override { return {70, 200}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  QImage bar_;
  double low_ = 0, high_ = 1;
};

/// Shows one value; see the top of this header for how a main window drives it.
class ViewerWidget : public QWidget {
  Q_OBJECT
 public:
  /// What an image is shown as (the view selector).
  enum class ImageView { Image, Channel0, Channel1, Channel2, Channel3, Histogram };
  /// Colour maps for 1-channel images (the colour-map selector): None shows gray levels.
  enum class ColourMap { None, Jet, Turbo, Viridis };
  /// Which page of the viewer is showing.
  enum class Page { Message, Image, Histogram, Scalar, Table, Text };

  explicit ViewerWidget(QWidget* parent = nullptr);

  /// Shows `v`, titled `what` ("threshold.image"). Numbers (int, double, bool) also append one
  /// sample to the series of `what` unless `v` is the value (the payload) shown last for it. Returns false (and shows nothing) when the viewer is pinned
  /// to another title.
  bool show(const QString& what, const Value& v);
  /// Shows the shapes value `shapes` (points2d, keypoints, contours, rects, rotatedrects,
  /// circles, segments) drawn on `image` (any image value; empty: a black canvas that holds the
  /// shapes). Returns false when pinned to another title or when `shapes` is not a shapes value.
  bool showOverlay(const QString& what, const Value& shapes, const Value& image);
  /// Appends a sample to the series of `what` without showing it.
  void addRunSample(const QString& what, double value);
  /// Shows `what` with a note instead of a value (the value is not there yet). False when pinned
  /// to another port.
  bool showNote(const QString& what, const QString& note);
  /// Marks what the viewer shows as out of date (the net changed since it was computed, its
  /// value was dropped, its block removed): it stays on the screen greyed, under a banner that
  /// says `why`. The next show(), showOverlay() or showNote() takes the mark away. A viewer that
  /// shows nothing says `why` on its message page.
  void setOutOfDate(const QString& why);
  bool isOutOfDate() const { return outOfDate_; }
  /// The banner's text ("" when the viewer is current).
  QString outOfDateText() const;
  /// True when the viewer shows something (a value, a note), not only its initial hint.
  bool showsSomething() const { return !what_.isEmpty(); }
  /// Forgets the value shown (the series over runs are kept; clearSeries() forgets them).
  void clear();
  void clearSeries();
  /// The title line: "what  —  description of the value".
  QString title() const;
  /// The `what` of the value shown ("" when none).
  QString what() const { return what_; }
  /// The displayed image (8-bit RGB: the image view, channel, colour map or overlay as shown).
  const QImage& image() const { return shown_; }
  /// The value shown (for shapes: the image they are drawn on), and the shapes (empty if none).
  const Value& value() const { return value_; }
  const Value& shapes() const { return shapes_; }

  // Pinning and the port shown.
  void setPinned(bool pinned);
  bool isPinned() const { return pinned_; }
  void setSource(int blockId, const QString& port);
  int sourceBlock() const { return sourceBlock_; }
  QString sourcePort() const { return sourcePort_; }

  // The view selectors (also set by the user in the viewer's tool bar).
  void setImageView(ImageView v);
  ImageView imageView() const { return view_; }
  void setColourMap(ColourMap m);
  ColourMap colourMap() const { return map_; }
  /// The cv::ColormapTypes value of a colour map (-1 for None).
  static int cvColourMap(ColourMap m);

  // For tests and for the window: the parts and what they show.
  Page page() const;
  ImageCanvas* canvas() const { return canvas_; }
  HistogramWidget* histogram() const { return histogram_; }
  PlotWidget* plot() const { return plot_; }
  QTableWidget* table() const { return table_; }
  ColourBar* colourBar() const { return bar_; }
  QLabel* valueLabel() const { return big_; }
  QLabel* infoLabel() const { return info_; }
  /// The samples of `what` over runs (empty when none).
  std::vector<double> series(const QString& what) const;
  /// The colour (RGB) shapes are drawn in, and the line thickness for an image of `size`.
  static QColor overlayColour() { return QColor(0, 255, 0); }
  static int overlayThickness(QSize size);
  /// Rows of a matrix shown at most in the table (each cell holds its exact value as Qt::UserRole).
  static constexpr int kMaxTableRows = 1000;
  static constexpr int kMaxTableColumns = 100;

 signals:
  void pinnedChanged(bool pinned);
  /// The user asked for another viewer (the "new viewer" button).
  void newViewerRequested();

 private:
  bool accepts(const QString& what) const;
  void setTitle(const QString& what, const QString& description);
  void renderImage();  // value_ (+ shapes_) to shown_ in the current view
  void renderImageOrThrow();
  void showScalar(const QString& what, double x, const Value& v);
  void showNumbers(const Value& v);
  void showTable(const inet::Table& t);
  void showText(const QString& text);
  void updateSelectors();
  void hover(int x, int y);
  void setCurrent();  // takes the out-of-date mark away

  QLabel* title_;
  QLabel* stale_;  // the out-of-date banner
  bool outOfDate_ = false;
  QToolButton* pin_;
  QToolButton* more_;
  QComboBox* viewBox_;
  QComboBox* mapBox_;
  QToolButton* fit_;
  QStackedWidget* pages_;
  QLabel* message_;
  QWidget* imagePage_;
  ImageCanvas* canvas_;
  ColourBar* bar_;
  HistogramWidget* histogram_;
  QWidget* scalarPage_;
  QLabel* big_;
  PlotWidget* plot_;
  QWidget* tablePage_;
  PlotWidget* historyPlot_;
  QTableWidget* table_;
  QPlainTextEdit* text_;
  QLabel* info_;

  QString what_;
  Value value_;   // the value shown (for shapes: the base image)
  Value image_;   // value_ as an image (viewkind::Image's cv::Mat), when it is shown as one
  Value shapes_;  // the shapes drawn on image_
  QImage shown_;
  QString overlayNote_;
  ImageView view_ = ImageView::Image;
  ColourMap map_ = ColourMap::None;
  std::map<QString, std::vector<double>> series_;
  std::map<QString, Value> lastSample_;  // the value last sampled, per title
  bool pinned_ = false;
  int sourceBlock_ = 0;
  QString sourcePort_;
};

/// An 8-bit RGB rendering of an image of any depth and channel count (float and 16-bit
/// images are scaled from their minimum to their maximum).
QImage toQImage(const Value& image);
/// The same for a cv::Mat (1, 3 or 4 channels; other counts show their first channel).
QImage toQImage(const cv::Mat& image);
/// A 1-channel image of any depth as 8 bits: 8-bit as is, others scaled from their smallest to
/// their largest finite value to 0..255 (NaN and infinities become 0). `low`, `high` receive
/// that range (0..255 for 8-bit).
cv::Mat toEightBit(const cv::Mat& oneChannel, double* low = nullptr, double* high = nullptr);
/// Draws a value that has a viewkind::Shapes view on an 8-bit RGB image with `colour` (RGB) and
/// `thickness`. Returns the number of shapes drawn, or -1 when `shapes` has no such view.
int drawShapes(cv::Mat& rgb, const Value& shapes, const cv::Scalar& colour, int thickness);
/// The bounding box of a shapes value's points (empty when it has none).
cv::Rect2f shapesBounds(const Value& shapes);
/// True for the values showOverlay() draws: those whose type's first 2D view is viewkind::Shapes
/// (points2d, keypoints, contours, rects, rotatedrects, circles, segments, a plug-in's own).
bool isShapes(const Value& v);
/// True for the values shown as a number with a plot over runs (viewkind::Scalar: int, double, bool).
bool isScalar(const Value& v);
/// The view kinds the 2D viewer shows, in the order it tries them within a type's preference.
const std::vector<std::string_view>& viewerKinds();
/// The image that the outputs of `blockId` were found in: the latest value of the nearest
/// 2-dimensional image output upstream, searching the block's inputs first, then their blocks'
/// inputs, breadth first, in input order (feedback links are not followed). `where` receives
/// "block.port" of that output. Empty when there is none (or the net has not run yet).
Value nearestImageUpstream(const Net& net, int blockId, QString* where = nullptr);
/// The output nearestImageUpstream() finds: {block id, port}, or {0, ""} when there is none.
std::pair<int, std::string> nearestImageOutput(const Net& net, int blockId);

}  // namespace inet::designer
