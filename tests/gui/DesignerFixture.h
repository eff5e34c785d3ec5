#pragma once
// The fixture of the Designer's GUI tests (tests/gui/TestDesigner*.cpp): a fresh main window for
// every test function, and the user's hands on it (palette, property editors, canvas drags,
// keys), plus the nets and the OpenCV comparisons that several areas share.

#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <QTemporaryDir>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PropertyWidget.h"

class QImage;
class QWidget;

namespace inet::designer::test {

/// The colour image most tests compute on (512 x 480).
inline const QString kFruits = "/usr/share/doc/opencv-doc/examples/data/fruits.jpg";

/// Rows of `img` (RGB888) that differ from the 8-bit RGB `rgb` (-1 when the sizes differ).
int differingRows(const QImage& img, const cv::Mat& rgb);

/// Ids of `net` that are not in `before`.
std::vector<int> newIds(const Net& net, const std::vector<int>& before);

/// Base of the Designer's QTest classes: its initTestCase, init and cleanup run for every class
/// derived from it (QTest finds them in the base), and its helpers drive the window `w_`.
///
///   class DesignerClipboardGui : public DesignerFixture {
///     Q_OBJECT
///    private slots:
///     void cutPasteRestores() { Table4 t = buildTable4(); ... key(Qt::Key_X, Qt::ControlModifier); ... }
///   };
class DesignerFixture : public QObject {
  Q_OBJECT

 protected:
  std::unique_ptr<MainWindow> w_;
  /// The block ids of the paper's Table 4 net (0 when a step failed).
  struct Table4 {
    int load = 0, gray = 0, thr = 0;
  };

  QWidget* viewport() const;
  QPoint toView(QPointF scene) const;
  static void settle(int ms = 30);

  /// Where the port `port` of `block` is in the view (a null point when there is none).
  QPoint portAt(int block, bool input, const std::string& port) const;
  /// A point on the header of `block`, in the view.
  QPoint headerAt(int block) const;

  /// Types `text` into the palette search and presses Enter; returns the id of the new block.
  int addFromPalette(const QString& text);
  /// Types `text` into the palette search and double-clicks the entry of `type` in the tree.
  int addFromPaletteByDoubleClick(const QString& text, const QString& type);

  /// The visible editor `name` of the property dock (waits for it; null when there is none).
  template <class T>
  T* editor(const QString& name) const {
    return visibleChild<T>(w_->properties(), name);
  }

  /// Clicks into `e`, replaces its text by `text` and presses Enter.
  static void typeInto(QWidget* e, const QString& text);
  /// Presses on `from`, drags over the canvas in steps and releases on `to`.
  void drag(QPoint from, QPoint to, const std::function<void()>& whileDragging = {});
  void clickBlock(int id, Qt::KeyboardModifiers mods = {});
  /// Presses key `k` in the canvas.
  void key(int k, Qt::KeyboardModifiers mods = {});

  /// The paper's Table 4 net, built with the palette, the property editor and the canvas.
  Table4 buildTable4();
  /// F5, then waits for the end of the run (false after 60 s).
  bool run();
  QString status() const;

  /// Writes `text` as `name` into `dir` and returns the path.
  static QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text);
  /// load -> gray -> threshold(97) -> count, and gray -> entropy below the threshold.
  static QByteArray chainNet();
  /// The only block of `type` in the net shown (0 when there is none or more than one).
  int onlyBlock(const std::string& type) const;
  /// The value at block.port of the net shown, as an image (empty when it is not one).
  cv::Mat imageAt(int block, const std::string& port) const;
  /// Pixels that differ between two 8-bit images of the same size (-1 when the sizes differ).
  static int differing(const cv::Mat& a, const cv::Mat& b);

 private slots:
  void initTestCase();
  void init();
  void cleanup();
};

}  // namespace inet::designer::test
