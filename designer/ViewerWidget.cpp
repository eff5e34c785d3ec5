#include "ViewerWidget.h"

#include <QComboBox>
#include <QGraphicsOpacityEffect>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPlainTextEdit>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <set>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "HistogramWidget.h"
#include "PlotWidget.h"
#include "logicnet/Block.h"
#include "logicnet/Net.h"
#include "logicnet/Payloads.h"
#include "logicnet/RemoteClient.h"
#include "logicnet/Types.h"

namespace inet::designer {

namespace {

/// The finite values of a 1-channel image (all of them unless it is floating point).
cv::Mat finiteMask(const cv::Mat& one) {
  if (one.depth() != CV_32F && one.depth() != CV_64F) return {};
  cv::Mat mask = one == one;  // false for NaN
  cv::Mat bounded = cv::abs(one) <= (one.depth() == CV_32F ? std::numeric_limits<float>::max() : std::numeric_limits<double>::max());
  return mask & bounded;
}

/// An 8-bit RGB picture: a QImage and a cv::Mat header on its pixels, so that OpenCV writes the
/// picture straight into the image the viewer paints (no second buffer, no copy).
struct RgbPicture {
  QImage image;
  cv::Mat mat;
  RgbPicture(int width, int height) : image(width, height, QImage::Format_RGB888) {
    mat = cv::Mat(height, width, CV_8UC3, image.bits(), static_cast<std::size_t>(image.bytesPerLine()));
  }
  /// The QImage, with what was written into `mat` (should an OpenCV call have reallocated it).
  QImage done() {
    if (mat.data != image.constBits()) {
      cv::Mat target(image.height(), image.width(), CV_8UC3, image.bits(), static_cast<std::size_t>(image.bytesPerLine()));
      mat.copyTo(target);
    }
    return image;
  }
};

/// Writes any image into `rgb` (same size, CV_8UC3) as 8-bit RGB; OpenCV's channel order
/// BGR/BGRA becomes RGB.
void toRgb(const cv::Mat& m, cv::Mat& rgb) {
  cv::Mat eight;
  if (m.depth() == CV_8U) {
    eight = m;
  } else if (m.channels() == 1) {
    eight = toEightBit(m);
  } else {
    // All channels scaled by one common range, so that colours keep their balance.
    cv::Mat flat = m.reshape(1);
    cv::Mat mask = finiteMask(flat);
    double lo = 0, hi = 0;
    cv::minMaxLoc(flat, &lo, &hi, nullptr, nullptr, mask);
    cv::Mat clean = m;
    if (!mask.empty()) {
      clean = m.clone();
      cv::Mat cleanFlat = clean.reshape(1);
      cleanFlat.setTo(lo, ~mask);
    }
    double scale = hi > lo ? 255.0 * (1.0 / (hi - lo)) : 1.0;
    clean.convertTo(eight, CV_8U, scale, hi > lo ? -lo * scale : -lo);
  }
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(eight, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(eight, rgb, cv::COLOR_BGRA2RGB); break;
    default: {
      cv::Mat first;
      cv::extractChannel(eight, first, 0);
      cv::cvtColor(first, rgb, cv::COLOR_GRAY2RGB);
    }
  }
}

QImage rgbToQImage(const cv::Mat& rgb) {
  RgbPicture p(rgb.cols, rgb.rows);
  rgb.copyTo(p.mat);
  return p.done();
}

cv::Point px(const cv::Point2f& p) { return {cvRound(p.x), cvRound(p.y)}; }

// The value as the image the viewer shows (its viewkind::Image payload), or empty.
Value asImage(const Value& v) {
  Value img = viewAs(v, viewkind::Image);
  return img.is<cv::Mat>() ? img : Value();
}

// The first 2D view of a value's type, or "" (then it is shown as its description).
std::string firstViewerKind(const Value& v) {
  for (const std::string& k : viewKinds(v))
    for (std::string_view w : viewerKinds())
      if (k == w) return k;
  return {};
}

QString num(double v) { return QString::number(v, 'g', 8); }

/// A table cell: the number with 10 significant digits, the exact value as its Qt::UserRole.
QTableWidgetItem* cell(double v) {
  auto* item = new QTableWidgetItem(QString::number(v, 'g', 10));
  item->setData(Qt::UserRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

// ---- conversions and drawing ----

const std::vector<std::string_view>& viewerKinds() {
  static const std::vector<std::string_view> kinds = {viewkind::Image, viewkind::Shapes,    viewkind::Scalar, viewkind::Table,
                                                      viewkind::Plot,  viewkind::Histogram, viewkind::Text};
  return kinds;
}

bool isScalar(const Value& v) { return firstViewerKind(v) == viewkind::Scalar; }

bool isShapes(const Value& v) { return firstViewerKind(v) == viewkind::Shapes; }

std::pair<int, std::string> nearestImageOutput(const Net& net, int blockId) {
  std::deque<int> queue{blockId};
  std::set<int> seen{blockId};
  while (!queue.empty()) {
    const Block* b = net.block(queue.front());
    queue.pop_front();
    if (!b) continue;
    std::vector<int> next;
    for (const PortSpec& in : b->inputs()) {
      const Link* l = net.linkInto(b->id(), in.name);
      if (!l || l->feedback) continue;
      const Block* from = net.block(l->fromBlock);
      if (!from || from->outputIndex(l->fromPort) < 0) continue;
      const Value img = asImage(from->output(l->fromPort));
      if (!img.empty() && !img.get<cv::Mat>().empty() && img.get<cv::Mat>().dims == 2) return {from->id(), l->fromPort};
      if (seen.insert(l->fromBlock).second) next.push_back(l->fromBlock);
    }
    queue.insert(queue.end(), next.begin(), next.end());
  }
  return {0, {}};
}

Value nearestImageUpstream(const Net& net, int blockId, QString* where) {
  auto [id, port] = nearestImageOutput(net, blockId);
  const Block* from = id ? net.block(id) : nullptr;
  if (!from) return {};
  if (where) *where = QString::fromStdString(from->name() + "." + port);
  return from->output(port);
}

cv::Mat toEightBit(const cv::Mat& one, double* low, double* high) {
  if (one.depth() == CV_8U) {
    if (low) *low = 0;
    if (high) *high = 255;
    return one;
  }
  cv::Mat mask = finiteMask(one);
  double lo = 0, hi = 0;
  cv::minMaxLoc(one, &lo, &hi, nullptr, nullptr, mask);
  if (low) *low = lo;
  if (high) *high = hi;
  // The same scale and shift as cv::normalize(..., 0, 255, NORM_MINMAX, CV_8U).
  double scale = hi - lo > DBL_EPSILON ? 255.0 * (1.0 / (hi - lo)) : 0.0;
  cv::Mat eight;
  one.convertTo(eight, CV_8U, scale, 0.0 - lo * scale);
  if (!mask.empty()) eight.setTo(0, ~mask);
  return eight;
}

QImage toQImage(const cv::Mat& m) {
  if (m.empty() || m.dims != 2) return {};
  RgbPicture p(m.cols, m.rows);
  toRgb(m, p.mat);
  return p.done();
}

QImage toQImage(const Value& v) {
  const Value img = asImage(v);
  if (img.empty()) return {};
  return toQImage(img.get<cv::Mat>());
}

int drawShapes(cv::Mat& rgb, const Value& s, const cv::Scalar& colour, int thickness) {
  const Value shown = viewAs(s, viewkind::Shapes);
  if (!shown.is<Overlay>()) return -1;
  const Overlay& o = shown.get<Overlay>();
  const int t = std::max(1, thickness);
  for (const auto& p : o.markers) cv::drawMarker(rgb, px(p), colour, cv::MARKER_CROSS, 3 + 4 * t, t);
  for (const auto& c : o.circles) cv::circle(rgb, cv::Point(cvRound(c[0]), cvRound(c[1])), std::max(0, cvRound(c[2])), colour, t);
  for (const auto& g : o.lines) cv::line(rgb, cv::Point(cvRound(g[0]), cvRound(g[1])), cv::Point(cvRound(g[2]), cvRound(g[3])), colour, t);
  for (const auto& r : o.rects) cv::rectangle(rgb, r, colour, t);
  if (!o.polygons.empty()) cv::drawContours(rgb, o.polygons, -1, colour, t);
  return static_cast<int>(o.count);
}

cv::Rect2f shapesBounds(const Value& s) {
  const Value shown = viewAs(s, viewkind::Shapes);
  if (!shown.is<Overlay>()) return {};
  const Overlay& o = shown.get<Overlay>();
  std::vector<cv::Point2f> pts = o.markers;
  auto add = [&](float x, float y) { pts.emplace_back(x, y); };
  for (const auto& c : o.circles) {
    add(c[0] - c[2], c[1] - c[2]);
    add(c[0] + c[2], c[1] + c[2]);
  }
  for (const auto& g : o.lines) {
    add(g[0], g[1]);
    add(g[2], g[3]);
  }
  for (const auto& r : o.rects) {
    add(static_cast<float>(r.x), static_cast<float>(r.y));
    add(static_cast<float>(r.x + r.width), static_cast<float>(r.y + r.height));
  }
  for (const auto& c : o.polygons)
    for (const auto& p : c) add(static_cast<float>(p.x), static_cast<float>(p.y));
  if (pts.empty()) return {};
  float x0 = pts[0].x, y0 = pts[0].y, x1 = x0, y1 = y0;
  for (const auto& p : pts) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

// ---- ImageCanvas ----

ImageCanvas::ImageCanvas(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setMinimumSize(80, 60);
}

void ImageCanvas::setImage(const QImage& image) {
  bool same = !image_.isNull() && image.size() == image_.size();
  image_ = image;
  if (!same) fit();
  update();
}

void ImageCanvas::fit() {
  fitted_ = true;
  if (image_.isNull() || width() <= 0 || height() <= 0) return;
  zoom_ = std::min({1.0, width() / static_cast<double>(image_.width()), height() / static_cast<double>(image_.height())});
  if (zoom_ <= 0) zoom_ = 1;
  offset_ = QPointF((width() - image_.width() * zoom_) / 2.0, (height() - image_.height() * zoom_) / 2.0);
  update();
  emit zoomChanged(zoom_);
}

void ImageCanvas::zoomBy(double factor, QPointF at) {
  double z = std::clamp(zoom_ * factor, 0.02, 64.0);
  QPointF img = toImage(at);
  zoom_ = z;
  offset_ = at - img * zoom_;
  fitted_ = false;
  update();
  emit zoomChanged(zoom_);
}

void ImageCanvas::setZoom(double zoom) { zoomBy(zoom / zoom_, QPointF(width() / 2.0, height() / 2.0)); }

void ImageCanvas::panBy(QPointF d) {
  offset_ += d;
  fitted_ = false;
  update();
}

QPointF ImageCanvas::toImage(QPointF p) const { return (p - offset_) / zoom_; }
QPointF ImageCanvas::toWidget(QPointF q) const { return q * zoom_ + offset_; }

bool ImageCanvas::event(QEvent* e) {
  // The window's single-key shortcuts (F frames the net) must not take the viewer's keys while
  // it has the keyboard focus.
  if (e->type() == QEvent::ShortcutOverride) {
    auto* k = static_cast<QKeyEvent*>(e);
    static const int keys[] = {Qt::Key_F, Qt::Key_Plus, Qt::Key_Equal, Qt::Key_Minus, Qt::Key_1,
                               Qt::Key_Left, Qt::Key_Right, Qt::Key_Up, Qt::Key_Down};
    if (!(k->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) && std::find(std::begin(keys), std::end(keys), k->key()) != std::end(keys)) {
      e->accept();
      return true;
    }
  }
  return QWidget::event(e);
}

void ImageCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(48, 48, 52));
  if (image_.isNull()) return;
  p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 2);
  QRectF target(offset_, QSizeF(image_.width() * zoom_, image_.height() * zoom_));
  // Only the visible part of the image is scaled.
  QRectF visible = target.intersected(QRectF(rect()));
  if (visible.isEmpty()) return;
  QRectF source(toImage(visible.topLeft()), toImage(visible.bottomRight()));
  p.drawImage(visible, image_, source);
}

void ImageCanvas::wheelEvent(QWheelEvent* e) {
  if (e->modifiers() & Qt::ControlModifier) {
    zoomBy(e->angleDelta().y() > 0 ? 1.25 : 0.8, e->position());
  } else if (e->modifiers() & Qt::ShiftModifier) {
    panBy(QPointF(e->angleDelta().y() / 4.0, 0));
  } else {
    panBy(QPointF(e->angleDelta().x() / 4.0, e->angleDelta().y() / 4.0));
  }
  e->accept();
}

void ImageCanvas::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
    dragging_ = true;
    last_ = e->position();
    setCursor(Qt::ClosedHandCursor);
  }
}

void ImageCanvas::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_) {
    panBy(e->position() - last_);
    last_ = e->position();
  }
  QPointF q = toImage(e->position());
  int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
  if (!image_.isNull() && x >= 0 && y >= 0 && x < image_.width() && y < image_.height()) emit hovered(x, y);
}

void ImageCanvas::mouseReleaseEvent(QMouseEvent*) {
  if (dragging_) {
    dragging_ = false;
    unsetCursor();
  }
}

void ImageCanvas::keyPressEvent(QKeyEvent* e) {
  const QPointF centre(width() / 2.0, height() / 2.0);
  switch (e->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomBy(1.25, centre); break;
    case Qt::Key_Minus: zoomBy(0.8, centre); break;
    case Qt::Key_F: fit(); break;
    case Qt::Key_1: setZoom(1.0); break;
    case Qt::Key_Left: panBy(QPointF(40, 0)); break;
    case Qt::Key_Right: panBy(QPointF(-40, 0)); break;
    case Qt::Key_Up: panBy(QPointF(0, 40)); break;
    case Qt::Key_Down: panBy(QPointF(0, -40)); break;
    default: QWidget::keyPressEvent(e); return;
  }
  e->accept();
}

void ImageCanvas::resizeEvent(QResizeEvent*) {
  if (fitted_) fit();
}

void ImageCanvas::leaveEvent(QEvent*) { emit left(); }

// ---- ColourBar ----

ColourBar::ColourBar(QWidget* parent) : QWidget(parent) { setMinimumWidth(60); }

void ColourBar::setRange(int map, double low, double high) {
  low_ = low;
  high_ = high;
  cv::Mat ramp(256, 1, CV_8U);
  for (int i = 0; i < 256; ++i) ramp.at<uchar>(i) = static_cast<uchar>(255 - i);  // high at the top
  cv::Mat colours, rgb;
  cv::applyColorMap(ramp, colours, map);
  cv::cvtColor(colours, rgb, cv::COLOR_BGR2RGB);
  bar_ = rgbToQImage(rgb);
  const QFontMetrics fm(font());
  int text = std::max({fm.horizontalAdvance(num(low)), fm.horizontalAdvance(num(high)), fm.horizontalAdvance(num((low + high) / 2))});
  setFixedWidth(std::max(60, 28 + text + 4));
  update();
}

void ColourBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QFontMetrics fm(font());
  QRectF bar(4, fm.height() + 4, 16, std::max(10, height() - 2 * fm.height() - 8));
  p.drawImage(bar, bar_);
  p.setPen(palette().color(QPalette::Text));
  p.drawRect(bar);
  p.drawText(QRectF(4, 0, width(), fm.height() + 2), Qt::AlignLeft | Qt::AlignVCenter, num(high_));
  p.drawText(QRectF(4, bar.bottom() + 2, width(), fm.height() + 2), Qt::AlignLeft | Qt::AlignVCenter, num(low_));
  p.drawText(QRectF(bar.right() + 4, bar.top(), width() - bar.right() - 4, bar.height()), Qt::AlignLeft | Qt::AlignVCenter,
             num((low_ + high_) / 2));
}

// ---- ViewerWidget ----

ViewerWidget::ViewerWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  lay->setSpacing(2);
  title_ = new QLabel(tr("Click an output port (or select a block) to see its value."));
  title_->setWordWrap(true);
  title_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  stale_ = new QLabel;
  stale_->setObjectName("viewer-out-of-date");
  stale_->setWordWrap(true);
  stale_->setStyleSheet("QLabel { background: #6b5518; color: #fff2c6; padding: 3px 6px; }");
  stale_->hide();

  auto* tools = new QHBoxLayout;
  viewBox_ = new QComboBox;
  viewBox_->addItems({tr("image"), tr("channel 0"), tr("channel 1"), tr("channel 2"), tr("channel 3"), tr("histogram")});
  viewBox_->setToolTip(tr("Show the image, one of its channels (OpenCV order: 0 blue, 1 green, 2 red, 3 alpha) or the histograms of its channels"));
  mapBox_ = new QComboBox;
  mapBox_->addItems({tr("gray"), tr("JET"), tr("TURBO"), tr("VIRIDIS")});
  mapBox_->setToolTip(tr("Colour map of a 1-channel image (or a channel), scaled from its smallest to its largest value (8-bit: 0..255)"));
  fit_ = new QToolButton;
  fit_->setText(tr("fit"));
  fit_->setToolTip(tr("Fit the image into the viewer (F); Ctrl + wheel zooms, dragging pans, 1 shows 100 %"));
  pin_ = new QToolButton;
  pin_->setText(tr("pin"));
  pin_->setCheckable(true);
  pin_->setToolTip(tr("Keep this viewer on its port: clicks on other ports go to another viewer"));
  more_ = new QToolButton;
  more_->setText(tr("+"));
  more_->setToolTip(tr("Open another viewer"));
  tools->addWidget(viewBox_);
  tools->addWidget(mapBox_);
  tools->addWidget(fit_);
  tools->addStretch(1);
  tools->addWidget(pin_);
  tools->addWidget(more_);

  pages_ = new QStackedWidget;
  message_ = new QLabel;
  message_->setAlignment(Qt::AlignCenter);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pages_->addWidget(message_);

  imagePage_ = new QWidget;
  auto* il = new QHBoxLayout(imagePage_);
  il->setContentsMargins(0, 0, 0, 0);
  canvas_ = new ImageCanvas;
  bar_ = new ColourBar;
  bar_->hide();
  il->addWidget(canvas_, 1);
  il->addWidget(bar_);
  pages_->addWidget(imagePage_);

  histogram_ = new HistogramWidget;
  pages_->addWidget(histogram_);

  scalarPage_ = new QWidget;
  auto* sl = new QVBoxLayout(scalarPage_);
  sl->setContentsMargins(0, 0, 0, 0);
  big_ = new QLabel;
  QFont f = big_->font();
  f.setPointSizeF(f.pointSizeF() * 2.4);
  f.setBold(true);
  big_->setFont(f);
  big_->setAlignment(Qt::AlignCenter);
  big_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  plot_ = new PlotWidget;
  sl->addWidget(big_);
  sl->addWidget(plot_, 1);
  pages_->addWidget(scalarPage_);

  tablePage_ = new QWidget;
  auto* tl = new QVBoxLayout(tablePage_);
  tl->setContentsMargins(0, 0, 0, 0);
  historyPlot_ = new PlotWidget;
  historyPlot_->setLabels(tr("iteration"), tr("criterion"));
  table_ = new QTableWidget;
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(false);
  {
    const QFontMetrics fm(table_->font());
    table_->horizontalHeader()->setDefaultSectionSize(fm.horizontalAdvance("-0.0001234567891") + 14);
    table_->verticalHeader()->setDefaultSectionSize(fm.height() + 6);
  }
  tl->addWidget(historyPlot_, 1);
  tl->addWidget(table_, 1);
  pages_->addWidget(tablePage_);

  text_ = new QPlainTextEdit;
  text_->setReadOnly(true);
  pages_->addWidget(text_);

  info_ = new QLabel;
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  lay->addWidget(title_);
  lay->addLayout(tools);
  lay->addWidget(stale_);
  lay->addWidget(pages_, 1);
  lay->addWidget(info_);

  connect(viewBox_, &QComboBox::activated, this, [this](int i) { setImageView(static_cast<ImageView>(i)); });
  connect(mapBox_, &QComboBox::activated, this, [this](int i) { setColourMap(static_cast<ColourMap>(i)); });
  connect(fit_, &QToolButton::clicked, canvas_, &ImageCanvas::fit);
  connect(pin_, &QToolButton::toggled, this, [this](bool on) {
    if (on == pinned_) return;
    pinned_ = on;
    emit pinnedChanged(on);
  });
  connect(more_, &QToolButton::clicked, this, &ViewerWidget::newViewerRequested);
  connect(canvas_, &ImageCanvas::hovered, this, &ViewerWidget::hover);
  connect(canvas_, &ImageCanvas::zoomChanged, this, [this](double z) {
    if (pages_->currentWidget() == imagePage_) info_->setText(QString("zoom %1%").arg(qRound(z * 100)) + overlayNote_);
  });
  updateSelectors();
}

QString ViewerWidget::title() const { return title_->text(); }

void ViewerWidget::setTitle(const QString& what, const QString& description) {
  what_ = what;
  title_->setText(what + "  —  " + description);
}

bool ViewerWidget::accepts(const QString& what) const { return !pinned_ || what_.isEmpty() || what == what_; }

void ViewerWidget::setPinned(bool pinned) { pin_->setChecked(pinned); }

void ViewerWidget::setSource(int blockId, const QString& port) {
  sourceBlock_ = blockId;
  sourcePort_ = port;
}

ViewerWidget::Page ViewerWidget::page() const {
  QWidget* w = pages_->currentWidget();
  if (w == imagePage_) return Page::Image;
  if (w == histogram_) return Page::Histogram;
  if (w == scalarPage_) return Page::Scalar;
  if (w == tablePage_) return Page::Table;
  if (w == text_) return Page::Text;
  return Page::Message;
}

int ViewerWidget::cvColourMap(ColourMap m) {
  switch (m) {
    case ColourMap::Jet: return cv::COLORMAP_JET;
    case ColourMap::Turbo: return cv::COLORMAP_TURBO;
    case ColourMap::Viridis: return cv::COLORMAP_VIRIDIS;
    case ColourMap::None: break;
  }
  return -1;
}

int ViewerWidget::overlayThickness(QSize size) { return std::max(1, qRound(std::max(size.width(), size.height()) / 1000.0)); }

std::vector<double> ViewerWidget::series(const QString& what) const {
  auto it = series_.find(what);
  return it == series_.end() ? std::vector<double>{} : it->second;
}

void ViewerWidget::addRunSample(const QString& what, double value) {
  series_[what].push_back(value);
  if (what == what_ && page() == Page::Scalar) plot_->setSeries(series_[what]);
}

void ViewerWidget::clearSeries() {
  series_.clear();
  lastSample_.clear();
  plot_->setSeries({});
}

void ViewerWidget::setOutOfDate(const QString& why) {
  stale_->setText(why);
  stale_->show();
  if (!outOfDate_) {
    auto* grey = new QGraphicsOpacityEffect(pages_);  // the value greyed, whatever its page
    grey->setOpacity(0.35);
    pages_->setGraphicsEffect(grey);
  }
  outOfDate_ = true;
  if (what_.isEmpty() || pages_->currentWidget() == message_) {
    message_->setText(why);
    pages_->setCurrentWidget(message_);
  }
}

QString ViewerWidget::outOfDateText() const { return outOfDate_ ? stale_->text() : QString(); }

void ViewerWidget::setCurrent() {
  if (!outOfDate_) return;
  outOfDate_ = false;
  stale_->hide();
  stale_->clear();
  pages_->setGraphicsEffect(nullptr);  // deletes the effect
}

void ViewerWidget::clear() {
  setCurrent();
  value_ = Value();
  image_ = Value();
  shapes_ = Value();
  shown_ = QImage();
  what_.clear();
  overlayNote_.clear();
  canvas_->setImage(QImage());
  histogram_->clear();
  table_->clear();
  table_->setRowCount(0);
  table_->setColumnCount(0);
  message_->clear();
  info_->clear();
  pages_->setCurrentWidget(message_);
  updateSelectors();
}

void ViewerWidget::updateSelectors() {
  const bool image = !image_.empty();
  const int channels = image ? image_.get<cv::Mat>().channels() : 0;
  auto* model = qobject_cast<QStandardItemModel*>(viewBox_->model());
  for (int c = 0; c < 4; ++c) model->item(1 + c)->setEnabled(channels > 1 && c < channels);
  model->item(static_cast<int>(ImageView::Histogram))->setEnabled(image);
  viewBox_->setEnabled(image);
  viewBox_->setCurrentIndex(static_cast<int>(view_));
  const bool oneChannel = channels == 1 || (channels > 1 && view_ >= ImageView::Channel0 && view_ <= ImageView::Channel3);
  mapBox_->setEnabled(image && oneChannel);
  mapBox_->setCurrentIndex(static_cast<int>(map_));
  fit_->setEnabled(!shown_.isNull());
  // The image tools only where there is an image.
  const bool picture = page() == Page::Image || page() == Page::Histogram;
  viewBox_->setVisible(picture);
  mapBox_->setVisible(picture);
  fit_->setVisible(picture);
}

void ViewerWidget::setImageView(ImageView v) {
  view_ = v;
  if (!image_.empty()) renderImage();
  updateSelectors();
}

void ViewerWidget::setColourMap(ColourMap m) {
  map_ = m;
  if (!image_.empty()) renderImage();
  updateSelectors();
}

void ViewerWidget::renderImage() {
  try {
    renderImageOrThrow();
  } catch (const cv::Exception& e) {
    // Never expected; the viewer says so instead of taking the Designer down.
    shown_ = QImage();
    message_->setText(tr("This value cannot be shown: %1").arg(QString::fromStdString(e.what())));
    pages_->setCurrentWidget(message_);
  }
}

void ViewerWidget::renderImageOrThrow() {
  const bool haveImage = !image_.empty() && !image_.get<cv::Mat>().empty();
  bar_->hide();
  std::optional<RgbPicture> picture;
  if (haveImage) {
    const cv::Mat& m = image_.get<cv::Mat>();
    picture.emplace(m.cols, m.rows);
    cv::Mat src = m;
    const int k = static_cast<int>(view_) - static_cast<int>(ImageView::Channel0);
    if (k >= 0 && k < 4 && k < m.channels() && m.channels() > 1) cv::extractChannel(m, src, k);
    if (src.channels() == 1 && map_ != ColourMap::None) {
      double lo = 0, hi = 0;
      cv::Mat eight = toEightBit(src, &lo, &hi), colours;
      cv::applyColorMap(eight, colours, cvColourMap(map_));
      cv::cvtColor(colours, picture->mat, cv::COLOR_BGR2RGB);
      bar_->setRange(cvColourMap(map_), lo, hi);
      bar_->show();
    } else {
      toRgb(src, picture->mat);  // its own pixels: the overlay never draws into the value's
    }
  } else {
    // Shapes without an image: a black canvas that holds them.
    cv::Rect2f b = shapesBounds(shapes_);
    int w = std::clamp(static_cast<int>(std::ceil(b.x + b.width)) + 10, 64, 8192);
    int h = std::clamp(static_cast<int>(std::ceil(b.y + b.height)) + 10, 64, 8192);
    picture.emplace(w, h);
    picture->mat.setTo(cv::Scalar::all(0));
  }
  overlayNote_.clear();
  if (!shapes_.empty()) {
    QColor c = overlayColour();
    cv::Mat& rgb = picture->mat;
    int n = drawShapes(rgb, shapes_, cv::Scalar(c.red(), c.green(), c.blue()), overlayThickness(QSize(rgb.cols, rgb.rows)));
    overlayNote_ = tr("   %1 %2 drawn%3").arg(n).arg(QString::fromStdString(remote::engineType(shapes_))).arg(haveImage ? QString() : tr(" (no image)"));
  }
  shown_ = picture->done();
  canvas_->setImage(shown_);
  if (view_ == ImageView::Histogram && haveImage) {
    histogram_->setImage(image_.get<cv::Mat>());
    pages_->setCurrentWidget(histogram_);
    const cv::Mat& m = image_.get<cv::Mat>();
    info_->setText(tr("%1 channel(s), %2 bins over %3 .. %4").arg(m.channels()).arg(HistogramWidget::kBins).arg(num(histogram_->low(0)), num(histogram_->high(0))));
  } else {
    pages_->setCurrentWidget(imagePage_);
    info_->setText(QString("zoom %1%").arg(qRound(canvas_->zoom() * 100)) + overlayNote_);
  }
}

void ViewerWidget::hover(int x, int y) {
  QString val;
  if (!image_.empty() && !image_.get<cv::Mat>().empty()) {
    const cv::Mat& m = image_.get<cv::Mat>();
    if (x >= m.cols || y >= m.rows) return;
    cv::Mat d;
    m(cv::Rect(x, y, 1, 1)).convertTo(d, CV_64F);
    for (int c = 0; c < m.channels(); ++c) val += (c ? ", " : "") + QString::number(d.ptr<double>(0)[c], 'g', 6);
    val = QString("  value (%1)").arg(val);
  }
  info_->setText(QString("x %1  y %2%3   zoom %4%").arg(x).arg(y).arg(val).arg(qRound(canvas_->zoom() * 100)) + overlayNote_);
}

bool ViewerWidget::show(const QString& what, const Value& v) {
  if (!accepts(what)) return false;
  setCurrent();
  const std::string kind = firstViewerKind(v);
  if (kind == viewkind::Shapes) return showOverlay(what, v, Value());
  // The picture of this very payload is on the screen already (a refresh after a pass in which
  // its block did not run, or a port shown again): a full-HD image costs milliseconds to draw.
  // The viewer holds the payload, so no newer value can have its address.
  if (kind == viewkind::Image && what == what_ && v.identity() == value_.identity() && shapes_.empty() && !shown_.isNull() &&
      pages_->currentWidget() != message_)
    return true;
  value_ = v;
  image_ = Value();
  shapes_ = Value();
  shown_ = QImage();
  const std::string stamp = v.stamp().text();
  setTitle(what, QString::fromStdString(stamp.empty() ? v.describe() : v.describe() + "   " + stamp));
  // The value as its type's first view that this viewer shows (the types say how: Types.h).
  const Value shown = kind.empty() ? Value() : viewAs(v, kind);
  double x = 0;
  if (v.empty()) {
    message_->setText(tr("No value yet: run the net (F5)."));
    pages_->setCurrentWidget(message_);
    info_->clear();
  } else if (kind == viewkind::Image && shown.is<cv::Mat>()) {
    const cv::Mat& m = shown.get<cv::Mat>();
    if (m.empty() || m.dims != 2) {
      message_->setText(m.empty() ? tr("An empty image.") : tr("A %1-dimensional array: only 2-dimensional images are shown.").arg(m.dims));
      pages_->setCurrentWidget(message_);
      info_->clear();
      value_ = Value();
    } else {
      image_ = shown;
      renderImage();
    }
  } else if (kind == viewkind::Table && shown.is<Table>()) {
    showTable(shown.get<Table>());
  } else if (kind == viewkind::Scalar && shown.toDouble(x)) {
    showScalar(what, x, v);
  } else if (kind == viewkind::Plot && shown.is<Numbers>()) {
    showNumbers(shown);
  } else if (kind == viewkind::Histogram && shown.is<Histogram>()) {
    const Histogram& h = shown.get<Histogram>();
    histogram_->setBins(h.bins, h.low, h.high);
    pages_->setCurrentWidget(histogram_);
    info_->setText(tr("%1 bins over %2 .. %3").arg(h.bins.size()).arg(num(h.low), num(h.high)));
  } else if (kind == viewkind::Text && shown.is<std::string>()) {
    showText(QString::fromStdString(shown.get<std::string>()));
  } else {
    message_->setText(QString::fromStdString(v.describe()));
    pages_->setCurrentWidget(message_);
    info_->clear();
  }
  updateSelectors();
  return true;
}

bool ViewerWidget::showNote(const QString& what, const QString& note) {
  if (!accepts(what)) return false;
  setCurrent();
  value_ = Value();
  image_ = Value();
  shapes_ = Value();
  shown_ = QImage();
  setTitle(what, tr("waiting"));
  message_->setText(note);
  pages_->setCurrentWidget(message_);
  info_->clear();
  updateSelectors();
  return true;
}

bool ViewerWidget::showOverlay(const QString& what, const Value& shapes, const Value& image) {
  if (!accepts(what)) return false;
  if (!isShapes(shapes)) return false;
  setCurrent();
  if (what == what_ && shapes.identity() == shapes_.identity() && image.identity() == value_.identity() && !shown_.isNull())
    return true;  // drawn already (see show())
  image_ = asImage(image);
  value_ = image_.empty() ? Value() : image;
  shapes_ = shapes;
  QString desc = QString::fromStdString(shapes.describe());
  if (!image_.empty()) desc += tr(" on ") + QString::fromStdString(image.describe());
  setTitle(what, desc);
  renderImage();
  updateSelectors();
  return true;
}

void ViewerWidget::showScalar(const QString& what, double x, const Value& v) {
  std::vector<double>& s = series_[what];
  // One sample per new value: showing the same payload again (a click on the port between two
  // runs) adds none.
  // The value is kept, so that its payload's address cannot be reused by a newer value.
  Value& last = lastSample_[what];
  if (v.identity() != last.identity() || s.empty()) s.push_back(x);
  last = v;
  const std::string t = v.type();
  big_->setText(t == type::Bool ? (x != 0 ? "true" : "false") : QString::fromStdString(v.describe()));
  plot_->setLabels(tr("run"), what);
  plot_->setSeries(s);
  pages_->setCurrentWidget(scalarPage_);
  info_->setText(tr("%1 run(s): min %2, max %3").arg(s.size()).arg(num(plot_->yMin()), num(plot_->yMax())));
  if (s.size() == 1) info_->setText(tr("1 run"));
}

void ViewerWidget::showNumbers(const Value& v) {
  const Numbers& n = v.get<Numbers>();
  big_->setText(tr("%1 numbers").arg(n.size()));
  plot_->setLabels(tr("index"), what_);
  plot_->setSeries(n);
  pages_->setCurrentWidget(scalarPage_);
  info_->setText(n.empty() ? QString() : tr("min %1, max %2").arg(num(plot_->yMin()), num(plot_->yMax())));
}

void ViewerWidget::showTable(const Table& t) {
  table_->clear();
  std::size_t width = t.columns.size();
  for (const auto& r : t.rows) width = std::max(width, r.size());
  const std::size_t allRows = t.totalRows ? t.totalRows : t.rows.size();
  const std::size_t allColumns = t.totalColumns ? t.totalColumns : width;
  const int rows = static_cast<int>(std::min<std::size_t>(t.rows.size(), kMaxTableRows));
  const int cols = static_cast<int>(std::min<std::size_t>(width, kMaxTableColumns));
  table_->setRowCount(rows);
  table_->setColumnCount(cols);
  const int plotColumn = t.plotColumn, firstRow = t.firstRow;
  QStringList heads;
  for (int c = 0; c < cols; ++c) {
    const auto k = static_cast<std::size_t>(c);
    heads << (k < t.columns.size() ? QString::fromStdString(t.columns[k]) : QString::number(c));
  }
  table_->setHorizontalHeaderLabels(heads);
  QStringList vheads;
  for (int r = 0; r < rows; ++r) {
    const auto k = static_cast<std::size_t>(r);
    vheads << (k < t.rowNames.size() ? QString::fromStdString(t.rowNames[k]) : QString::number(firstRow + r));
  }
  table_->setVerticalHeaderLabels(vheads);
  table_->setUpdatesEnabled(false);
  for (int r = 0; r < rows; ++r) {
    const auto& row = t.rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols && static_cast<std::size_t>(c) < row.size(); ++c) table_->setItem(r, c, cell(row[static_cast<std::size_t>(c)]));
  }
  table_->setUpdatesEnabled(true);
  QString note = t.note.empty() ? tr("%1 rows x %2 columns").arg(allRows).arg(allColumns) : QString::fromStdString(t.note);
  if (allRows > static_cast<std::size_t>(rows)) note += tr("; the first %1 rows shown").arg(rows);
  if (allColumns > static_cast<std::size_t>(cols)) note += tr("; the first %1 columns shown").arg(cols);
  const bool plotted = plotColumn >= 0 && plotColumn < cols && !t.rows.empty();
  historyPlot_->setVisible(plotted);
  if (plotted) {
    std::vector<double> series;
    series.reserve(t.rows.size());
    for (const auto& row : t.rows)
      series.push_back(static_cast<std::size_t>(plotColumn) < row.size() ? row[static_cast<std::size_t>(plotColumn)]
                                                                        : std::numeric_limits<double>::quiet_NaN());
    historyPlot_->setSeries(series);
    note += tr("; %1 %2 .. %3 over %4 rows").arg(heads.value(plotColumn), num(historyPlot_->yMin()), num(historyPlot_->yMax())).arg(t.rows.size());
  }
  pages_->setCurrentWidget(tablePage_);
  info_->setText(note);
}

void ViewerWidget::showText(const QString& text) {
  text_->setPlainText(text);
  pages_->setCurrentWidget(text_);
  info_->setText(tr("%1 characters").arg(text.size()));
}

}  // namespace inet::designer
