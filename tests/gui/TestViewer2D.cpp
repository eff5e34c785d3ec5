// The Designer's 2D viewer and the canvas minimap, driven as a user drives them (the view and
// colour-map selectors, mouse drags and wheel events on the image, clicks on the minimap).
// Every picture the viewer shows is compared pixel for pixel with plain OpenCV on the same data
// (cv::cvtColor, cv::extractChannel, cv::calcHist, cv::applyColorMap of cv::normalize, the
// cv:: drawing functions on a copy); plots, tables and the minimap against the values given.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "GuiTestMain.h"
#include "HistogramWidget.h"
#include "Minimap.h"
#include "NetScene.h"
#include "NetView.h"
#include "PlotWidget.h"
#include "ViewerWidget.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Checks.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"
#include "GuiTestSupport.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace inet::designer;
using inet::designer::test::shot;

namespace {
const std::string kData = "/usr/share/doc/opencv-doc/examples/data/";

cv::Mat asMat(const QImage& q) {
  if (q.isNull() || q.format() != QImage::Format_RGB888) return {};
  return cv::Mat(q.height(), q.width(), CV_8UC3, const_cast<uchar*>(q.constBits()), static_cast<size_t>(q.bytesPerLine()));
}

/// Pixels of the viewer's picture that differ from `want` (8-bit RGB); -1 when the sizes differ.
int differing(const QImage& shown, const cv::Mat& want) {
  cv::Mat got = asMat(shown);
  if (got.size() != want.size() || want.type() != CV_8UC3) return -1;
  cv::Mat diff;
  cv::absdiff(got, want, diff);
  return cv::countNonZero(diff.reshape(1, diff.rows * diff.cols).col(0) + diff.reshape(1, diff.rows * diff.cols).col(1) +
                          diff.reshape(1, diff.rows * diff.cols).col(2));
}

cv::Mat rgbOf(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, bgr.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  return rgb;
}

Value image(const cv::Mat& m) { return Value::make<cv::Mat>(type::Image, m); }

/// The gray level of every pixel of an RGB picture whose three channels agree, or an empty Mat.
cv::Mat grayOf(const QImage& q) {
  cv::Mat rgb = asMat(q);
  if (rgb.empty()) return {};
  std::vector<cv::Mat> ch;
  cv::split(rgb, ch);
  if (cv::countNonZero(ch[0] != ch[1]) || cv::countNonZero(ch[1] != ch[2])) return {};
  return ch[0].clone();
}
}  // namespace

class Viewer2DGui : public QObject {
  Q_OBJECT
  std::unique_ptr<ViewerWidget> v_;
  cv::Mat fruits_;

  void select(QComboBox* box, int index) {
    // As a user does: the combo box's activated signal.
    box->setCurrentIndex(index);
    emit box->activated(index);
    QTest::qWait(10);
  }

 private slots:
  void initTestCase() {
    fruits_ = cv::imread(kData + "fruits.jpg");
    QVERIFY2(!fruits_.empty(), "fruits.jpg of opencv-doc is missing");
  }

  void init() {
    v_ = std::make_unique<ViewerWidget>();
    v_->resize(900, 700);
    v_->QWidget::show();
    QVERIFY(QTest::qWaitForWindowExposed(v_.get()));
  }
  void cleanup() { v_.reset(); }

  void imageViewEqualsTheImage() {
    QVERIFY(v_->show("load.image", image(fruits_)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Image);
    QVERIFY(v_->title().startsWith("load.image"));
    QCOMPARE(differing(v_->image(), rgbOf(fruits_)), 0);
    QCOMPARE(v_->canvas()->image().size(), QSize(fruits_.cols, fruits_.rows));
    // Fitted: the whole image is visible, at most 100 %.
    const ImageCanvas* c = v_->canvas();
    QVERIFY(c->zoom() <= 1.0 + 1e-9);
    QVERIFY(c->offset().x() >= -1e-6 && c->offset().y() >= -1e-6);
    QVERIFY(c->offset().x() + fruits_.cols * c->zoom() <= c->width() + 1e-6);
    // A 16-bit image is scaled from its min to its max (the existing rendering).
    cv::Mat u16;
    cv::Mat gray;
    cv::cvtColor(fruits_, gray, cv::COLOR_BGR2GRAY);
    gray.convertTo(u16, CV_16U, 100, 1000);
    QVERIFY(v_->show("u16.image", image(u16)));
    cv::Mat want8;
    cv::normalize(u16, want8, 0, 255, cv::NORM_MINMAX, CV_8U);
    QCOMPARE(differing(v_->image(), rgbOf(want8)), 0);
    shot(v_.get(), "viewer-image");
  }

  void channelViewEqualsExtractChannel() {
    v_->show("load.image", image(fruits_));
    auto* box = v_->findChild<QComboBox*>();  // the view selector is the first combo box
    QVERIFY(box);
    for (int k = 0; k < 3; ++k) {
      select(box, 1 + k);
      QCOMPARE(v_->imageView(), static_cast<ViewerWidget::ImageView>(1 + k));
      cv::Mat want;
      cv::extractChannel(fruits_, want, k);
      cv::Mat got = grayOf(v_->image());
      QVERIFY2(!got.empty(), "the channel view is not gray");
      QCOMPARE(cv::countNonZero(got != want), 0);
    }
    // A 3-channel image has no channel 3: that entry is disabled, and asking for it shows the image.
    v_->setImageView(ViewerWidget::ImageView::Channel3);
    QCOMPARE(differing(v_->image(), rgbOf(fruits_)), 0);
    // A 4-channel image: channel 3 is its alpha.
    cv::Mat bgra;
    cv::cvtColor(fruits_, bgra, cv::COLOR_BGR2BGRA);
    cv::randu(bgra.reshape(1).colRange(0, 1), 0, 256);  // some varying values in channel 0 too
    std::vector<cv::Mat> ch;
    cv::split(bgra, ch);
    cv::randu(ch[3], 0, 256);
    cv::merge(ch, bgra);
    v_->show("rgba.image", image(bgra));
    cv::Mat got = grayOf(v_->image());
    QVERIFY(!got.empty());
    QCOMPARE(cv::countNonZero(got != ch[3]), 0);
    shot(v_.get(), "viewer-channel3");
  }

  void histogramCountsEqualCalcHist() {
    v_->show("load.image", image(fruits_));
    auto* box = v_->findChild<QComboBox*>();
    select(box, static_cast<int>(ViewerWidget::ImageView::Histogram));
    QCOMPARE(v_->page(), ViewerWidget::Page::Histogram);
    HistogramWidget* h = v_->histogram();
    QCOMPARE(h->channels(), 3);
    for (int c = 0; c < 3; ++c) {
      // The reference: counted by hand, independent of cv::calcHist.
      std::vector<double> want(256, 0.0);
      for (int y = 0; y < fruits_.rows; ++y)
        for (int x = 0; x < fruits_.cols; ++x) want[fruits_.at<cv::Vec3b>(y, x)[c]] += 1;
      QCOMPARE(h->low(c), 0.0);
      QCOMPARE(h->high(c), 256.0);
      for (int b = 0; b < 256; ++b) QCOMPARE(h->counts(c)[static_cast<std::size_t>(b)], want[static_cast<std::size_t>(b)]);
    }
    shot(v_.get(), "viewer-histogram");
    // A float image: 256 bins over its finite min..max; NaN is not counted; the maximum is.
    cv::Mat f(300, 200, CV_32F);
    cv::randn(f, 5.0, 2.0);
    f.at<float>(7, 9) = std::numeric_limits<float>::quiet_NaN();
    v_->show("depth.image", image(f));
    QCOMPARE(v_->page(), ViewerWidget::Page::Histogram);
    QCOMPARE(h->channels(), 1);
    double lo = 0, hi = 0;
    cv::Mat finite = f == f;
    cv::minMaxLoc(f, &lo, &hi, nullptr, nullptr, finite);
    QCOMPARE(h->low(0), lo);
    QVERIFY(h->high(0) > hi && h->high(0) - hi < 1e-5 * std::max(1.0, std::abs(hi)));
    double total = 0;
    for (double n : h->counts(0)) total += n;
    QCOMPARE(total, static_cast<double>(f.total() - 1));
    const double width = (h->high(0) - h->low(0)) / HistogramWidget::kBins;
    std::vector<double> want(256, 0.0);
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x) {
        float p = f.at<float>(y, x);
        if (std::isnan(p)) continue;
        want[static_cast<std::size_t>(std::clamp(static_cast<int>((p - h->low(0)) / width), 0, 255))] += 1;
      }
    int off = 0;  // a value exactly on a bin edge may fall either side in float arithmetic
    for (int b = 0; b < 256; ++b) off += static_cast<int>(std::abs(h->counts(0)[static_cast<std::size_t>(b)] - want[static_cast<std::size_t>(b)]));
    qInfo("float histogram: %d of %d counts differ from the hand count by a bin edge", off, static_cast<int>(f.total() - 1));
    QVERIFY(off <= 4);
    // Cost on the GUI thread of a 4K colour image (figure printed, not asserted).
    cv::Mat big;
    cv::resize(fruits_, big, cv::Size(3840, 2160));
    double best = 1e9;
    for (int i = 0; i < 3; ++i) {
      QElapsedTimer t;
      t.start();
      h->setImage(big);
      best = std::min(best, static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    qInfo("histograms of a 3840x2160 BGR image: %.1f ms (best of 3)", best);
    double sum = 0;
    for (double n : h->counts(2)) sum += n;
    QCOMPARE(sum, 3840.0 * 2160.0);
  }

  void colourMapEqualsApplyColorMap() {
    // A float depth-like image: a ramp with noise, one NaN.
    cv::Mat f(240, 320, CV_32F);
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x) f.at<float>(y, x) = 0.5f + 0.01f * static_cast<float>(x) + 0.002f * static_cast<float>(y * y % 97);
    cv::Mat clean = f.clone();
    f.at<float>(10, 20) = std::numeric_limits<float>::quiet_NaN();
    clean.at<float>(10, 20) = clean.at<float>(10, 21);  // inside the range: min and max unchanged
    double lo = 0, hi = 0;
    cv::minMaxLoc(clean, &lo, &hi);
    v_->show("depth.image", image(f));
    auto boxes = v_->findChildren<QComboBox*>();
    QCOMPARE(boxes.size(), 2);
    QVERIFY(boxes[1]->isEnabled());
    const ViewerWidget::ColourMap maps[] = {ViewerWidget::ColourMap::Jet, ViewerWidget::ColourMap::Turbo, ViewerWidget::ColourMap::Viridis};
    for (auto m : maps) {
      select(boxes[1], static_cast<int>(m));
      cv::Mat norm, colours;
      cv::normalize(clean, norm, 0, 255, cv::NORM_MINMAX, CV_8U);
      norm.at<uchar>(10, 20) = 0;  // NaN is shown as the map's lowest colour
      cv::applyColorMap(norm, colours, ViewerWidget::cvColourMap(m));
      QCOMPARE(differing(v_->image(), rgbOf(colours)), 0);
      QVERIFY(v_->colourBar()->isVisible());
      QCOMPARE(v_->colourBar()->low(), lo);
      QCOMPARE(v_->colourBar()->high(), hi);
    }
    shot(v_.get(), "viewer-colourmap");
    // A 16-bit image with TURBO.
    cv::Mat u16(200, 300, CV_16U);
    cv::randu(u16, 300, 60000);
    v_->setColourMap(ViewerWidget::ColourMap::Turbo);
    v_->show("disp.image", image(u16));
    cv::Mat norm, colours;
    cv::normalize(u16, norm, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::applyColorMap(norm, colours, cv::COLORMAP_TURBO);
    QCOMPARE(differing(v_->image(), rgbOf(colours)), 0);
    // Gray again: no bar. A colour image cannot take a map (the selector is disabled, the image shown as is).
    select(boxes[1], 0);
    QVERIFY(!v_->colourBar()->isVisible());
    v_->setColourMap(ViewerWidget::ColourMap::Jet);
    v_->show("load.image", image(fruits_));
    QVERIFY(!boxes[1]->isEnabled());
    QCOMPARE(differing(v_->image(), rgbOf(fruits_)), 0);
    // ... but one channel of it can.
    v_->setImageView(ViewerWidget::ImageView::Channel1);
    cv::Mat g, gc;
    cv::extractChannel(fruits_, g, 1);
    cv::applyColorMap(g, gc, cv::COLORMAP_JET);
    QCOMPARE(differing(v_->image(), rgbOf(gc)), 0);
  }

  void zoomPanAndPixelUnderCursor() {
    v_->show("load.image", image(fruits_));
    ImageCanvas* c = v_->canvas();
    const double z0 = c->zoom();
    // Ctrl + wheel zooms about the cursor: the image point under it stays there.
    QPointF at(c->width() * 0.3, c->height() * 0.4);
    QPointF before = c->toImage(at);
    QWheelEvent wheel(at, c->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(c, &wheel);
    QCOMPARE(c->zoom(), z0 * 1.25);
    QPointF after = c->toImage(at);
    QVERIFY(std::abs(after.x() - before.x()) < 1e-6 && std::abs(after.y() - before.y()) < 1e-6);
    // Dragging pans by the drag.
    QPointF off = c->offset();
    QPoint from(200, 200), to(260, 170);
    QTest::mousePress(c, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(c, QPoint(230, 185));
    QTest::mouseMove(c, to);
    QTest::mouseRelease(c, Qt::LeftButton, Qt::NoModifier, to);
    QPointF moved = c->offset() - off;
    QCOMPARE(moved, QPointF(60, -30));
    // The pixel under the cursor: its coordinates and its value in the image.
    QPoint p = c->toWidget(QPointF(123.5, 77.5)).toPoint();
    QTest::mouseMove(c, p);
    QPointF q = c->toImage(p);
    int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
    cv::Vec3b bgr = fruits_.at<cv::Vec3b>(y, x);
    QString want = QString("x %1  y %2  value (%3, %4, %5)").arg(x).arg(y).arg(bgr[0]).arg(bgr[1]).arg(bgr[2]);
    QVERIFY2(v_->infoLabel()->text().startsWith(want), qPrintable(v_->infoLabel()->text() + " / " + want));
    // Fit brings the whole image back.
    auto* fit = v_->findChildren<QToolButton*>().at(0);
    QCOMPARE(fit->text(), QString("fit"));
    QTest::mouseClick(fit, Qt::LeftButton);
    QVERIFY(std::abs(c->zoom() - z0) < 1e-9);
    // Keys: + zooms, 1 is 100 %, F fits, even when the window has F as a shortcut of its own.
    c->setFocus();
    QAction frame("frame all");
    frame.setShortcut(QKeySequence(Qt::Key_F));
    QSignalSpy framed(&frame, &QAction::triggered);
    v_->addAction(&frame);
    v_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(v_.get()));  // window shortcuts act in the active window
    c->setFocus();
    c->setZoom(3.0);
    QTest::keyClick(c, Qt::Key_F);
    QVERIFY(std::abs(c->zoom() - z0) < 1e-9);
    QCOMPARE(framed.count(), 0);
    QTest::keyClick(c, Qt::Key_1);
    QCOMPARE(c->zoom(), 1.0);
    QTest::keyClick(c, Qt::Key_Plus);
    QCOMPARE(c->zoom(), 1.25);
  }

  void overlaysDrawnAtTheRightPixels() {
    const QColor oc = ViewerWidget::overlayColour();
    const cv::Scalar colour(oc.red(), oc.green(), oc.blue());
    const int t = ViewerWidget::overlayThickness(QSize(fruits_.cols, fruits_.rows));
    QCOMPARE(t, 1);
    // Each kind of shapes against the same cv:: drawing on an RGB copy of the image.
    struct Case {
      const char* name;
      Value shapes;
      std::function<void(cv::Mat&)> draw;
    };
    Rects rects{{40, 30, 100, 60}, {300, 200, 45, 80}};
    Circles circles{{200, 150, 30}, {420.4f, 300.6f, 12.5f}};
    Segments segs{{10, 10, 400, 300}, {500, 20, 30, 400}};
    Points2D pts{{50.2f, 60.7f}, {320, 240}, {600, 400}};
    Contours contours{{{100, 100}, {200, 120}, {180, 220}, {90, 200}}};
    RotatedRects rr{cv::RotatedRect({300, 250}, {120, 60}, 30)};
    KeyPoints kps{cv::KeyPoint(150, 350, 24, 45), cv::KeyPoint(400, 100, 10, -1)};
    std::vector<Case> cases;
    cases.push_back({"rects", Value::make<Rects>(type::Rects, rects), [&](cv::Mat& m) {
                       for (auto& r : rects) cv::rectangle(m, r, colour, 1);
                     }});
    cases.push_back({"circles", Value::make<Circles>(type::Circles, circles), [&](cv::Mat& m) {
                       for (auto& c : circles) cv::circle(m, cv::Point(cvRound(c[0]), cvRound(c[1])), cvRound(c[2]), colour, 1);
                     }});
    cases.push_back({"segments", Value::make<Segments>(type::Segments, segs), [&](cv::Mat& m) {
                       for (auto& s : segs) cv::line(m, cv::Point(cvRound(s[0]), cvRound(s[1])), cv::Point(cvRound(s[2]), cvRound(s[3])), colour, 1);
                     }});
    cases.push_back({"points2d", Value::make<Points2D>(type::Points2D, pts), [&](cv::Mat& m) {
                       for (auto& p : pts) cv::drawMarker(m, cv::Point(cvRound(p.x), cvRound(p.y)), colour, cv::MARKER_CROSS, 7, 1);
                     }});
    cases.push_back({"contours", Value::make<Contours>(type::Contours, contours), [&](cv::Mat& m) {
                       cv::polylines(m, contours, true, colour, 1);
                     }});
    cases.push_back({"rotatedrects", Value::make<RotatedRects>(type::RotatedRects, rr), [&](cv::Mat& m) {
                       cv::Point2f c[4];
                       rr[0].points(c);
                       for (int i = 0; i < 4; ++i) cv::line(m, cv::Point(cvRound(c[i].x), cvRound(c[i].y)), cv::Point(cvRound(c[(i + 1) % 4].x), cvRound(c[(i + 1) % 4].y)), colour, 1);
                     }});
    cases.push_back({"keypoints", Value::make<KeyPoints>(type::KeyPoints, kps), [&](cv::Mat& m) {
                       cv::circle(m, {150, 350}, 12, colour, 1);
                       cv::line(m, {150, 350}, {cvRound(150 + 12 * std::cos(CV_PI / 4)), cvRound(350 + 12 * std::sin(CV_PI / 4))}, colour, 1);
                       cv::circle(m, {400, 100}, 5, colour, 1);
                     }});
    for (auto& c : cases) {
      QVERIFY(v_->showOverlay(QString("shapes.") + c.name, c.shapes, image(fruits_)));
      cv::Mat want = rgbOf(fruits_);
      c.draw(want);
      int d = differing(v_->image(), want);
      qInfo("%s: %d pixels differ from the cv:: drawing", c.name, d);
      QCOMPARE(d, 0);
      QVERIFY(v_->infoLabel()->text().contains(QString("%1 %2 drawn").arg(c.shapes.is<Contours>() ? 1 : static_cast<int>(
                                                                                 c.shapes.is<Rects>() ? rects.size() : c.shapes.is<Circles>() ? circles.size() : c.shapes.is<Segments>() ? segs.size() : c.shapes.is<Points2D>() ? pts.size() : c.shapes.is<KeyPoints>() ? kps.size() : rr.size())).arg(c.name)));
    }
    // The rectangle's corners are the overlay colour, the pixels just outside are the image's.
    v_->showOverlay("shapes.rects", cases[0].shapes, image(fruits_));
    cv::Mat got = asMat(v_->image());
    const cv::Rect r = rects[0];
    for (cv::Point p : {r.tl(), cv::Point(r.x + r.width - 1, r.y), cv::Point(r.x, r.y + r.height - 1), r.br() - cv::Point(1, 1)})
      QCOMPARE(got.at<cv::Vec3b>(p), cv::Vec3b(0, 255, 0));
    cv::Vec3b outside = fruits_.at<cv::Vec3b>(r.y - 1, r.x - 1);
    QCOMPARE(got.at<cv::Vec3b>(r.y - 1, r.x - 1), cv::Vec3b(outside[2], outside[1], outside[0]));
    QCOMPARE(cv::norm(fruits_, cv::imread(kData + "fruits.jpg"), cv::NORM_INF), 0.0);  // the value's pixels were not drawn on
    shot(v_.get(), "viewer-overlay");
    // Without an image: a black canvas that holds the shapes.
    QVERIFY(v_->show("find.rects", cases[0].shapes));
    QCOMPARE(v_->image().size(), QSize(355, 290));  // right/bottom edge 345x280 + 10
    cv::Mat black = cv::Mat::zeros(290, 355, CV_8UC3);
    cases[0].draw(black);
    QCOMPARE(differing(v_->image(), black), 0);
    // A gray base image is shown in gray with the shapes in colour.
    cv::Mat gray;
    cv::cvtColor(fruits_, gray, cv::COLOR_BGR2GRAY);
    v_->showOverlay("shapes.circles", cases[1].shapes, image(gray));
    cv::Mat want = rgbOf(gray);
    cases[1].draw(want);
    QCOMPARE(differing(v_->image(), want), 0);
    // Not shapes: refused, nothing changes.
    QVERIFY(!v_->showOverlay("x.value", Value::make<double>(type::Double, 2.0), image(fruits_)));
    QCOMPARE(v_->what(), QString("shapes.circles"));
    // A big image gets thicker lines, the same as cv::rectangle with that thickness.
    cv::Mat big;
    cv::resize(fruits_, big, cv::Size(3000, 2000));
    const int tb = ViewerWidget::overlayThickness(QSize(3000, 2000));
    QCOMPARE(tb, 3);
    v_->showOverlay("big.rects", cases[0].shapes, image(big));
    cv::Mat wantBig = rgbOf(big);
    for (auto& rc : rects) cv::rectangle(wantBig, rc, colour, tb);
    QCOMPARE(differing(v_->image(), wantBig), 0);
  }

  void overlayOnTheNearestImageUpstream() {
    // nets/count-objects.inet: contours found in the despeckled binary image, then filtered. The
    // filter has no image input: its contours belong to the image two links up.
    PluginManager::loadGlobalOnce();
    for (const char* t : {"IO/LoadImage", "Morphology/Open", "Contours/FindContours", "Contours/FilterContours"})
      if (!BlockRegistry::global().find(t)) QSKIP(qPrintable(QString("%1 is not loaded (INET_PLUGIN_PATH)").arg(t)));
    auto net = loadNet(INET_SOURCE_DIR "/nets/count-objects.inet");
    QString where;
    const int large = net->blockByName("large")->id();
    QVERIFY(nearestImageUpstream(*net, large).empty());  // not run yet: no image
    Executor ex(*net, {});
    QCOMPARE(ex.run().status, RunStatus::Done);
    Value base = nearestImageUpstream(*net, large, &where);
    QCOMPARE(where, QString("despeckle.image"));
    QCOMPARE(base.identity(), net->blockByName("despeckle")->output("image").identity());
    QCOMPARE(nearestImageUpstream(*net, net->blockByName("load")->id()).empty(), true);  // a source has none
    const Value& shapes = net->block(large)->output("contours");
    QVERIFY(v_->showOverlay("large.contours", shapes, base));
    // Exactly cv::drawContours on the base image, and every contour point is on a white pixel of
    // it (outer contours of white regions), so it is the image they were found in.
    const cv::Mat& bin = base.get<cv::Mat>();
    cv::Mat want = rgbOf(bin);
    cv::drawContours(want, shapes.get<Contours>(), -1, cv::Scalar(0, 255, 0), 1);
    QCOMPARE(differing(v_->image(), want), 0);
    std::size_t points = 0;
    for (const auto& c : shapes.get<Contours>())
      for (const cv::Point& p : c) {
        QCOMPARE(bin.at<uchar>(p), uchar(255));
        ++points;
      }
    qInfo("%d contours (%d points) drawn on %s", static_cast<int>(shapes.get<Contours>().size()), static_cast<int>(points), qPrintable(where));
    QVERIFY(shapes.get<Contours>().size() > 3);
    shot(v_.get(), "viewer-contours");
  }

  void scalarPlotKeepsOneSamplePerShow() {
    const std::vector<double> runs{3.5, -1.25, 8.0, 2.0, 2.0};
    for (double x : runs) QVERIFY(v_->show("entropy.value", Value::make<double>(type::Double, x)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Scalar);
    QCOMPARE(v_->series("entropy.value"), runs);
    QCOMPARE(v_->plot()->sampleCount(), runs.size());
    QCOMPARE(v_->plot()->yMin(), -1.25);
    QCOMPARE(v_->plot()->yMax(), 8.0);
    QCOMPARE(v_->valueLabel()->text(), QString::fromStdString(Value::make<double>(type::Double, 2.0).describe()));
    // The plot's points: the first run at the left, the largest value at the top.
    QVERIFY(v_->plot()->pointOf(0).x() < v_->plot()->pointOf(4).x());
    QVERIFY(v_->plot()->pointOf(2).y() < v_->plot()->pointOf(1).y());
    shot(v_.get(), "viewer-scalar");
    // Another port has its own series; an int and a bool.
    v_->show("count.value", Value::make<std::int64_t>(type::Int, std::int64_t{42}));
    v_->show("count.value", Value::make<std::int64_t>(type::Int, std::int64_t{40}));
    QCOMPARE(v_->series("count.value"), (std::vector<double>{42, 40}));
    QCOMPARE(v_->plot()->yMin(), 40.0);
    QCOMPARE(v_->plot()->yMax(), 42.0);
    QCOMPARE(v_->valueLabel()->text(), QString("40"));
    v_->show("ok.value", Value::make<bool>(type::Bool, true));
    QCOMPARE(v_->valueLabel()->text(), QString("true"));
    // One sample only: the axis is widened to one unit either side.
    QCOMPARE(v_->plot()->yMin(), 0.0);
    QCOMPARE(v_->plot()->yMax(), 2.0);
    QCOMPARE(v_->series("entropy.value").size(), runs.size());
    // The same value shown again (a second click before the next run) adds no sample.
    const Value again = Value::make<double>(type::Double, 9.5);
    v_->show("entropy.value", again);
    v_->show("entropy.value", again);
    QCOMPARE(v_->series("entropy.value").size(), runs.size() + 1);
    QCOMPARE(v_->plot()->yMax(), 9.5);
    // The tooltip names the sample under the cursor.
    PlotWidget* plot = v_->plot();
    QTest::mouseMove(plot, plot->pointOf(2).toPoint());
    QCOMPARE(plot->sampleAt(plot->pointOf(2)), 2);
    QCOMPARE(plot->toolTip(), QString("run 3: 8"));
    // addRunSample appends without showing; clearSeries forgets.
    v_->addRunSample("entropy.value", 100.0);
    QCOMPARE(v_->series("entropy.value").size(), runs.size() + 2);
    v_->clearSeries();
    QVERIFY(v_->series("entropy.value").empty());
  }

  void numbersAndTextAndBadValues() {
    Numbers n{1, 4, 9, 16, -2};
    QVERIFY(v_->show("sq.numbers", Value::make<Numbers>(type::Numbers, n)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Scalar);
    QCOMPARE(v_->plot()->series(), n);
    QCOMPARE(v_->plot()->yMin(), -2.0);
    QCOMPARE(v_->plot()->yMax(), 16.0);
    QVERIFY(v_->series("sq.numbers").empty());  // a list is not a sample over runs
    v_->show("note.text", Value::make<std::string>(type::String, std::string("left01.jpg: 54 corners")));
    QCOMPARE(v_->page(), ViewerWidget::Page::Text);
    QVERIFY(v_->findChild<QPlainTextEdit*>() != nullptr);
    // An inet::Histogram value: its bins as they are.
    Histogram h{{1, 5, 2, 0}, 0.0, 4.0};
    v_->show("hist.histogram", Value::make<Histogram>(type::Histogram, h));
    QCOMPARE(v_->page(), ViewerWidget::Page::Histogram);
    QCOMPARE(v_->histogram()->counts(0), h.bins);
    QCOMPARE(v_->histogram()->high(0), 4.0);
    // Bad values: none, an empty image, a NaN-only float image, a 5-channel image, a 3-D array.
    QVERIFY(v_->show("none.value", Value()));
    QCOMPARE(v_->page(), ViewerWidget::Page::Message);
    QVERIFY(v_->show("empty.image", image(cv::Mat())));
    QCOMPARE(v_->page(), ViewerWidget::Page::Message);
    cv::Mat nan(20, 30, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    v_->setColourMap(ViewerWidget::ColourMap::Jet);
    v_->show("nan.image", image(nan));
    QCOMPARE(v_->image().size(), QSize(30, 20));
    v_->setImageView(ViewerWidget::ImageView::Histogram);
    QCOMPARE(v_->page(), ViewerWidget::Page::Histogram);
    v_->setImageView(ViewerWidget::ImageView::Image);
    cv::Mat five(10, 12, CV_8UC(5));
    cv::randu(five, 0, 256);
    v_->show("five.image", image(five));
    cv::Mat first;
    cv::extractChannel(five, first, 0);
    QCOMPARE(differing(v_->image(), rgbOf(first)), 0);
    int sizes[3] = {2, 3, 4};
    cv::Mat cube(3, sizes, CV_32F, cv::Scalar(1));
    QVERIFY(v_->show("cube.image", image(cube)));
    QVERIFY(v_->image().isNull());
    v_->clear();
    QVERIFY(v_->what().isEmpty());
    QCOMPARE(v_->page(), ViewerWidget::Page::Message);
  }

  void feedbackHistoryPlotsTheCriterion() {
    // The layout of a feedback loop's history: one row per evaluation, the parameter values, then
    // the criterion (NaN when the evaluator gave none).
    // The engine's own form of it: a table, the criterion plotted (FeedbackDriver.cpp).
    cv::Mat hist(12, 2, CV_64F);
    Table table;
    table.columns = {"value", "criterion"};
    table.firstRow = 1;
    table.plotColumn = 1;
    for (int r = 0; r < hist.rows; ++r) {
      hist.at<double>(r, 0) = 20.0 * r;
      hist.at<double>(r, 1) = r == 3 ? std::numeric_limits<double>::quiet_NaN() : std::pow(r - 7.0, 2) + 0.5;
      table.rows.push_back({hist.at<double>(r, 0), hist.at<double>(r, 1)});
    }
    QVERIFY(v_->show("threshold.history", Value::make<Table>(type::Table, table)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Table);
    auto plots = v_->findChildren<PlotWidget*>();
    PlotWidget* crit = nullptr;
    for (auto* p : plots)
      if (p != v_->plot()) crit = p;
    QVERIFY(crit && crit->isVisible());
    QCOMPARE(crit->sampleCount(), std::size_t(12));
    for (int r = 0; r < hist.rows; ++r) {
      double w = hist.at<double>(r, 1), g = crit->series()[static_cast<std::size_t>(r)];
      QVERIFY(std::isnan(w) ? std::isnan(g) : g == w);
    }
    QCOMPARE(crit->yMin(), 0.5);
    QCOMPARE(crit->yMax(), 49.5);
    QCOMPARE(v_->table()->horizontalHeaderItem(1)->text(), QString("criterion"));
    QCOMPARE(v_->table()->horizontalHeaderItem(0)->text(), QString("value"));
    QCOMPARE(v_->table()->verticalHeaderItem(0)->text(), QString("1"));  // iterations count from 1
    QCOMPARE(v_->table()->item(5, 0)->text(), QString("100"));
    shot(v_.get(), "viewer-history");
    // A plain matrix has no criterion plot.
    v_->show("m.matrix", Value::make<cv::Mat>(type::Matrix, cv::Mat(cv::Mat::eye(3, 3, CV_64F))));
    QVERIFY(!crit->isVisible());
  }

  void feedbackHistoryOfTheShippedNet() {
    // The Fig. 6 net: the threshold swept over 0..255, Kapur's entropy of the two classes fed back.
    PluginManager::loadGlobalOnce();
    for (const char* t : {"IO/LoadImage", "Color/ConvertColor", "Segmentation/Threshold", "Measure/KapurEntropy", "View/Plot"})
      if (!BlockRegistry::global().find(t)) QSKIP(qPrintable(QString("%1 is not loaded (INET_PLUGIN_PATH)").arg(t)));
    auto net = loadNet(INET_SOURCE_DIR "/nets/entropy-threshold.inet");
    Executor ex(*net, {});
    const RunResult r = ex.run();
    QCOMPARE(r.status, RunStatus::Done);
    QCOMPARE(r.feedback.size(), std::size_t(1));
    const int thr = net->blockByName("threshold")->id();
    const Value* h = ex.history(thr);
    QVERIFY(h && h->is<Table>());
    const cv::Mat m = tableToMat(h->get<Table>());
    QVERIFY(m.rows > 200 && m.cols == 2);
    QVERIFY(v_->show("threshold.history", *h));
    PlotWidget* crit = nullptr;
    for (auto* p : v_->findChildren<PlotWidget*>())
      if (p != v_->plot()) crit = p;
    QVERIFY(crit && crit->isVisible());
    QCOMPARE(crit->sampleCount(), static_cast<std::size_t>(m.rows));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < m.rows; ++i) {
      const double c = m.at<double>(i, 1), g = crit->series()[static_cast<std::size_t>(i)];
      QVERIFY(std::isnan(c) ? std::isnan(g) : g == c);
      if (std::isfinite(c)) {
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
    }
    QCOMPARE(crit->yMin(), lo);
    QCOMPARE(crit->yMax(), hi);
    // The table's row of the chosen level holds the criterion the loop reports.
    const double chosen = r.feedback[0].chosen.at(0);
    bool found = false;
    for (int i = 0; i < v_->table()->rowCount(); ++i)
      if (v_->table()->item(i, 0)->data(Qt::UserRole).toDouble() == chosen && r.feedback[0].criterion) {
        QCOMPARE(v_->table()->item(i, 1)->data(Qt::UserRole).toDouble(), *r.feedback[0].criterion);
        found = true;
        break;
      }
    QVERIFY(found);
    qInfo("history of %d evaluations, criterion %g .. %g, level %g chosen", m.rows, lo, hi, chosen);
    shot(v_.get(), "viewer-history-fig6");
  }

  void matrixTableCapsRows() {
    cv::Mat m(1500, 3, CV_32F);
    cv::randu(m, -100, 100);
    QVERIFY(v_->show("pts.matrix", Value::make<cv::Mat>(type::Matrix, m)));
    QTableWidget* t = v_->table();
    QCOMPARE(t->rowCount(), ViewerWidget::kMaxTableRows);
    QCOMPARE(t->columnCount(), 3);
    QVERIFY(v_->infoLabel()->text().contains("1500 rows x 3 columns"));
    QVERIFY(v_->infoLabel()->text().contains("first 1000 rows"));
    QCOMPARE(t->item(0, 0)->text(), QString::number(static_cast<double>(m.at<float>(0, 0)), 'g', 10));
    for (int r : {0, 1, 499, 999})
      for (int c = 0; c < 3; ++c) QCOMPARE(t->item(r, c)->data(Qt::UserRole).toDouble(), static_cast<double>(m.at<float>(r, c)));
    // Channels become columns.
    cv::Mat two(4, 5, CV_64FC2);
    cv::randu(two, 0, 1);
    v_->show("uv.matrix", Value::make<cv::Mat>(type::Matrix, two));
    QCOMPARE(t->rowCount(), 4);
    QCOMPARE(t->columnCount(), 10);
    QCOMPARE(t->item(2, 7)->data(Qt::UserRole).toDouble(), two.at<cv::Vec2d>(2, 3)[1]);
  }

  void cameraAndPoseTables() {
    CameraModel cam;
    cam.K = cv::Matx33d(532.8, 0, 342.5, 0, 532.9, 233.9, 0, 0, 1);
    cam.distortion = (cv::Mat_<double>(1, 5) << -0.28, 0.025, 0.0012, -0.0002, 0.16);
    cam.imageSize = cv::Size(640, 480);
    cam.pose = Pose::Identity();
    cam.pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
    cam.pose.translation() = Eigen::Vector3d(0.1, -0.2, 1.5);
    QVERIFY(v_->show("calib.camera", Value::make<CameraModel>(type::Camera, cam)));
    QCOMPARE(v_->page(), ViewerWidget::Page::Table);
    QTableWidget* t = v_->table();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) QCOMPARE(t->item(r, c)->data(Qt::UserRole).toDouble(), cam.K(r, c));
    for (int c = 0; c < 5; ++c) QCOMPARE(t->item(3, c)->data(Qt::UserRole).toDouble(), cam.distortion.at<double>(0, c));
    QCOMPARE(t->item(4, 0)->text(), QString("640"));
    QCOMPARE(t->item(4, 1)->text(), QString("480"));
    const Eigen::Matrix4d P = cam.pose.matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) QVERIFY(std::abs(t->item(5 + r, c)->data(Qt::UserRole).toDouble() - P(r, c)) < 1e-7);
    QCOMPARE(t->verticalHeaderItem(3)->text(), QString("distortion"));
    shot(v_.get(), "viewer-camera");
    v_->show("pose.pose", Value::make<Pose>(type::Pose, cam.pose));
    QCOMPARE(t->rowCount(), 4);
    QCOMPARE(t->item(2, 3)->data(Qt::UserRole).toDouble(), 1.5);
    QVERIFY2(v_->infoLabel()->text().startsWith(QString("rotation %1°").arg(QString::number(0.3 * 180 / CV_PI, 'g', 8))),
             qPrintable(v_->infoLabel()->text()));
  }

  void pinnedViewerKeepsItsPort() {
    QSignalSpy pinned(v_.get(), &ViewerWidget::pinnedChanged);
    QSignalSpy more(v_.get(), &ViewerWidget::newViewerRequested);
    v_->setSource(7, "image");
    v_->show("thr.image", image(fruits_));
    QToolButton* pin = nullptr;
    QToolButton* plus = nullptr;
    for (auto* b : v_->findChildren<QToolButton*>()) {
      if (b->text() == "pin") pin = b;
      if (b->text() == "+") plus = b;
    }
    QVERIFY(pin && plus);
    QTest::mouseClick(pin, Qt::LeftButton);
    QVERIFY(v_->isPinned());
    QCOMPARE(pinned.count(), 1);
    // Another port is refused; the same port is updated.
    QVERIFY(!v_->show("other.value", Value::make<double>(type::Double, 1.0)));
    QCOMPARE(v_->what(), QString("thr.image"));
    QCOMPARE(differing(v_->image(), rgbOf(fruits_)), 0);
    cv::Mat gray;
    cv::cvtColor(fruits_, gray, cv::COLOR_BGR2GRAY);
    QVERIFY(v_->show("thr.image", image(gray)));
    QCOMPARE(differing(v_->image(), rgbOf(gray)), 0);
    QCOMPARE(v_->sourceBlock(), 7);
    QCOMPARE(v_->sourcePort(), QString("image"));
    QTest::mouseClick(plus, Qt::LeftButton);
    QCOMPARE(more.count(), 1);
    // Two viewers side by side are independent.
    ViewerWidget second;
    second.show("other.value", Value::make<double>(type::Double, 1.0));
    QCOMPARE(second.page(), ViewerWidget::Page::Scalar);
    QCOMPARE(v_->page(), ViewerWidget::Page::Image);
    v_->setPinned(false);
    QCOMPARE(pinned.count(), 2);
    QVERIFY(v_->show("other.value", Value::make<double>(type::Double, 1.0)));
  }

  void minimapClickMovesTheMainView() {
    PluginManager::loadGlobalOnce();
    QVERIFY2(BlockRegistry::global().find("Test/Add"), "the test plug-in is not loaded (INET_PLUGIN_PATH)");
    // A wide net: 4 chains of 15 blocks.
    Net net;
    for (int chain = 0; chain < 4; ++chain) {
      int prev = net.addBlock("Test/Constant");
      net.setPosition(prev, 0, chain * 160.0);
      for (int i = 1; i < 15; ++i) {
        int b = net.addBlock("Test/Add");
        net.setPosition(b, i * 260.0, chain * 160.0);
        QVERIFY(net.connect({prev, i == 1 ? "value" : "sum", b, "a"}).empty());
        prev = b;
      }
    }
    NetScene scene;
    scene.setNet(&net);
    QWidget window;
    window.resize(1000, 700);
    NetView* view = new NetView(&window);
    view->setScene(&scene);
    view->setGeometry(0, 0, 1000, 700);
    Minimap* map = new Minimap(view, &window);
    map->setGeometry(740, 520, 250, 170);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    view->setTransform(QTransform::fromScale(0.8, 0.8));
    view->centerOn(0, 0);
    QTest::qWait(50);
    // The overview holds every block.
    QRectF all = scene.itemsBoundingRect();
    QRectF seen = map->mapToScene(map->viewport()->rect()).boundingRect();
    QVERIFY(seen.contains(all));
    // Its rectangle is the main view's visible area.
    QRectF vis = view->mapToScene(view->viewport()->rect()).boundingRect();
    QCOMPARE(map->visibleArea(), vis);
    // A click moves the main view's centre to the scene point clicked.
    QPoint click(map->viewport()->width() * 3 / 4, map->viewport()->height() / 2);
    QPointF target = map->mapToScene(click);
    QTest::mouseClick(map->viewport(), Qt::LeftButton, Qt::NoModifier, click);
    QPointF centre = view->mapToScene(view->viewport()->rect().center());
    const double tol = 2.0 / view->transform().m11();  // a screen pixel or two of the main view
    qInfo("minimap click at scene (%.1f, %.1f): main view centre (%.1f, %.1f)", target.x(), target.y(), centre.x(), centre.y());
    QVERIFY(std::abs(centre.x() - target.x()) <= tol && std::abs(centre.y() - target.y()) <= tol);
    QVERIFY(std::abs(map->visibleArea().center().x() - target.x()) <= tol);
    shot(&window, "minimap");
    // A drag follows the cursor.
    QPoint a(map->viewport()->width() / 4, map->viewport()->height() / 3), b(map->viewport()->width() / 2, map->viewport()->height() * 2 / 3);
    QTest::mousePress(map->viewport(), Qt::LeftButton, Qt::NoModifier, a);
    QTest::mouseMove(map->viewport(), b);
    QTest::mouseRelease(map->viewport(), Qt::LeftButton, Qt::NoModifier, b);
    centre = view->mapToScene(view->viewport()->rect().center());
    target = map->mapToScene(b);
    QVERIFY(std::abs(centre.x() - target.x()) <= tol && std::abs(centre.y() - target.y()) <= tol);
    // Zooming the main view changes the rectangle.
    QRectF before = map->visibleArea();
    view->scale(2, 2);
    QTest::qWait(20);
    QVERIFY(std::abs(map->visibleArea().width() - before.width() / 2) < 1.0);
    // A block added far away: the overview refits to hold it.
    int far = net.addBlock("Test/Constant");
    net.setPosition(far, 6000, 2000);
    scene.sync();
    QTRY_VERIFY(map->mapToScene(map->viewport()->rect()).boundingRect().contains(scene.blockItem(far)->sceneBoundingRect()));
  }
};

INET_GUI_TEST_CLASS(Viewer2DGui)
#include "TestViewer2D.moc"
