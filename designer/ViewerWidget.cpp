#include "ViewerWidget.h"

#include "logicnet/Types.h"

#include <QEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QScrollArea>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace inet::designer {

QImage toQImage(const Value& v) {
  if (!v.is<cv::Mat>()) return {};
  const cv::Mat& m = v.get<cv::Mat>();
  if (m.empty() || m.dims != 2) return {};
  cv::Mat eight;
  if (m.depth() == CV_8U) {
    eight = m;
  } else {
    double lo = 0, hi = 0;
    cv::minMaxLoc(m.reshape(1), &lo, &hi);
    m.convertTo(eight, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0);
  }
  cv::Mat rgb;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(eight, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(eight, rgb, cv::COLOR_BGRA2RGB); break;
    default: {
      std::vector<cv::Mat> ch;
      cv::split(eight, ch);
      cv::cvtColor(ch[0], rgb, cv::COLOR_GRAY2RGB);
    }
  }
  QImage img(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888);
  return img.copy();  // owns its pixels
}

ViewerWidget::ViewerWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  title_ = new QLabel(tr("Click an output port (or select a block) to see its value."));
  picture_ = new QLabel;
  picture_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  picture_->setMouseTracking(true);
  picture_->installEventFilter(this);
  scroll_ = new QScrollArea;
  scroll_->setWidget(picture_);
  scroll_->setWidgetResizable(false);
  scroll_->viewport()->installEventFilter(this);
  info_ = new QLabel;
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  lay->addWidget(title_);
  lay->addWidget(scroll_, 1);
  lay->addWidget(info_);
}

QString ViewerWidget::title() const { return title_->text(); }

void ViewerWidget::clear() {
  value_ = Value();
  shown_ = QImage();
  picture_->clear();
  picture_->resize(0, 0);
  info_->clear();
}

void ViewerWidget::show(const QString& what, const Value& v) {
  value_ = v;
  title_->setText(what + "  —  " + QString::fromStdString(v.describe()));
  shown_ = std::string(v.type()) == type::Image ? toQImage(v) : QImage();
  if (v.is<cv::Mat>() && std::string(v.type()) != type::Image) {
    // A numeric matrix: its values, as far as they fit.
    const cv::Mat& m = v.get<cv::Mat>();
    cv::Mat d;
    m.reshape(1, m.rows).convertTo(d, CV_64F);
    QString text;
    for (int r = 0; r < std::min(d.rows, 40); ++r) {
      for (int c = 0; c < std::min(d.cols, 12); ++c) text += QString::number(d.at<double>(r, c), 'g', 6).rightJustified(13);
      if (d.cols > 12) text += "  ...";
      text += "\n";
    }
    if (d.rows > 40) text += QString("... %1 more rows\n").arg(d.rows - 40);
    picture_->setPixmap(QPixmap());
    picture_->setFont(QFont("monospace"));
    picture_->setText(text);
    picture_->adjustSize();
    info_->clear();
    return;
  }
  if (shown_.isNull()) {
    picture_->setPixmap(QPixmap());
    picture_->setText(QString::fromStdString(v.describe()));
    picture_->adjustSize();
    info_->clear();
    return;
  }
  if (!fitted_) {  // the first image fits the viewer; later ones keep the user's zoom
    QSize area = scroll_->viewport()->size();
    zoom_ = std::min({1.0, area.width() / static_cast<double>(shown_.width()), area.height() / static_cast<double>(shown_.height())});
    if (zoom_ <= 0) zoom_ = 1;
    fitted_ = true;
  }
  rescale();
}

void ViewerWidget::rescale() {
  if (shown_.isNull()) return;
  QSize s = shown_.size() * zoom_;
  picture_->setPixmap(QPixmap::fromImage(shown_.scaled(s, Qt::KeepAspectRatio, zoom_ >= 2 ? Qt::FastTransformation : Qt::SmoothTransformation)));
  picture_->resize(s);
  info_->setText(QString("zoom %1%").arg(static_cast<int>(zoom_ * 100)));
}

bool ViewerWidget::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::Wheel && (static_cast<QWheelEvent*>(e)->modifiers() & Qt::ControlModifier)) {
    zoom_ = std::clamp(zoom_ * (static_cast<QWheelEvent*>(e)->angleDelta().y() > 0 ? 1.25 : 0.8), 0.05, 32.0);
    rescale();
    return true;
  }
  if (o == picture_ && e->type() == QEvent::MouseMove && value_.is<cv::Mat>()) {
    const cv::Mat& m = value_.get<cv::Mat>();
    QPoint p = static_cast<QMouseEvent*>(e)->position().toPoint();
    int x = static_cast<int>(p.x() / zoom_), y = static_cast<int>(p.y() / zoom_);
    if (x >= 0 && y >= 0 && x < m.cols && y < m.rows) {
      QString val;
      cv::Mat px = m(cv::Rect(x, y, 1, 1));
      cv::Mat d;
      px.convertTo(d, CV_64F);
      for (int c = 0; c < m.channels(); ++c) val += (c ? ", " : "") + QString::number(d.ptr<double>(0)[c], 'g', 6);
      info_->setText(QString("x %1  y %2  value (%3)   zoom %4%").arg(x).arg(y).arg(val).arg(static_cast<int>(zoom_ * 100)));
    }
  }
  return QWidget::eventFilter(o, e);
}

}  // namespace inet::designer
