#include "DesignerFixture.h"

#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QSettings>
#include <QStatusBar>
#include <QTest>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "NetScene.h"
#include "NetView.h"
#include "PaletteWidget.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Types.h"

namespace inet::designer::test {

int differingRows(const QImage& img, const cv::Mat& rgb) {
  if (img.format() != QImage::Format_RGB888 || img.width() != rgb.cols || img.height() != rgb.rows ||
      rgb.type() != CV_8UC3)
    return -1;
  int n = 0;
  for (int r = 0; r < rgb.rows; ++r)
    n += std::memcmp(img.constScanLine(r), rgb.ptr(r), static_cast<std::size_t>(rgb.cols) * 3) != 0;
  return n;
}

std::vector<int> newIds(const Net& net, const std::vector<int>& before) {
  std::vector<int> out;
  for (int id : net.blockIds())
    if (std::find(before.begin(), before.end(), id) == before.end()) out.push_back(id);
  return out;
}

void DesignerFixture::initTestCase() {
  startDesignerTests();
  QVERIFY2(BlockRegistry::global().find("IO/LoadImage"), "the io plug-in is not loaded");
  QVERIFY2(BlockRegistry::global().find("Test/Sleep"), "the test plug-in is not loaded (INET_PLUGIN_PATH)");
  QVERIFY(QFile::exists(kFruits));
}

void DesignerFixture::init() {
  QSettings("ImageNets", "Designer").remove("thumbnails");  // the default: off
  w_ = std::make_unique<MainWindow>();
  // Where the nets run: in this process, or (INET_DESIGNER_ISOLATED=1) in an engine process.
  w_->setIsolatedRuns(qEnvironmentVariableIntValue("INET_DESIGNER_ISOLATED") == 1);
  QVERIFY(test::showAndActivate(w_.get()));
}

void DesignerFixture::cleanup() {
  closeWindow(w_);
  QApplication::clipboard()->clear();
}

QWidget* DesignerFixture::viewport() const { return w_->view()->viewport(); }
QPoint DesignerFixture::toView(QPointF scene) const { return w_->view()->mapFromScene(scene); }
void DesignerFixture::settle(int ms) { QTest::qWait(ms); }

QPoint DesignerFixture::portAt(int block, bool input, const std::string& port) const {
  BlockItem* b = w_->scene()->blockItem(block);
  if (!b) return {};
  PortItem* p = b->port(input, port);
  return p ? toView(p->anchor()) : QPoint();
}

QPoint DesignerFixture::headerAt(int block) const {
  BlockItem* b = w_->scene()->blockItem(block);
  return b ? toView(b->mapToScene(QPointF(60, 11))) : QPoint();
}

int DesignerFixture::addFromPalette(const QString& text) {
  QLineEdit* f = w_->palette()->filterEdit();
  QTest::mouseClick(f, Qt::LeftButton);
  QTest::keyClick(f, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(f, text);
  std::vector<int> before = w_->net()->blockIds();
  QTest::keyClick(f, Qt::Key_Return);
  settle();
  std::vector<int> added = newIds(*w_->net(), before);
  return added.size() == 1 ? added.front() : 0;
}

int DesignerFixture::addFromPaletteByDoubleClick(const QString& text, const QString& type) {
  QLineEdit* f = w_->palette()->filterEdit();
  QTest::mouseClick(f, Qt::LeftButton);
  QTest::keyClick(f, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(f, text);
  QTreeWidget* tree = w_->palette()->tree();
  QTreeWidgetItem* entry = nullptr;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toString() == type && !(*it)->isHidden()) entry = *it;
  if (!entry) return 0;
  tree->scrollToItem(entry);
  QPoint at = tree->visualItemRect(entry).center();
  std::vector<int> before = w_->net()->blockIds();
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, at);
  QTest::mouseDClick(tree->viewport(), Qt::LeftButton, {}, at);
  settle();
  std::vector<int> added = newIds(*w_->net(), before);
  return added.size() == 1 ? added.front() : 0;
}

void DesignerFixture::typeInto(QWidget* e, const QString& text) {
  QTest::mouseClick(e, Qt::LeftButton);
  QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(e, text);
  QTest::keyClick(e, Qt::Key_Return);
  settle();
}

void DesignerFixture::drag(QPoint from, QPoint to, const std::function<void()>& whileDragging) {
  QTest::mousePress(viewport(), Qt::LeftButton, {}, from);
  for (int k = 1; k <= 6; ++k) QTest::mouseMove(viewport(), from + (to - from) * k / 6);
  if (whileDragging) whileDragging();
  QTest::mouseRelease(viewport(), Qt::LeftButton, {}, to);
  settle();
}

void DesignerFixture::clickBlock(int id, Qt::KeyboardModifiers mods) {
  QTest::mouseClick(viewport(), Qt::LeftButton, mods, headerAt(id));
  settle();
}

void DesignerFixture::key(int k, Qt::KeyboardModifiers mods) {
  QTest::keyClick(w_->view(), static_cast<Qt::Key>(k), mods);
  settle();
}

DesignerFixture::Table4 DesignerFixture::buildTable4() {
  Table4 t;
  t.load = addFromPalette("LoadImage");
  if (!t.load) return {};
  typeInto(editor<QLineEdit>("name"), "load");
  typeInto(editor<QLineEdit>("param-path"), kFruits);
  t.gray = addFromPaletteByDoubleClick("ConvertColor", "Color/ConvertColor");
  if (!t.gray) return {};
  typeInto(editor<QLineEdit>("name"), "gray");
  t.thr = addFromPalette("Threshold");
  if (!t.thr) return {};
  typeInto(editor<QLineEdit>("name"), "threshold");
  typeInto(editor<QDoubleSpinBox>("param-value"), "97");
  key(Qt::Key_F);  // frame all
  drag(portAt(t.load, false, "image"), portAt(t.gray, true, "image"));
  drag(portAt(t.gray, false, "image"), portAt(t.thr, true, "image"));
  return t;
}

bool DesignerFixture::run() { return test::runAndWait(w_.get()); }

QString DesignerFixture::status() const { return w_->statusBar()->currentMessage(); }

QString DesignerFixture::writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) return {};
  f.write(text);
  return path;
}

QByteArray DesignerFixture::chainNet() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/usr/share/doc/opencv-doc/examples/data/fruits.jpg</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="550" y="0">
    <param name="value">97</param>
  </block>
  <block id="4" type="Measure/CountNonZero" name="count" x="825" y="0"/>
  <block id="5" type="Measure/Entropy" name="entropy" x="550" y="260"/>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="3" out="image" to="4" in="image"/>
  <link from="2" out="image" to="5" in="image"/>
</inet>
)";
}

int DesignerFixture::onlyBlock(const std::string& type) const {
  int found = 0, n = 0;
  for (int id : w_->net()->blockIds())
    if (w_->net()->block(id)->type() == type) {
      found = id;
      ++n;
    }
  return n == 1 ? found : 0;
}

cv::Mat DesignerFixture::imageAt(int block, const std::string& port) const {
  const Block* b = w_->net()->block(block);
  if (!b || b->outputIndex(port) < 0) return {};
  const Value& v = b->output(port);
  return v.empty() || std::string(v.type()) != type::Image ? cv::Mat() : v.get<cv::Mat>().clone();
}

int DesignerFixture::differing(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type() || a.empty()) return -1;
  cv::Mat d;
  cv::compare(a, b, d, cv::CMP_NE);
  return cv::countNonZero(d.reshape(1));
}

}  // namespace inet::designer::test
