// The Designer driven like a user drives it: key strokes into the palette search, the property
// editors and the block search, mouse drags between ports on the canvas, shortcuts. Results are
// checked against plain OpenCV on the same image, against the demo net of the same task and
// against the net's own file format.

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <ctime>
#include <unistd.h>
#include <sys/wait.h>
#include <csignal>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QStandardPaths>
#include <QToolButton>
#include <QLockFile>
#include <QMimeData>
#include <QMessageBox>
#include <QAbstractButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "BlockSearchPopup.h"
#include "GuiTestMain.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "ResultViews.h"
#include "logicnet/Pose.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWidget.h"
#include "view3d/Scene3D.h"
#include "NetScene.h"
#include "NetView.h"
#include "PaletteWidget.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Executor.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

namespace {
const QString kFruits = "/usr/share/doc/opencv-doc/examples/data/fruits.jpg";
const QString kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

/// Rows of `img` (RGB888) that differ from the 8-bit RGB `rgb` (-1 when the sizes differ).
int differingRows(const QImage& img, const cv::Mat& rgb) {
  if (img.format() != QImage::Format_RGB888 || img.width() != rgb.cols || img.height() != rgb.rows || rgb.type() != CV_8UC3)
    return -1;
  int n = 0;
  for (int r = 0; r < rgb.rows; ++r)
    n += std::memcmp(img.constScanLine(r), rgb.ptr(r), static_cast<std::size_t>(rgb.cols) * 3) != 0;
  return n;
}

/// Ids of `net` that are not in `before`.
std::vector<int> newIds(const Net& net, const std::vector<int>& before) {
  std::vector<int> out;
  for (int id : net.blockIds())
    if (std::find(before.begin(), before.end(), id) == before.end()) out.push_back(id);
  return out;
}
}  // namespace

class DesignerGui : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> w_;
  struct Table4 {
    int load = 0, gray = 0, thr = 0;
  };

  QWidget* viewport() const { return w_->view()->viewport(); }
  QPoint toView(QPointF scene) const { return w_->view()->mapFromScene(scene); }
  static void settle(int ms = 30) { QTest::qWait(ms); }

  QPoint portAt(int block, bool input, const std::string& port) const {
    BlockItem* b = w_->scene()->blockItem(block);
    if (!b) return {};
    PortItem* p = b->port(input, port);
    return p ? toView(p->anchor()) : QPoint();
  }
  QPoint headerAt(int block) const {
    BlockItem* b = w_->scene()->blockItem(block);
    return b ? toView(b->mapToScene(QPointF(60, 11))) : QPoint();
  }

  /// Types `text` into the palette search and presses Enter; returns the id of the new block.
  int addFromPalette(const QString& text) {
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

  /// Types `text` into the palette search and double-clicks the entry of `type` in the tree.
  int addFromPaletteByDoubleClick(const QString& text, const QString& type) {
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

  template <class T>
  T* editor(const QString& name) const {
    return visibleChild<T>(w_->properties(), name);
  }

  /// Clicks into `e`, replaces its text by `text` and presses Enter.
  static void typeInto(QWidget* e, const QString& text) {
    QTest::mouseClick(e, Qt::LeftButton);
    QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(e, text);
    QTest::keyClick(e, Qt::Key_Return);
    settle();
  }

  /// Presses on `from`, drags over the canvas in steps and releases on `to`.
  void drag(QPoint from, QPoint to, const std::function<void()>& whileDragging = {}) {
    QTest::mousePress(viewport(), Qt::LeftButton, {}, from);
    for (int k = 1; k <= 6; ++k) QTest::mouseMove(viewport(), from + (to - from) * k / 6);
    if (whileDragging) whileDragging();
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, to);
    settle();
  }

  void clickBlock(int id, Qt::KeyboardModifiers mods = {}) {
    QTest::mouseClick(viewport(), Qt::LeftButton, mods, headerAt(id));
    settle();
  }

  void key(int k, Qt::KeyboardModifiers mods = {}) {
    QTest::keyClick(w_->view(), static_cast<Qt::Key>(k), mods);
    settle();
  }

  /// The paper's Table 4 net, built with the palette, the property editor and the canvas.
  Table4 buildTable4() {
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

  bool run() { return test::runAndWait(w_.get()); }

  QString status() const { return w_->statusBar()->currentMessage(); }

  /// Writes `text` as `name` into `dir` and returns the path.
  static QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    const QString path = dir.filePath(name);
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(text);
    return path;
  }

  /// load -> gray -> threshold(97) -> count, and gray -> entropy below the threshold.
  static QByteArray chainNet() {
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

  /// video -> gray -> threshold(97), and video -> a Test/Sleep of `sleepMs` (each pass lasts that long).
  static QByteArray videoNet(int sleepMs) {
    return R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/VideoFile" name="video" x="0" y="0">
    <param name="path">)" + kVideo.toUtf8() + R"(</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="550" y="0">
    <param name="value">97</param>
  </block>
  <block id="4" type="Test/Sleep" name="sleep" x="275" y="260">
    <param name="ms">)" + QByteArray::number(sleepMs) + R"(</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="1" out="image" to="4" in="in"/>
</inet>
)";
  }

  /// The only block of `type` in the net shown (0 when there is none or more than one).
  int onlyBlock(const std::string& type) const {
    int found = 0, n = 0;
    for (int id : w_->net()->blockIds())
      if (w_->net()->block(id)->type() == type) {
        found = id;
        ++n;
      }
    return n == 1 ? found : 0;
  }

  /// The value at block.port of the net shown, as an image (empty when it is not one).
  cv::Mat imageAt(int block, const std::string& port) const {
    const Block* b = w_->net()->block(block);
    if (!b || b->outputIndex(port) < 0) return {};
    const Value& v = b->output(port);
    return v.empty() || std::string(v.type()) != type::Image ? cv::Mat() : v.get<cv::Mat>().clone();
  }

  /// Pixels that differ between two 8-bit images of the same size (-1 when the sizes differ).
  static int differing(const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type() || a.empty()) return -1;
    cv::Mat d;
    cv::compare(a, b, d, cv::CMP_NE);
    return cv::countNonZero(d.reshape(1));
  }

  /// Opens the chain net saved in `dir`, groups gray and threshold (chosen with a rubber band)
  /// into subnets/binarize.inet; returns the Net/SubNet block's id.
  int openAndGroupChain(const QTemporaryDir& dir) {
    const QString file = writeFile(dir, "chain.inet", chainNet());
    if (!w_->openFile(file, true)) return 0;
    key(Qt::Key_F);
    const Net& n = *w_->net();
    int gray = n.blockByName("gray")->id(), thr = n.blockByName("threshold")->id();
    QRectF both = w_->scene()->blockItem(gray)->sceneBoundingRect().united(w_->scene()->blockItem(thr)->sceneBoundingRect());
    drag(toView(both.topLeft() - QPointF(15, 15)), toView(both.bottomRight() + QPointF(10, 10)));
    std::vector<int> sel = w_->scene()->selectedBlocks();
    std::sort(sel.begin(), sel.end());
    if (sel != std::vector<int>{gray, thr}) return 0;
    QString why = w_->groupSelection(dir.filePath("subnets/binarize.inet"));
    if (!why.isEmpty()) qWarning("%s", qPrintable(why));
    return why.isEmpty() ? onlyBlock("Net/SubNet") : 0;
  }

 private slots:
  void initTestCase() {
    startDesignerTests();
    QVERIFY2(BlockRegistry::global().find("IO/LoadImage"), "the io plug-in is not loaded");
    QVERIFY2(BlockRegistry::global().find("Test/Sleep"), "the test plug-in is not loaded (INET_PLUGIN_PATH)");
    QVERIFY(QFile::exists(kFruits));
  }

  void init() {
    QSettings("ImageNets", "Designer").remove("thumbnails");  // the default: off
    w_ = std::make_unique<MainWindow>();
    QVERIFY(test::showAndActivate(w_.get()));
  }

  void cleanup() {
    closeWindow(w_);
    QApplication::clipboard()->clear();
  }

  // a. The net of the paper's Table 4, built from an empty Designer; its run shows OpenCV's pixels.
  void buildTable4NetWithMouseAndKeyboard() {
    QCOMPARE(w_->net()->blockCount(), std::size_t(0));
    Table4 t = buildTable4();
    QVERIFY(t.load && t.gray && t.thr);
    const Net& n = *w_->net();
    QCOMPARE(n.block(t.load)->type(), std::string("IO/LoadImage"));
    QCOMPARE(n.block(t.gray)->type(), std::string("Color/ConvertColor"));
    QCOMPARE(n.block(t.thr)->type(), std::string("Segmentation/Threshold"));

    // The same blocks, parameters and links as the demo net of the task (with value 97).
    auto demo = loadNet(QString(INET_SOURCE_DIR "/nets/gray-threshold.inet").toStdString());
    demo->setParamText("threshold.value", "97");
    for (const char* name : {"load", "gray", "threshold"}) {
      const Block* a = n.blockByName(name);
      const Block* b = demo->blockByName(name);
      QVERIFY2(a && b, name);
      QCOMPARE(a->type(), b->type());
      for (const ParamSpec& p : b->params())
        QCOMPARE(formatParam(a->paramValue(p.name)), formatParam(b->paramValue(p.name)));
    }
    QCOMPARE(n.links().size(), demo->links().size());
    for (const Link& l : demo->links()) {
      const Link* mine = n.linkInto(n.blockByName(demo->block(l.toBlock)->name())->id(), l.toPort);
      QVERIFY(mine);
      QCOMPARE(n.block(mine->fromBlock)->name(), demo->block(l.fromBlock)->name());
      QCOMPARE(mine->fromPort, l.fromPort);
    }

    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    for (int id : {t.load, t.gray, t.thr}) QCOMPARE(w_->scene()->blockItem(id)->status(), BlockStatus::Done);
    // A click on the threshold's output shows it in the viewer.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(t.thr, false, "image"));
    settle();
    QVERIFY2(w_->viewer()->title().startsWith("threshold.image"), qPrintable(w_->viewer()->title()));

    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 97, 255, cv::THRESH_BINARY);
    const QImage& shown = w_->viewer()->image();
    QCOMPARE(shown.size(), QSize(ref.cols, ref.rows));
    int differ = 0;
    for (int y = 0; y < ref.rows; ++y)
      for (int x = 0; x < ref.cols; ++x) {
        QRgb p = shown.pixel(x, y);
        int v = ref.at<uchar>(y, x);
        differ += qRed(p) != v || qGreen(p) != v || qBlue(p) != v;
      }
    qInfo("viewer %dx%d, %d of %d pixels differ from OpenCV, %d are white", shown.width(), shown.height(), differ,
          ref.rows * ref.cols, cv::countNonZero(ref));
    QCOMPARE(differ, 0);
    QVERIFY(cv::countNonZero(ref) > 0 && cv::countNonZero(ref) < ref.rows * ref.cols);
  }

  // b. Ctrl+Z back to the empty net, Ctrl+Shift+Z forward to the same net.
  void undoEverythingThenRedoEverything() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    const std::string built = saveNetToString(*w_->net());
    QUndoStack* u = w_->undoStack();
    QStringList steps;
    for (int i = 0; i < u->count(); ++i) steps << u->text(i);
    qInfo("undo steps: %s", qPrintable(steps.join(" | ")));
    // 3 adds, the renames that changed a name, the path, the threshold value, 2 links: one step each.
    QCOMPARE(steps.filter(QRegularExpression("^Add ")).size(), 3);
    QCOMPARE(steps.filter("Link").size(), 2);
    QCOMPARE(steps.filter(QRegularExpression("^Set (load.path|threshold.value)$")).size(), 2);
    QCOMPARE(u->count(), 7 + static_cast<int>(steps.filter("Rename").size()));
    for (int k = 0; k < 50 && u->canUndo(); ++k) key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!u->canUndo());
    QCOMPARE(w_->net()->blockCount(), std::size_t(0));
    QVERIFY(w_->net()->links().empty());
    QVERIFY(w_->scene()->items().isEmpty());
    for (int k = 0; k < 50 && u->canRedo(); ++k) key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!u->canRedo());
    QCOMPARE(saveNetToString(*w_->net()), built);
    QVERIFY(w_->scene()->blockItem(t.thr));
  }

  // c. Save, reopen: the file is the canonical text of the net, and so is a save of the reopened net.
  void saveReopenIsByteForByte() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    const std::string original = saveNetToString(*w_->net());
    QTemporaryDir dir;
    QString first = dir.filePath("table4.inet"), second = dir.filePath("again.inet");
    QVERIFY(w_->saveFile(first));
    QVERIFY(!w_->windowTitle().contains('*'));
    QVERIFY(w_->openFile(first, true));
    QCOMPARE(w_->net()->blockCount(), std::size_t(3));
    QVERIFY(w_->saveFile(second));
    QFile a(first), b(second);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QByteArray bytesA = a.readAll(), bytesB = b.readAll();
    QCOMPARE(bytesA, QByteArray::fromStdString(original));
    QCOMPARE(bytesB, bytesA);
  }

  // d. An image output dragged onto a double input: no link, and the status bar says why.
  void refusedLinkSaysWhy() {
    int load = addFromPalette("LoadImage");
    int add = addFromPalette("Test/Add");
    QVERIFY(load && add);
    QCOMPARE(w_->net()->block(add)->type(), std::string("Test/Add"));
    key(Qt::Key_F);
    int steps = w_->undoStack()->count();
    int highlight = 0;
    drag(portAt(load, false, "image"), portAt(add, true, "a"),
         [&] { highlight = w_->scene()->blockItem(add)->port(true, "a")->highlight(); });
    QCOMPARE(highlight, -1);  // darkened while dragging
    QVERIFY(w_->net()->links().empty());
    QCOMPARE(w_->undoStack()->count(), steps);
    QString why = status();
    qInfo("status bar: %s", qPrintable(why));
    QVERIFY2(why.startsWith("Link refused") && why.contains("image") && why.contains("double"), qPrintable(why));
    // After the refusal the canvas still works: the block can be dragged away.
    QPointF before = w_->scene()->blockItem(add)->pos();
    drag(headerAt(add), headerAt(add) + QPoint(0, 80));
    QVERIFY(w_->scene()->blockItem(add)->pos().y() > before.y() + 20);
  }

  // A link dropped on a block's body goes into its first free input that can take it.
  void linkDroppedOnBlockBodyTakesFirstFreeInput() {
    int load = addFromPalette("LoadImage");
    int thr = addFromPalette("Threshold");
    QVERIFY(load && thr);
    key(Qt::Key_F);
    BlockItem* item = w_->scene()->blockItem(thr);
    QPoint body = toView(item->mapToScene(QPointF(95, 45)));  // between the port rows, off the ports
    drag(portAt(load, false, "image"), body);
    const Link* l = w_->net()->linkInto(thr, "image");
    QVERIFY(l && l->fromBlock == load && l->fromPort == "image");
    QCOMPARE(w_->net()->links().size(), std::size_t(1));
    // LoadImage has no input at all: refused, with the reason.
    drag(portAt(thr, false, "threshold"), toView(w_->scene()->blockItem(load)->mapToScene(QPointF(95, 45))));
    QCOMPARE(w_->net()->links().size(), std::size_t(1));
    QVERIFY2(status().contains("has no free input"), qPrintable(status()));
  }

  // e. LoadImage of a missing file: its message in the event log, the red badge on its block.
  void failingBlockShowsMessageAndBadge() {
    int load = addFromPalette("LoadImage");
    QVERIFY(load);
    const QString missing = "/no/such/folder/missing.png";
    typeInto(editor<QLineEdit>("param-path"), missing);
    QCOMPARE(formatParam(w_->net()->block(load)->paramValue("path")), missing.toStdString());
    QVERIFY(run());
    settle(100);
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Failed);
    BlockItem* item = w_->scene()->blockItem(load);
    QCOMPARE(item->status(), BlockStatus::Failed);
    QTableWidget* log = w_->logTable();
    int found = -1;
    for (int r = 0; r < log->rowCount(); ++r)
      if (log->item(r, 3)->text().contains(missing) && log->item(r, 1)->text() == "error") found = r;
    QVERIFY2(found >= 0, "no error naming the file in the event log");
    qInfo("event log: [%s] %s: %s", qPrintable(log->item(found, 1)->text()), qPrintable(log->item(found, 2)->text()),
          qPrintable(log->item(found, 3)->text()));
    QCOMPARE(log->item(found, 2)->data(Qt::UserRole).toInt(), load);
    // The badge as drawn on the screen is red.
    QImage screen = viewport()->grab().toImage();
    QPoint badge = toView(item->mapToScene(item->badgeCentre())) * screen.devicePixelRatio();
    QColor c = screen.pixelColor(badge);
    qInfo("badge pixel %s", qPrintable(c.name()));
    QColor red("#e53935");
    QVERIFY2(std::abs(c.red() - red.red()) < 12 && std::abs(c.green() - red.green()) < 12 && std::abs(c.blue() - red.blue()) < 12,
             qPrintable(c.name()));
  }

  // f. A run of 1.5 s (Test/Sleep) off the GUI thread: the event loop keeps ticking every 10 ms.
  INET_RUN_SERIAL void guiStaysResponsiveDuringLongRun() {
    int sleep = addFromPalette("Test/Sleep");
    QVERIFY(sleep);
    const std::string shortSleep = formatParam(w_->net()->block(sleep)->paramValue("ms"));
    typeInto(editor<QSpinBox>("param-ms"), "1500");
    QCOMPARE(formatParam(w_->net()->block(sleep)->paramValue("ms")), std::string("1500"));
    QElapsedTimer total;
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    EventLoopGaps gaps;
    total.start();
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    // Editing is refused while the run goes on, and so are undo and redo (they replace the net).
    clickBlock(sleep);
    key(Qt::Key_Delete);
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    const std::string during = saveNetToString(*w_->net());
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), during);
    QVERIFY(done.wait(30000));
    gaps.stop();
    double ms = static_cast<double>(total.nsecsElapsed()) / 1e6;
    qInfo("run %.0f ms, %d ticks of 10 ms, largest gap of the event loop %.1f ms", ms, gaps.ticks, gaps.worstMs());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QVERIFY(ms >= 1450);
    QVERIFY(gaps.ticks > 50);
    QVERIFY2(gaps.worstMs() < 50, "the event loop stalled for 50 ms or more");
    key(Qt::Key_Z, Qt::ControlModifier);  // after the run undo works again: the 1500 ms go
    QCOMPARE(formatParam(w_->net()->block(sleep)->paramValue("ms")), shortSleep);
  }

  // A CPU-heavy net (four chains of two bilateral filters on a full-HD image, most of a second of
  // work for both cores): the event loop keeps answering while the run takes the cores, and the
  // full-HD result shown at the end costs it only milliseconds.
  INET_RUN_SERIAL void guiStaysResponsiveDuringHeavyRun() {
    QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/MakeImage" name="image" x="0" y="0"/>
)";
    for (int k = 0; k < 4; ++k) {
      const QByteArray a = QByteArray::number(2 + 2 * k), b = QByteArray::number(3 + 2 * k), y = QByteArray::number(200 * k);
      net += "  <block id=\"" + a + "\" type=\"Filter/Bilateral\" name=\"first" + a + "\" x=\"275\" y=\"" + y +
             "\"><param name=\"d\">17</param></block>\n";
      net += "  <block id=\"" + b + "\" type=\"Filter/Bilateral\" name=\"second" + b + "\" x=\"550\" y=\"" + y +
             "\"><param name=\"d\">17</param></block>\n";
      net += "  <link from=\"1\" out=\"image\" to=\"" + a + "\" in=\"image\"/>\n";
      net += "  <link from=\"" + a + "\" out=\"image\" to=\"" + b + "\" in=\"image\"/>\n";
    }
    net += "</inet>\n";
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "heavy.inet", net), true));
    QCOMPARE(w_->net()->blockCount(), std::size_t(9));
    settle(300);
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    timespec cpu0{}, cpu1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
    QElapsedTimer wall;
    wall.start();
    EventLoopGaps gaps;
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    QVERIFY(done.wait(60000));
    gaps.stop();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
    const double ms = static_cast<double>(wall.nsecsElapsed()) / 1e6;
    const double cpuMs = (cpu1.tv_sec - cpu0.tv_sec) * 1e3 + (cpu1.tv_nsec - cpu0.tv_nsec) / 1e6;
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    qInfo("heavy run %.0f ms, %.2f cores busy on average, %d ticks of 10 ms, largest gap of the event loop %.1f ms "
          "(ending %.0f ms after the start)", ms, cpuMs / ms, gaps.ticks, gaps.worstMs(), gaps.worstAtMs());
    QVERIFY2(ms > 500, "the net is not heavy enough to show anything");
    QVERIFY2(cpuMs > 0.9 * ms, "the run did not keep a core busy");
    QVERIFY(gaps.ticks > 30);
    QVERIFY2(gaps.worstMs() < 50, "the event loop stalled for 50 ms or more");
  }

  // Views follow the results as they come: while a slow branch (a 1.5 s sleep) still runs, the
  // viewer of the threshold shows the new mask and the viewer of FAST's corners draws the new
  // corners on the gray image, both as OpenCV computes them; a port clicked during the run whose
  // block has not run yet says so, and shows its value when the run is over.
  void viewsFollowResultsDuringTheRun() {
    const QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">)" + kFruits.toUtf8() + R"(</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="550" y="0"/>
  <block id="4" type="Features/FAST" name="fast" x="550" y="200"/>
  <block id="5" type="Test/Sleep" name="sleep" x="550" y="400">
    <param name="ms">0</param>
  </block>
  <block id="6" type="PointCloud/LoadCloud" name="cloud" x="0" y="400">
    <param name="path">three.ply</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="2" out="image" to="4" in="image"/>
  <link from="2" out="image" to="5" in="in"/>
</inet>
)";
    QTemporaryDir dir;
    auto ply = [](int n) {
      QByteArray t = "ply\nformat ascii 1.0\nelement vertex " + QByteArray::number(n) +
                     "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
      for (int k = 0; k < n; ++k) t += QByteArray::number(k) + " 0 1\n";
      return t;
    };
    writeFile(dir, "three.ply", ply(3));
    writeFile(dir, "five.ply", ply(5));
    QVERIFY(w_->openFile(writeFile(dir, "live.inet", net), true));
    QVERIFY(run());
    const Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id(), fast = n.blockByName("fast")->id(), sleep = n.blockByName("sleep")->id();
    const int cloud = n.blockByName("cloud")->id();
    w_->showPort(cloud, "cloud", true);
    const Scene3D& scene = w_->results()->view3D()->view()->scene();
    QVERIFY(scene.layer("cloud.cloud"));
    QCOMPARE(scene.layer("cloud.cloud")->geometry.points.size(), std::size_t(3));
    w_->showPort(thr, "image");
    ViewerWidget* masks = w_->viewer();
    masks->setPinned(true);
    w_->showPort(fast, "keypoints");
    QCOMPARE(w_->results()->viewers().size(), std::size_t(2));
    ViewerWidget* corners = w_->results()->viewers().back();
    QVERIFY(corners->title().startsWith("fast.keypoints"));
    corners->setPinned(true);

    cv::Mat gray, mask;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, mask, 150, 255, cv::THRESH_BINARY);
    std::vector<cv::KeyPoint> kp;
    cv::FAST(gray, kp, 40, true);
    cv::Mat maskRgb;
    cv::cvtColor(mask, maskRgb, cv::COLOR_GRAY2RGB);
    QVERIFY(differingRows(masks->image(), maskRgb) > 0);  // the mask of 97 is shown now

    QVERIFY(w_->setParam(thr, "value", "150").isEmpty());
    QVERIFY(w_->setParam(fast, "threshold", "40").isEmpty());
    QVERIFY(w_->setParam(sleep, "ms", "1500").isEmpty());
    QVERIFY(w_->setParam(cloud, "path", "five.ply").isEmpty());
    QSignalSpy done(w_.get(), &MainWindow::runFinished);
    QElapsedTimer clock;
    clock.start();
    QTest::keyClick(w_.get(), Qt::Key_F5);
    QVERIFY(w_->runner()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(differingRows(masks->image(), maskRgb) == 0, 1200);
    const double maskAfter = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    QVERIFY2(w_->runner()->isRunning(), "the mask was shown only at the end of the run");
    const QString drawn = QString("   %1 keypoints drawn").arg(kp.size());
    QTRY_VERIFY_WITH_TIMEOUT(corners->infoLabel()->text().endsWith(drawn), 1200);
    QVERIFY(w_->runner()->isRunning());
    QCOMPARE(corners->value().get<cv::Mat>().size(), gray.size());  // drawn on the gray image
    QTRY_COMPARE_WITH_TIMEOUT(scene.layer("cloud.cloud")->geometry.points.size(), std::size_t(5), 1200);
    QVERIFY(w_->runner()->isRunning());
    qInfo("the new mask was shown %.0f ms after F5, the run lasted 1500 ms; %zu corners drawn", maskAfter, kp.size());

    // The sleep has not finished: its port says so until the run is over.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(sleep, false, "out"));
    settle();
    ViewerWidget* third = w_->results()->viewers().back();
    QVERIFY(third != masks && third != corners);
    QVERIFY2(third->title().startsWith("sleep.out"), qPrintable(third->title()));
    QCOMPARE(third->page(), ViewerWidget::Page::Message);
    QVERIFY(w_->runner()->isRunning());
    QVERIFY(done.wait(10000));
    QCOMPARE(third->page(), ViewerWidget::Page::Scalar);
    QCOMPARE(third->valueLabel()->text(), QString("1"));
    QCOMPARE(differingRows(masks->image(), maskRgb), 0);  // and after the run, the same
  }

  // Run continuously (Ctrl+F5) on a video: pass after pass, each pass the next frame as
  // cv::VideoCapture reads it, in the viewer pixel for pixel; a parameter edit made during a
  // pass applies from a later pass on; structural edits are refused; Stop (Shift+F5) ends it;
  // the event loop keeps ticking.
  INET_RUN_SERIAL void runContinuouslyFollowsTheVideo() {
    QVERIFY(QFile::exists(kVideo));
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "video.inet", videoNet(40)), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int video = n.blockByName("video")->id(), thr = n.blockByName("threshold")->id();
    w_->showPort(video, "image");
    w_->viewer()->setPinned(true);  // selecting a block later must not change what it shows
    w_->thumbnailsAction()->setChecked(true);  // made every pass too
    for (QWidget* p = w_->viewer(); p; p = p->parentWidget())  // the viewer's tab in front
      if (auto* d = qobject_cast<QDockWidget*>(p)) d->raise();
    QAction* cont = w_->runContinuouslyAction();
    QVERIFY(cont && cont->isCheckable() && !cont->isChecked());
    QCOMPARE(cont->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_F5));

    struct Pass {
      std::int64_t index;
      QImage shown;
      cv::Mat mask;
      double value;  // threshold.value when the pass started
    };
    std::vector<Pass> passes;
    double valueAtStart = -1;
    QMetaObject::Connection c1 = connect(w_->runner(), &RunController::started, this,
                                         [&] { valueAtStart = n.block(thr)->param<double>("value"); });
    QMetaObject::Connection c2 = connect(w_.get(), &MainWindow::runFinished, this, [&] {
      if (w_->runner()->lastResult().status != RunStatus::Done) return;
      passes.push_back({n.block(video)->output("index").get<std::int64_t>(), w_->viewer()->image().copy(),
                        imageAt(thr, "image"), valueAtStart});
    });
    // The event loop's gaps while only the run goes on (not while the test clicks and types).
    EventLoopGaps gaps;
    gaps.measuring = false;
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ControlModifier);
    QVERIFY(cont->isChecked());
    QVERIFY(w_->runner()->isContinuous());
    // From the third pass on: the video is open, the viewer has laid out its first picture.
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 2, 20000);
    gaps.measuring = true;
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 8, 20000);
    gaps.measuring = false;
    QVERIFY2(status().contains("passes/s"), qPrintable(status()));
    // A structural edit is refused while it runs.
    clickBlock(thr);
    QSignalSpy messages(w_->statusBar(), &QStatusBar::messageChanged);
    key(Qt::Key_Delete);
    QCOMPARE(w_->net()->blockCount(), std::size_t(4));
    bool refused = false;  // the next pass's figures soon replace the message
    for (const QList<QVariant>& m : messages) refused = refused || m.at(0).toString().startsWith("Stop the");
    QVERIFY2(refused, "no message that the edit was refused");
    // A parameter edit during a pass waits for its end.
    QTRY_VERIFY_WITH_TIMEOUT(w_->runner()->isRunning(), 5000);
    const std::size_t editedDuring = passes.size();  // the index of this pass: it and those before use 97
    QCOMPARE(w_->setParam(thr, "value", "200"), QString());
    QCOMPARE(w_->queuedEdits(), 1);
    QCOMPARE(n.block(thr)->param<double>("value"), 97.0);
    // A value out of range is refused at once.
    QVERIFY(!w_->setParam(thr, "value", "300").isEmpty());
    // Another net is not opened while it runs.
    QVERIFY(!w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QCOMPARE(w_->net(), &n);
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= editedDuring + 1, 20000);
    gaps.measuring = true;
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= editedDuring + 8, 20000);
    gaps.measuring = false;
    QCOMPARE(w_->queuedEdits(), 0);
    QCOMPARE(n.block(thr)->param<double>("value"), 200.0);
    QCOMPARE(w_->undoStack()->text(w_->undoStack()->index() - 1), QString("Set threshold.value"));
    // Stop.
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ShiftModifier);
    QVERIFY(ended.wait(10000) || ended.size() == 1);
    gaps.stop();
    const std::size_t stoppedAt = passes.size();
    settle(300);
    QCOMPARE(passes.size(), stoppedAt);
    QVERIFY(!w_->runner()->isRunning());
    QVERIFY(!w_->runner()->isContinuous());
    QVERIFY(!cont->isChecked());
    shot(w_.get(), "designer-continuous");
    QVERIFY2(status().contains(QString("stopped after %1 passes").arg(stoppedAt)), qPrintable(status()));
    QCOMPARE(w_->runner()->passes(), static_cast<int>(stoppedAt));  // the pass cancelled does not count
    qInfo("%s; %d ticks of 10 ms while it ran, largest gap of the event loop %.1f ms", qPrintable(status()), gaps.ticks,
          gaps.worstMs());
    disconnect(c1);
    disconnect(c2);

    // Every pass: the next frame, shown as OpenCV reads it; the mask of the level of its pass.
    cv::VideoCapture cap(kVideo.toStdString(), cv::CAP_FFMPEG);
    QVERIFY(cap.isOpened());
    int changed = 0, at200 = 0;
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const Pass& p = passes[k];
      QCOMPARE(p.index, static_cast<std::int64_t>(k));
      cv::Mat frame, rgb, gray, ref;
      QVERIFY(cap.read(frame));
      cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
      QCOMPARE(differingRows(p.shown, rgb), 0);
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
      cv::threshold(gray, ref, p.value, 255, cv::THRESH_BINARY);
      QCOMPARE(differing(p.mask, ref), 0);
      QCOMPARE(p.value, k <= editedDuring ? 97.0 : 200.0);
      at200 += p.value == 200.0;
      if (k > 0) changed += p.shown != passes[k - 1].shown;
    }
    qInfo("%zu passes, %d with the new level, the picture changed %d times", passes.size(), at200, changed);
    QVERIFY(at200 >= 3);
    // The thumbnail of the video block is that of the frame it holds now (the pass cancelled by
    // Stop may have read one more).
    {
      cv::Mat lastFrame, small, rgb;
      cv::VideoCapture again(kVideo.toStdString(), cv::CAP_FFMPEG);
      const std::int64_t index = n.block(video)->output("index").get<std::int64_t>();
      QVERIFY(index + 1 >= static_cast<std::int64_t>(passes.size()));
      for (std::int64_t k = 0; k <= index; ++k) QVERIFY(again.read(lastFrame));
      cv::resize(lastFrame, small, cv::Size(96, 72), 0, 0, cv::INTER_AREA);  // 768 x 576 at 0.125
      cv::cvtColor(small, rgb, cv::COLOR_BGR2RGB);
      const QImage t = w_->scene()->blockItem(video)->thumbnail().convertToFormat(QImage::Format_RGB888);
      QCOMPARE(t.size(), QSize(96, 72));
      QCOMPARE(differingRows(t, rgb), 0);
    }
    QCOMPARE(changed, static_cast<int>(passes.size()) - 1);
    QVERIFY(gaps.ticks > 20);
    // Printed above, not asserted: while the net keeps both cores busy (decoding, thresholding)
    // the GUI thread competes with the executor's threads, and on 2 loaded cores its largest gap
    // reaches 60 ms (28 to 46 ms on a quiet machine). guiStaysResponsiveDuringLongRun asserts the
    // 50 ms for a run that does not take the cores.
    // Editing works again.
    QVERIFY(w_->undoStack()->canUndo());
    QVERIFY(w_->scene()->blockItem(thr));
  }

  // The end of the stream ends a continuous run by itself, and so does a failure (naming the block).
  void runContinuouslyEndsWithTheStream() {
    QTemporaryDir dir;
    const QByteArray frames = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Frames" name="frames" x="0" y="0">
    <param name="width">64</param>
    <param name="height">48</param>
    <param name="count">5</param>
  </block>
  <block id="2" type="Measure/CountNonZero" name="count" x="275" y="0"/>
  <link from="1" out="image" to="2" in="image"/>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "frames.inet", frames), true));
    QSignalSpy passes(w_.get(), &MainWindow::runFinished);
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    w_->runContinuouslyAction()->trigger();
    QVERIFY(ended.wait(20000));
    QCOMPARE(passes.size(), 5);
    QCOMPARE(w_->runner()->passes(), 5);
    QVERIFY(w_->runner()->lastResult().endOfStream);
    QVERIFY2(status().startsWith("Continuous run: end of stream after 5 passes"), qPrintable(status()));
    QVERIFY(!w_->runContinuouslyAction()->isChecked());
    settle(200);
    QCOMPARE(passes.size(), 5);

    // A failing block ends it after its first pass; the status bar and the event log name it.
    const QByteArray failing = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/no/such/folder/missing.png</param>
  </block>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "failing.inet", failing), true));
    passes.clear();
    ended.clear();
    const int logRows = w_->logTable()->rowCount();
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ControlModifier);
    QVERIFY(ended.wait(20000));
    QCOMPARE(passes.size(), 1);
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Failed);
    QVERIFY2(status().startsWith("Continuous run: failed in 'load' after 1 pass"), qPrintable(status()));
    bool logged = false;
    for (int r = logRows; r < w_->logTable()->rowCount(); ++r)
      logged = logged || (w_->logTable()->item(r, 3)->text().contains("missing.png") && w_->logTable()->item(r, 2)->data(Qt::UserRole).toInt() == 1);
    QVERIFY2(logged, "no error naming the block in the event log");
    QVERIFY(!w_->runContinuouslyAction()->isChecked());
  }

  // A net without a stream source runs continuously too, at most 50 passes a second; a
  // parameter change shows in a later pass; unchecking the action stops it; a block dragged
  // meanwhile goes back.
  void runContinuouslyWithoutAStream() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id(), count = n.blockByName("count")->id();
    QSignalSpy passes(w_.get(), &MainWindow::runFinished);
    QSignalSpy ended(w_->runner(), &RunController::continuousEnded);
    QElapsedTimer clock;
    clock.start();
    w_->runContinuouslyAction()->setChecked(true);
    QVERIFY(w_->runner()->isContinuous());
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= 5, 20000);
    settle(400);
    const qint64 ms = clock.elapsed();
    const int seen = static_cast<int>(passes.size());
    qInfo("%d passes in %lld ms", seen, static_cast<long long>(ms));
    QVERIFY2(seen <= ms / 20 + 1, "more than one pass in 20 ms");
    // The level: the masks of later passes follow it.
    QTRY_VERIFY_WITH_TIMEOUT(!w_->runner()->isRunning(), 5000);
    QCOMPARE(w_->setParam(thr, "value", "150"), QString());
    const int at = static_cast<int>(passes.size());
    QTRY_VERIFY_WITH_TIMEOUT(passes.size() >= at + 2, 20000);
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 150, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(imageAt(thr, "image"), ref), 0);
    QCOMPARE(n.block(count)->output("count").get<std::int64_t>(), static_cast<std::int64_t>(cv::countNonZero(ref)));
    // A block dragged while it runs is put back: the net is not changed.
    const QPointF before = w_->scene()->blockItem(count)->pos();
    drag(headerAt(count), headerAt(count) + QPoint(0, 120));
    settle(100);
    QCOMPARE(w_->scene()->blockItem(count)->pos(), before);
    QCOMPARE(n.position(count), (std::pair<double, double>{before.x(), before.y()}));
    // Unchecked: it stops.
    w_->runContinuouslyAction()->setChecked(false);
    QVERIFY(ended.wait(10000) || ended.size() == 1);
    QVERIFY(!w_->runner()->isContinuous());
    QVERIFY2(status().startsWith("Continuous run: stopped after"), qPrintable(status()));
    const int stopped = static_cast<int>(passes.size());
    settle(200);
    QCOMPARE(static_cast<int>(passes.size()), stopped);
    // Editing works again, with undo.
    QVERIFY(w_->undoStack()->canUndo());
    key(Qt::Key_Z, Qt::ControlModifier);  // (the undo replaces the net: `n` is gone)
    QCOMPARE(w_->net()->block(w_->net()->blockByName("threshold")->id())->param<double>("value"), 97.0);
  }

  // View > Block thumbnails: after a run, each block whose first output is an image shows it
  // shrunk (INTER_AREA) under its ports, and is taller; off again, the blocks are as before.
  void blockThumbnails() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    key(Qt::Key_F);
    const Net& n = *w_->net();
    const int load = n.blockByName("load")->id(), thr = n.blockByName("threshold")->id(), count = n.blockByName("count")->id();
    QAction* thumbs = w_->thumbnailsAction();
    QVERIFY(thumbs && thumbs->isCheckable() && !thumbs->isChecked());
    auto height = [&](int id) { return w_->scene()->blockItem(id)->boundingRect().height(); };
    const double hLoad = height(load), hThr = height(thr), hCount = height(count);
    QVERIFY(run());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());  // off by default
    thumbs->trigger();
    QVERIFY(QSettings("ImageNets", "Designer").value("thumbnails").toBool());
    QVERIFY(run());
    cv::Mat gray, mask, small, colour;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, mask, 97, 255, cv::THRESH_BINARY);
    // 512 x 480 fits 96 x 72 at 0.15: 77 x 72.
    cv::resize(mask, small, cv::Size(77, 72), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, colour, cv::COLOR_GRAY2RGB);
    const QImage t = w_->scene()->blockItem(thr)->thumbnail();
    QCOMPARE(t.size(), QSize(77, 72));
    QCOMPARE(differingRows(t.convertToFormat(QImage::Format_RGB888), colour), 0);
    cv::resize(cv::imread(kFruits.toStdString()), small, cv::Size(77, 72), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, colour, cv::COLOR_BGR2RGB);
    QCOMPARE(differingRows(w_->scene()->blockItem(load)->thumbnail().convertToFormat(QImage::Format_RGB888), colour), 0);
    QVERIFY(w_->scene()->blockItem(count)->thumbnail().isNull());  // a number, no picture
    QCOMPARE(height(thr), hThr + 72 + 6);
    QCOMPARE(height(load), hLoad + 72 + 6);
    QCOMPARE(height(count), hCount);
    // On the screen: the thumbnail's centre pixel is the mask's there.
    settle(100);
    BlockItem* item = w_->scene()->blockItem(thr);
    const QImage screen = viewport()->grab().toImage();
    saveShot(screen, "designer-thumbnails");
    const QRectF tr = item->thumbnailRect();
    int agree = 0, tried = 0;
    for (double fx : {0.2, 0.5, 0.8})
      for (double fy : {0.2, 0.5, 0.8}) {
        QPointF at(tr.left() + fx * tr.width(), tr.top() + fy * tr.height());
        QPoint s = toView(item->mapToScene(at)) * screen.devicePixelRatio();
        const int expected = small.empty() ? 0 : cv::Mat(mask).at<uchar>(static_cast<int>(fy * 480), static_cast<int>(fx * 512));
        const int seen = qGray(screen.pixel(s));
        ++tried;
        agree += (expected > 127) == (seen > 127);
      }
    qInfo("thumbnail %dx%d; %d of %d sampled screen pixels agree with the mask", t.width(), t.height(), agree, tried);
    QVERIFY(agree >= tried - 2);  // samples on an edge may fall either side
    // An edit rebuilds the items: the thumbnails stay until the next run.
    QCOMPARE(w_->setParam(thr, "value", "150"), QString());
    QVERIFY(!w_->scene()->blockItem(thr)->thumbnail().isNull());
    // Off: gone, the sizes back.
    thumbs->trigger();
    QVERIFY(!QSettings("ImageNets", "Designer").value("thumbnails").toBool());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());
    QVERIFY(w_->scene()->blockItem(load)->thumbnail().isNull());
    QCOMPARE(height(thr), hThr);
    QCOMPARE(height(load), hLoad);
    QVERIFY(run());
    QVERIFY(w_->scene()->blockItem(thr)->thumbnail().isNull());
  }

  // 3. Ctrl+C / Ctrl+V: the selected blocks and the link between them, as .inet text.
  void copyPasteKeepsInnerLinks() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    clickBlock(t.gray);
    clickBlock(t.thr, Qt::ControlModifier);
    QCOMPARE(w_->scene()->selectedBlocks().size(), std::size_t(2));
    key(Qt::Key_C, Qt::ControlModifier);
    const QMimeData* m = QApplication::clipboard()->mimeData();
    QVERIFY(m && m->hasFormat("application/x-inet-net") && m->hasText());
    auto clip = loadNetFromString(m->text().toStdString(), "clipboard", "");
    QCOMPARE(clip->blockCount(), std::size_t(2));
    QCOMPARE(clip->links().size(), std::size_t(1));  // gray -> threshold, not load -> gray
    QVERIFY(clip->blockByName("gray") && clip->blockByName("threshold") && !clip->blockByName("load"));

    const std::string before = saveNetToString(*w_->net());
    int steps = w_->undoStack()->count();
    key(Qt::Key_V, Qt::ControlModifier);
    const Net& n = *w_->net();
    QCOMPARE(n.blockCount(), std::size_t(5));
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    const Block* g2 = n.blockByName("gray2");
    const Block* t2 = n.blockByName("threshold2");
    QVERIFY(g2 && t2);
    QVERIFY(g2->id() > t.thr && t2->id() > t.thr);
    QCOMPARE(formatParam(t2->paramValue("value")), std::string("97"));
    QCOMPARE(n.position(t2->id()).first, n.position(t.thr).first + 40);
    QCOMPARE(n.position(t2->id()).second, n.position(t.thr).second + 40);
    const Link* inner = n.linkInto(t2->id(), "image");
    QVERIFY(inner && inner->fromBlock == g2->id() && inner->fromPort == "image");
    QVERIFY(!n.linkInto(g2->id(), "image"));
    QCOMPARE(n.links().size(), std::size_t(3));
    std::vector<int> sel = w_->scene()->selectedBlocks();
    std::sort(sel.begin(), sel.end());
    QCOMPARE(sel, (std::vector<int>{g2->id(), t2->id()}));
    // A second paste goes further and numbers on.
    key(Qt::Key_V, Qt::ControlModifier);
    QVERIFY(w_->net()->blockByName("threshold3"));
    QCOMPARE(w_->net()->position(w_->net()->blockByName("threshold3")->id()).first, n.position(t.thr).first + 80);
    // Each paste is one step.
    key(Qt::Key_Z, Qt::ControlModifier);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), before);
  }

  // A whole feedback net (goal-area: bisection toward 30-32 % foreground) copied and pasted: the
  // copy has its own rule and feedback link, and both loops find a level OpenCV agrees with.
  void copyPasteOfFeedbackLoopRuns() {
    QVERIFY(w_->openFile(INET_SOURCE_DIR "/nets/goal-area.inet", true));
    QVERIFY(BlockRegistry::global().find("Measure/CountNonZero"));
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, QPoint(5, 5));  // focus the canvas
    key(Qt::Key_A, Qt::ControlModifier);
    QCOMPARE(w_->scene()->selectedBlocks().size(), std::size_t(4));
    key(Qt::Key_C, Qt::ControlModifier);
    key(Qt::Key_V, Qt::ControlModifier);
    const Net& n = *w_->net();
    QCOMPARE(n.blockCount(), std::size_t(8));
    const Block* thr2 = n.blockByName("threshold2");
    const Block* area2 = n.blockByName("area2");
    QVERIFY(thr2 && area2);
    const FeedbackRule* rule = n.feedback(thr2->id());
    QVERIFY(rule);
    QCOMPARE(rule->strategy, Strategy::Bisect);
    QCOMPARE(rule->params.size(), std::size_t(1));
    QCOMPARE(rule->params[0].name, std::string("value"));
    QVERIFY(rule->params[0].block == 0 || rule->params[0].block == thr2->id());
    const Link* back = n.linkInto(thr2->id(), FeedbackInput);
    QVERIFY(back && back->feedback && back->fromBlock == area2->id() && back->fromPort == "ratio");
    QVERIFY(n.validate().empty());

    QVERIFY(run());
    const RunResult& r = w_->runner()->lastResult();
    QCOMPARE(r.status, RunStatus::Done);
    QCOMPARE(r.feedback.size(), std::size_t(2));
    QCOMPARE(r.feedback[0].chosen, r.feedback[1].chosen);
    QCOMPARE(r.feedback[0].iterations, r.feedback[1].iterations);
    double level = r.feedback[0].chosen.at(0);
    cv::Mat gray, mask;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, mask, level, 255, cv::THRESH_BINARY);
    double share = cv::countNonZero(mask) / static_cast<double>(mask.total());
    qInfo("both loops chose level %g after %d iterations; OpenCV's foreground share there %.4f", level,
          r.feedback[0].iterations, share);
    QVERIFY(share >= 0.3 && share <= 0.32);
  }

  /// A feedback loop made in the Designer: the Fig. 6 net without its rule; the rule is made in
  /// the property dock, the criterion linked into the new 'feedback' port on the canvas.
  void feedbackLoopMadeInThePropertyDock() {
    // The blocks and links of nets/entropy-threshold.inet, without the loop and the plot.
    const char* xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/usr/share/doc/opencv-doc/examples/data/fruits.jpg</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="250" y="0"/>
  <block id="3" type="Segmentation/Threshold" name="threshold" x="500" y="0"/>
  <block id="4" type="Measure/Entropy" name="entropy" x="750" y="0"/>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="3" out="image" to="4" in="image"/>
</inet>
)";
    QTemporaryDir dir;
    const QString path = dir.filePath("entropy-no-loop.inet");
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(xml);
    out.close();
    QVERIFY(w_->openFile(path, true));
    const Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id(), entropy = n.blockByName("entropy")->id();
    QVERIFY(!n.feedback(thr));
    const int undoBefore = w_->undoStack()->index();

    clickBlock(thr);
    QCheckBox* on = editor<QCheckBox>("feedback-enabled");
    QVERIFY(on);
    QTest::mouseClick(on, Qt::LeftButton, {}, QPoint(8, on->height() / 2));
    settle();
    const FeedbackRule* rule = n.feedback(thr);
    QVERIFY(rule);
    QCOMPARE(rule->params.at(0).name, std::string("value"));
    QCOMPARE(rule->params[0].from, 0.0);
    QCOMPARE(rule->params[0].to, 255.0);
    QCOMPARE(rule->params[0].step, 1.0);
    QCOMPARE(rule->objective, Objective::Minimize);
    typeInto(editor<QLineEdit>("feedback-ignore"), "0");
    typeInto(editor<QLineEdit>("feedback-initial-value"), "0");
    rule = n.feedback(thr);
    QCOMPARE(rule->ignore, std::vector<double>{0.0});
    QVERIFY(rule->params[0].initial && *rule->params[0].initial == 0.0);
    // The block now has a 'feedback' input: link the evaluator into it.
    QVERIFY(!portAt(thr, true, FeedbackInput).isNull());
    drag(portAt(entropy, false, "entropy"), portAt(thr, true, FeedbackInput));
    const Link* back = n.linkInto(thr, FeedbackInput);
    QVERIFY(back && back->feedback && back->fromBlock == entropy);
    for (const Problem& p : n.validate()) qWarning("%s", p.text.c_str());
    QVERIFY(n.validate().empty());

    // It runs as the shipped Fig. 6 net does.
    clickBlock(thr);
    QVERIFY(run());
    const RunResult& r = w_->runner()->lastResult();
    QCOMPARE(r.status, RunStatus::Done);
    QCOMPARE(r.feedback.size(), std::size_t(1));
    auto shipped = loadNet(INET_SOURCE_DIR "/nets/entropy-threshold.inet");
    Executor ex(*shipped, {});
    const RunResult want = ex.run();
    QCOMPARE(r.feedback[0].chosen, want.feedback.at(0).chosen);
    QCOMPARE(r.feedback[0].iterations, want.feedback.at(0).iterations);
    qInfo("the loop made in the Designer chose level %g after %d iterations, as the shipped net",
          r.feedback[0].chosen.at(0), r.feedback[0].iterations);
    // The property dock shows the level the loop left in the parameter.
    settle();
    QDoubleSpinBox* value = editor<QDoubleSpinBox>("param-value");
    QVERIFY(value);
    QCOMPARE(value->value(), r.feedback[0].chosen.at(0));
    if (const char* shot = std::getenv("INET_GUI_SCREENSHOT_DIR"))  // for a person to look at
      w_->grab().save(QString(shot) + "/designer-feedback-rule.png");

    // Changing the objective is one more edit; undo takes everything back.
    QComboBox* objective = editor<QComboBox>("feedback-objective");
    QVERIFY(objective);
    objective->setCurrentText("maximize");
    settle();
    QCOMPARE(n.feedback(thr)->objective, Objective::Maximize);
    while (w_->undoStack()->index() > undoBefore) key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!w_->net()->feedback(thr));
    QVERIFY(!w_->net()->linkInto(thr, FeedbackInput));
  }

  void cutPasteRestores() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    const std::string before = saveNetToString(*w_->net());
    auto [x, y] = w_->net()->position(t.thr);
    clickBlock(t.thr);
    key(Qt::Key_X, Qt::ControlModifier);
    QCOMPARE(w_->net()->blockCount(), std::size_t(2));
    QVERIFY(!w_->net()->blockByName("threshold"));
    QCOMPARE(w_->net()->links().size(), std::size_t(1));
    key(Qt::Key_V, Qt::ControlModifier);
    const Block* back = w_->net()->blockByName("threshold");  // the name is free again
    QVERIFY(back);
    QCOMPARE(w_->net()->position(back->id()), std::make_pair(x, y));  // where it was
    QCOMPARE(formatParam(back->paramValue("value")), std::string("97"));
    QCOMPARE(w_->net()->links().size(), std::size_t(1));  // its link from outside the cut is gone
    key(Qt::Key_Z, Qt::ControlModifier);  // the paste
    QCOMPARE(w_->net()->blockCount(), std::size_t(2));
    key(Qt::Key_Z, Qt::ControlModifier);  // the cut
    QCOMPARE(saveNetToString(*w_->net()), before);
  }

  void duplicateLeavesClipboard() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    QApplication::clipboard()->setText("some text of the user");
    // Rubber band around load and gray (they are left of the threshold).
    QRectF both = w_->scene()->blockItem(t.load)->sceneBoundingRect().united(w_->scene()->blockItem(t.gray)->sceneBoundingRect());
    QPoint a = toView(both.topLeft() - QPointF(15, 15)), b = toView(both.bottomRight() + QPointF(10, 10));
    drag(a, b);
    std::vector<int> sel = w_->scene()->selectedBlocks();
    std::sort(sel.begin(), sel.end());
    QCOMPARE(sel, (std::vector<int>{t.load, t.gray}));
    key(Qt::Key_D, Qt::ControlModifier);
    const Net& n = *w_->net();
    QCOMPARE(n.blockCount(), std::size_t(5));
    const Block* l2 = n.blockByName("load2");
    const Block* g2 = n.blockByName("gray2");
    QVERIFY(l2 && g2);
    QCOMPARE(formatParam(l2->paramValue("path")), kFruits.toStdString());
    const Link* inner = n.linkInto(g2->id(), "image");
    QVERIFY(inner && inner->fromBlock == l2->id());
    QCOMPARE(n.position(g2->id()).second, n.position(t.gray).second + 40);
    QCOMPARE(QApplication::clipboard()->text(), QString("some text of the user"));
  }

  void deleteRemovesBlocksWithLinks() {
    Table4 t = buildTable4();
    QVERIFY(t.thr);
    const std::string before = saveNetToString(*w_->net());
    clickBlock(t.gray);
    key(Qt::Key_Delete);
    QCOMPARE(w_->net()->blockCount(), std::size_t(2));
    QVERIFY(!w_->net()->block(t.gray));
    QVERIFY(w_->net()->links().empty());
    QVERIFY(!w_->scene()->blockItem(t.gray));
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), before);
  }

  void pasteRefusesForeignText() {
    int load = addFromPalette("LoadImage");
    QVERIFY(load);
    int steps = w_->undoStack()->count();
    QApplication::clipboard()->setText("not a net");
    key(Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    QCOMPARE(w_->undoStack()->count(), steps);
    QVERIFY2(status().contains("no ImageNets blocks"), qPrintable(status()));
    // A net with a block type no plug-in provides.
    QApplication::clipboard()->setText(
        "<?xml version=\"1.0\"?>\n<inet version=\"1\"><block id=\"1\" type=\"No/Such\" name=\"x\" x=\"0\" y=\"0\"/></inet>\n");
    key(Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    QVERIFY2(status().contains("No/Such"), qPrintable(status()));
  }

  // 4. Tab on the canvas: the block search at the cursor; Enter adds the block there.
  void tabOpensSearchAtCursor() {
    BlockSearchPopup* popup = w_->searchPopup();
    QPoint at = viewport()->rect().center() + QPoint(-150, 60);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, at);  // focus the canvas
    QTest::mouseMove(viewport(), at);
    settle(100);
    key(Qt::Key_Tab);
    QTRY_VERIFY(popup->isVisible());
    QCOMPARE(popup->shownTypes().size(), static_cast<qsizetype>(BlockRegistry::global().all().size()));
    QVERIFY((popup->pos() - viewport()->mapToGlobal(at)).manhattanLength() <= 2);
    QTest::keyClicks(popup->filterEdit(), "Threshold");
    QStringList shown = popup->shownTypes();
    QVERIFY(!shown.isEmpty());
    QCOMPARE(shown.front(), QString("Segmentation/Threshold"));
    for (const QString& s : shown) QVERIFY(blockMatches(*BlockRegistry::global().find(s.toStdString()), "Threshold"));
    int steps = w_->undoStack()->count();
    QPointF want = w_->view()->mapToScene(at);
    QTest::keyClick(popup->filterEdit(), Qt::Key_Return);
    settle();
    QVERIFY(!popup->isVisible());
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    int id = w_->net()->blockIds().front();
    QCOMPARE(w_->net()->block(id)->type(), std::string("Segmentation/Threshold"));
    QCOMPARE(w_->view()->mapToScene(at), want);  // the view did not move
    auto [x, y] = w_->net()->position(id);
    QVERIFY2(std::abs(x - want.x()) < 2 && std::abs(y - want.y()) < 2, qPrintable(QString("%1,%2 vs %3,%4").arg(x).arg(y).arg(want.x()).arg(want.y())));
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    // Down picks the next one; Escape closes without adding.
    QTest::mouseMove(viewport(), at + QPoint(300, 0));
    key(Qt::Key_Tab);
    QTRY_VERIFY(popup->isVisible());
    QTest::keyClicks(popup->filterEdit(), "Threshold");
    QTest::keyClick(popup->filterEdit(), Qt::Key_Down);
    QCOMPARE(popup->list()->currentRow(), 1);
    QTest::keyClick(popup->filterEdit(), Qt::Key_Escape);
    settle();
    QVERIFY(!popup->isVisible());
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
  }

  // 4. A link dropped on empty canvas: the search offers only blocks that take the output's type,
  // and the choice comes linked, in one undoable step.
  void linkDroppedOnCanvasOffersMatchingBlocks() {
    int load = addFromPalette("LoadImage");
    QVERIFY(load);
    key(Qt::Key_F);
    BlockSearchPopup* popup = w_->searchPopup();
    QPoint from = portAt(load, false, "image");
    QPoint to(from.x() + (viewport()->width() - from.x()) / 2, from.y() + 40);
    QVERIFY2(viewport()->rect().contains(to) && to.x() - from.x() > 40,
             qPrintable(QString("from %1,%2 to %3,%4").arg(from.x()).arg(from.y()).arg(to.x()).arg(to.y())));
    QVERIFY(w_->scene()->items(w_->view()->mapToScene(to)).isEmpty());
    int steps = w_->undoStack()->count();
    drag(from, to);
    QTRY_VERIFY(popup->isVisible());
    QCOMPARE(popup->acceptType(), std::string(type::Image));
    QStringList shown = popup->shownTypes();
    // Independently: every registered block with an input port whose type accepts an image.
    QStringList want;
    for (const BlockInfo* b : BlockRegistry::global().all()) {
      bool takes = false;
      for (const PortSpec& p : b->inputs) {
        const TypeInfo ti = TypeRegistry::instance().info(p.type);
        takes = takes || p.type == type::Image || p.type == type::Any ||
                std::find(ti.accepts.begin(), ti.accepts.end(), type::Image) != ti.accepts.end();
      }
      if (takes) want << QString::fromStdString(b->type);
    }
    QStringList sortedShown = shown;
    sortedShown.sort();
    want.sort();
    QCOMPARE(sortedShown, want);
    QVERIFY(shown.contains("Color/ConvertColor"));
    QVERIFY(!shown.contains("Test/Add") && !shown.contains("IO/LoadImage"));
    QTest::keyClicks(popup->filterEdit(), "ConvertColor");
    QCOMPARE(popup->shownTypes().front(), QString("Color/ConvertColor"));
    QTest::keyClick(popup->filterEdit(), Qt::Key_Return);
    settle();
    const Net& n = *w_->net();
    QCOMPARE(n.blockCount(), std::size_t(2));
    int conv = newIds(n, {load}).front();
    QCOMPARE(n.block(conv)->type(), std::string("Color/ConvertColor"));
    const Link* l = n.linkInto(conv, "image");
    QVERIFY(l && l->fromBlock == load && l->fromPort == "image");
    QPointF drop = w_->view()->mapToScene(to);
    QVERIFY(std::abs(n.position(conv).first - drop.x()) < 2);
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    QVERIFY(w_->net()->links().empty());
    // Escape on the offer adds nothing.
    drag(portAt(load, false, "image"), to);
    QTRY_VERIFY(popup->isVisible());
    QTest::keyClick(popup->filterEdit(), Qt::Key_Escape);
    settle();
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
  }
  // Sub-nets 1: gray and threshold chosen with the rubber band and grouped; the inner file has
  // them with a Net/Input and two Net/Outputs, the run gives the same pixels, undo the same text.
  // Port clicks: images to the viewer, 3D values to the 3D view too; after a run every viewer
  // and every 3D layer shows the new value of its port; a pinned viewer keeps its port and the
  // next click opens a second viewer beside it.
  void resultsGoToViewersAndThe3DView() {
    QTemporaryDir dir;
    const QByteArray net = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Robot/LoadRobot" name="robot" x="0" y="300">
    <param name="path">)" + QByteArray(INET_SOURCE_DIR) + R"(/nets/robots/imagenets-arm.urdf</param>
  </block>
  <block id="2" type="Robot/ForwardKinematics" name="kinematics" x="275" y="300">
    <param name="joints">shoulder_lift=0.6, elbow=0.9</param>
    <param name="link">gripper_camera</param>
  </block>
  <block id="3" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/usr/share/doc/opencv-doc/examples/data/fruits.jpg</param>
  </block>
  <block id="4" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <link from="1" out="robot" to="2" in="robot"/>
  <link from="3" out="image" to="4" in="image"/>
</inet>
)";
    QVERIFY(w_->openFile(writeFile(dir, "results.inet", net), true));
    key(Qt::Key_F);
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const Net& n = *w_->net();
    const int kin = n.blockByName("kinematics")->id(), robot = n.blockByName("robot")->id();
    const int load = n.blockByName("load")->id(), gray = n.blockByName("gray")->id();
    ResultViews* r = w_->results();
    View3DPanel* p3 = r->view3D();
    QVERIFY(p3->layerKeys().isEmpty());

    // An image port: the viewer only.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(gray, false, "image"));
    settle();
    QVERIFY2(w_->viewer()->title().startsWith("gray.image"), qPrintable(w_->viewer()->title()));
    QVERIFY(p3->layerKeys().isEmpty());
    // A pose and a robot: the 3D view too, raised; the layers hold the ports' values.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(kin, false, "pose"));
    settle();
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(robot, false, "robot"));
    settle();
    QCOMPARE(p3->layerKeys(), (QStringList{"kinematics.pose", "robot.robot"}));
    QVERIFY(r->view3DDock()->isVisible());
    const Pose before = p3->view()->scene().layer("kinematics.pose")->value.get<Pose>();
    QVERIFY(before.isApprox(n.block(kin)->output("pose").get<Pose>()));
    // Numbers go to the 3D view only when asked (Shift): the joint values are not a plane.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(kin, false, "joints"));
    settle();
    QCOMPARE(p3->layerKeys().size(), 2);

    // A new joint value and a run: the layer follows.
    QCOMPARE(w_->setParam(kin, "joints", "shoulder_lift=0.2, elbow=0.4"), QString());
    QVERIFY(run());
    const Pose after = p3->view()->scene().layer("kinematics.pose")->value.get<Pose>();
    QVERIFY(after.isApprox(w_->net()->block(kin)->output("pose").get<Pose>()));
    QVERIFY(!after.isApprox(before));

    // Pinning: the main viewer keeps gray.image; a click elsewhere opens a second viewer.
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(gray, false, "image"));
    settle();
    w_->viewer()->setPinned(true);
    QCOMPARE(r->viewers().size(), std::size_t{1});
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(load, false, "image"));
    settle();
    QCOMPARE(r->viewers().size(), std::size_t{2});
    QVERIFY(w_->viewer()->title().startsWith("gray.image"));
    QVERIFY2(r->viewers()[1]->title().startsWith("load.image"), qPrintable(r->viewers()[1]->title()));
    QVERIFY(r->viewers()[1]->isVisible());
    // After a run both still show their own ports, with the new values.
    QVERIFY(run());
    QVERIFY(w_->viewer()->title().startsWith("gray.image"));
    QVERIFY(r->viewers()[1]->title().startsWith("load.image"));
    QCOMPARE(r->viewers()[1]->image().size(), QSize(512, 480));

    // Another file: the views start empty.
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QVERIFY(p3->layerKeys().isEmpty());
    QVERIFY(!w_->viewer()->isPinned());
  }

  void groupSelectionIntoSubNet() {
    QTemporaryDir dir;
    const QString file = writeFile(dir, "chain.inet", chainNet());
    QVERIFY(w_->openFile(file, true));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const cv::Mat maskBefore = imageAt(w_->net()->blockByName("threshold")->id(), "image");
    const double countBefore = w_->net()->blockByName("count")->output("count").get<std::int64_t>();
    const double entropyBefore = w_->net()->blockByName("entropy")->output("entropy").get<double>();
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 97, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(maskBefore, ref), 0);
    const std::string before = saveNetToString(*w_->net());
    const int steps = w_->undoStack()->count();

    const int sub = openAndGroupChain(dir);
    QVERIFY(sub);
    const Net& n = *w_->net();
    QCOMPARE(w_->undoStack()->count(), steps + 1);  // one edit
    QCOMPARE(n.blockCount(), std::size_t(4));
    QVERIFY(!n.blockByName("gray") && !n.blockByName("threshold"));
    const Block* b = n.block(sub);
    QCOMPARE(b->name(), std::string("binarize"));
    QCOMPARE(b->param<std::string>("net"), std::string("subnets/binarize.inet"));
    QCOMPARE(b->inputs().size(), std::size_t(1));
    QCOMPARE(b->inputs()[0].name, std::string("image"));
    QCOMPARE(b->inputs()[0].type, std::string("image"));
    QCOMPARE(b->outputs().size(), std::size_t(2));
    const Link* in = n.linkInto(sub, "image");
    QVERIFY(in && in->fromBlock == n.blockByName("load")->id() && in->fromPort == "image");
    const Link* toCount = n.linkInto(n.blockByName("count")->id(), "image");
    const Link* toEntropy = n.linkInto(n.blockByName("entropy")->id(), "image");
    QVERIFY(toCount && toCount->fromBlock == sub && toEntropy && toEntropy->fromBlock == sub);
    QVERIFY(toCount->fromPort != toEntropy->fromPort);
    QVERIFY(n.validate().empty());
    QVERIFY(w_->scene()->blockItem(sub)->port(true, "image"));
    QVERIFY(w_->scene()->blockItem(sub)->port(false, toCount->fromPort));

    // The inner file: the two blocks with their parameters and link, one input, two outputs.
    auto inner = loadNet(dir.filePath("subnets/binarize.inet").toStdString());
    QCOMPARE(inner->blockCount(), std::size_t(5));
    QVERIFY(inner->blockByName("gray") && inner->blockByName("threshold"));
    QCOMPARE(formatParam(inner->blockByName("threshold")->paramValue("value")), std::string("97"));
    int inputs = 0, outputs = 0;
    for (int id : inner->blockIds()) {
      const Block* x = inner->block(id);
      if (x->type() == "Net/Input") {
        ++inputs;
        QCOMPARE(x->param<std::string>("name"), std::string("image"));
        QCOMPARE(x->param<std::string>("type"), std::string("image"));
        const Link* l = inner->linkInto(inner->blockByName("gray")->id(), "image");
        QVERIFY(l && l->fromBlock == id);
      } else if (x->type() == "Net/Output") {
        ++outputs;
        const Link* l = inner->linkInto(id, "in");
        QVERIFY(l);
        const std::string src = inner->block(l->fromBlock)->name();
        QCOMPARE(x->param<std::string>("name"), src == "threshold" ? toCount->fromPort : toEntropy->fromPort);
        QCOMPARE(x->param<std::string>("type"), std::string("image"));
      }
    }
    QCOMPARE(inputs, 1);
    QCOMPARE(outputs, 2);
    QCOMPARE(inner->links().size(), std::size_t(4));
    qInfo("grouped: outer ports in %s, out %s and %s", b->inputs()[0].name.c_str(), toCount->fromPort.c_str(),
          toEntropy->fromPort.c_str());

    // The same results as before grouping, pixel for pixel.
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const cv::Mat maskAfter = imageAt(sub, toCount->fromPort);
    QCOMPARE(differing(maskAfter, maskBefore), 0);
    QCOMPARE(static_cast<double>(n.blockByName("count")->output("count").get<std::int64_t>()), countBefore);
    QCOMPARE(n.blockByName("entropy")->output("entropy").get<double>(), entropyBefore);
    qInfo("after grouping: 0 of %d mask pixels differ, count %g, entropy %g as before", maskAfter.rows * maskAfter.cols,
          countBefore, entropyBefore);

    // Undo restores the net exactly; redo groups again.
    const std::string grouped = saveNetToString(n);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), before);
    QVERIFY(w_->scene()->blockItem(w_->net()->blockByName("threshold")->id()));
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(saveNetToString(*w_->net()), grouped);
  }

  // Sub-nets 2: enter by double-click, edit inside (a new output), save, back by the breadcrumb:
  // the outer block has the new port.
  void enterEditSaveAndComeBack() {
    QTemporaryDir dir;
    const int sub = openAndGroupChain(dir);
    QVERIFY(sub);
    QUndoStack* outerStack = w_->undoStack();
    const int outerSteps = outerStack->count();
    const std::string outerText = saveNetToString(*w_->net());
    QVERIFY(!w_->breadcrumbBar()->isVisible());
    QTest::mouseDClick(viewport(), Qt::LeftButton, {}, headerAt(sub));
    QTRY_COMPARE(w_->depth(), 1);
    QCOMPARE(w_->breadcrumbs(), (QStringList{"chain", "binarize"}));
    QVERIFY(w_->breadcrumbBar()->isVisible());
    QCOMPARE(w_->fileName(), QFileInfo(dir.filePath("subnets/binarize.inet")).absoluteFilePath());
    QVERIFY(w_->windowTitle().contains("binarize.inet") && w_->windowTitle().contains("chain.inet"));
    QVERIFY(w_->undoStack() != outerStack);
    QCOMPARE(w_->undoStack()->count(), 0);
    QVERIFY(w_->net()->blockByName("threshold"));

    // A new output for the threshold's level, made with the tools of the outer level.
    const int thr = w_->net()->blockByName("threshold")->id();
    auto [tx, ty] = w_->net()->position(thr);
    const int out = w_->addBlock("Net/Output", QPointF(tx + 250, ty + 300));
    QVERIFY(out);
    settle();
    QCOMPARE(w_->properties()->blockId(), out);
    QVERIFY(editor<QLineEdit>("param-name"));
    typeInto(editor<QLineEdit>("param-name"), "level");
    typeInto(editor<QLineEdit>("param-type"), "double");
    key(Qt::Key_F);
    drag(portAt(thr, false, "threshold"), portAt(out, true, "in"));
    const Link* l = w_->net()->linkInto(out, "in");
    QVERIFY(l && l->fromBlock == thr && l->fromPort == "threshold");
    QCOMPARE(w_->undoStack()->count(), 3);  // add, its two parameters (one merged step), the link
    QVERIFY(w_->windowTitle().contains('*'));
    key(Qt::Key_S, Qt::ControlModifier);  // writes the inner file
    QVERIFY(!w_->windowTitle().contains('*'));
    auto saved = loadNet(dir.filePath("subnets/binarize.inet").toStdString());
    const Block* savedOut = saved->block(out);
    QVERIFY(savedOut && savedOut->type() == "Net/Output");
    QCOMPARE(savedOut->param<std::string>("name"), std::string("level"));
    QVERIFY(saved->linkInto(out, "in"));
    // Undo inside stays inside: the outer net is untouched.
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!w_->net()->linkInto(out, "in"));
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    key(Qt::Key_S, Qt::ControlModifier);

    if (const char* shot = std::getenv("INET_GUI_SCREENSHOT_DIR")) {  // for a person to look at
      clickBlock(thr);
      w_->grab().save(QString(shot) + "/designer-subnet.png");
    }
    // Back by the breadcrumb.
    QToolButton* crumb = w_->breadcrumbBar()->findChild<QToolButton*>("crumb-0");
    QVERIFY(crumb && crumb->isEnabled());
    QTest::mouseClick(crumb, Qt::LeftButton);
    QTRY_COMPARE(w_->depth(), 0);
    QVERIFY(!w_->breadcrumbBar()->isVisible());
    QCOMPARE(w_->undoStack(), outerStack);
    QCOMPARE(outerStack->count(), outerSteps);
    QCOMPARE(saveNetToString(*w_->net()), outerText);
    const Block* b = w_->net()->block(sub);
    QVERIFY(b);
    QCOMPARE(b->outputs().size(), std::size_t(3));
    QCOMPARE(b->outputIndex("level") >= 0, true);
    QCOMPARE(b->outputs()[static_cast<std::size_t>(b->outputIndex("level"))].type, std::string("double"));
    QVERIFY(w_->scene()->blockItem(sub)->port(false, "level"));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QCOMPARE(w_->net()->block(sub)->output("level").get<double>(), 97.0);
  }

  // Sub-nets 3: a parameter exposed in the property dock's menu becomes the outer block's, and
  // setting it there changes the run.
  void exposeParameterAndSetItOutside() {
    QTemporaryDir dir;
    const int sub = openAndGroupChain(dir);
    QVERIFY(sub);
    QVERIFY(w_->enterSubNet(sub));
    const int thr = w_->net()->blockByName("threshold")->id();
    key(Qt::Key_F);
    clickBlock(thr);
    QCOMPARE(w_->properties()->blockId(), thr);
    // Right-click on the parameter's label opens its menu; a click on the entry exposes it.
    QLabel* label = editor<QLabel>("label-value");
    QVERIFY(label);
    QPoint at = label->rect().center();
    QContextMenuEvent right(QContextMenuEvent::Mouse, at, label->mapToGlobal(at));
    QApplication::sendEvent(label, &right);
    QMenu* menu = nullptr;
    QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
    QAction* expose = menu->findChild<QAction*>("expose");
    QVERIFY(expose && expose->isEnabled());
    QCOMPARE(expose->text(), QString("Expose on the sub-net block"));
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(expose).center());
    settle(100);
    QCOMPARE(w_->net()->exposedParams().size(), std::size_t(1));
    QCOMPARE(w_->net()->exposedParams()[0].param, std::string("value"));
    QCOMPARE(w_->net()->exposedParams()[0].as, std::string("value"));
    QVERIFY(w_->saveFile(w_->fileName()));
    QVERIFY(w_->leaveTo(0));

    const Block* b = w_->net()->block(sub);
    QVERIFY(b->findParam("value"));
    QCOMPARE(formatParam(b->paramValue("value")), std::string("97"));  // the inner value is the default
    clickBlock(sub);
    QDoubleSpinBox* value = editor<QDoubleSpinBox>("param-value");
    QVERIFY(value);
    typeInto(value, "150");
    QCOMPARE(formatParam(w_->net()->block(sub)->paramValue("value")), std::string("150"));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const Link* toCount = w_->net()->linkInto(w_->net()->blockByName("count")->id(), "image");
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 150, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(imageAt(sub, toCount->fromPort), ref), 0);
    QCOMPARE(w_->net()->blockByName("count")->output("count").get<std::int64_t>(), static_cast<std::int64_t>(cv::countNonZero(ref)));
    qInfo("exposed threshold set to 150 on the sub-net block: %d white pixels, as cv::threshold", cv::countNonZero(ref));
    // The menu says when a parameter is exposed already.
    QVERIFY(w_->enterSubNet(sub));
    clickBlock(w_->net()->blockByName("threshold")->id());
    std::unique_ptr<QMenu> again(w_->properties()->paramMenu("value"));
    QVERIFY(!again->findChild<QAction*>("expose")->isEnabled());

    // "Stop exposing it": one undoable step inside; saved and back outside, the block has no
    // such parameter, its value of 150 is dropped as one undoable step, and the run thresholds
    // at the inner 97 again.
    QAction* unexpose = again->findChild<QAction*>("unexpose");
    QVERIFY(unexpose && unexpose->isEnabled());
    const int steps = w_->undoStack()->count();
    unexpose->trigger();
    settle(100);
    QVERIFY(w_->net()->exposedParams().empty());
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    std::unique_ptr<QMenu> third(w_->properties()->paramMenu("value"));
    QVERIFY(third->findChild<QAction*>("expose")->isEnabled());
    QVERIFY(!third->findChild<QAction*>("unexpose"));
    QVERIFY(w_->saveFile(w_->fileName()));
    QVERIFY(w_->leaveTo(0));
    QVERIFY(!w_->net()->block(sub)->findParam("value"));
    QVERIFY(!QString::fromStdString(saveNetToString(*w_->net())).contains("\"value\">150"));
    QVERIFY(run());
    cv::threshold(gray, ref, 97, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(imageAt(sub, toCount->fromPort), ref), 0);
    // Undo of that outer step: its text names a parameter the sub-net no longer has; the net
    // loads without it and the event log says what was left out.
    const int rows = w_->logTable()->rowCount();
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!w_->net()->block(sub)->findParam("value"));
    bool said = false;
    for (int r = rows; r < w_->logTable()->rowCount(); ++r)
      said = said || (w_->logTable()->item(r, 3)->text().contains("value") && w_->logTable()->item(r, 3)->text().contains("(left out)"));
    QVERIFY2(said, "the event log does not say that the old value was left out");
  }

  // Sub-nets 4: File > Insert net as block: a Net/SubNet block with the path relative to the net.
  void insertNetAsBlock() {
    QTemporaryDir dir;
    const QString file = writeFile(dir, "outer.inet", R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">/usr/share/doc/opencv-doc/examples/data/fruits.jpg</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="275" y="0"/>
  <link from="1" out="image" to="2" in="image"/>
</inet>
)");
    QFile otsu(INET_SOURCE_DIR "/nets/subnets/otsu-threshold.inet");
    QVERIFY(otsu.open(QIODevice::ReadOnly));
    const QString part = writeFile(dir, "parts/otsu.inet", otsu.readAll());
    QVERIFY(w_->openFile(file, true));
    const int steps = w_->undoStack()->count();
    const int id = w_->insertNetBlock(part, QPointF(550, 0));
    QVERIFY(id);
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    const Block* b = w_->net()->block(id);
    QCOMPARE(b->type(), std::string("Net/SubNet"));
    QCOMPARE(b->name(), std::string("otsu"));
    QCOMPARE(b->param<std::string>("net"), std::string("parts/otsu.inet"));
    QCOMPARE(b->inputs().size(), std::size_t(1));
    QCOMPARE(b->inputs()[0].name, std::string("image"));
    QVERIFY(b->outputIndex("mask") >= 0 && b->outputIndex("level") >= 0);
    QVERIFY(b->findParam("ksize"));
    QVERIFY(w_->scene()->blockItem(id)->port(true, "image"));
    key(Qt::Key_F);
    drag(portAt(w_->net()->blockByName("gray")->id(), false, "image"), portAt(id, true, "image"));
    QVERIFY(w_->net()->linkInto(id, "image"));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    // Independent: OpenCV's Otsu level on the same gray image (ksize 1: no smoothing).
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    const double otsuLevel = cv::threshold(gray, ref, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    const double level = w_->net()->block(id)->output("level").get<double>();
    qInfo("the inserted sub-net chose level %g, cv::threshold(OTSU) %g", level, otsuLevel);
    QCOMPARE(level, otsuLevel);
    QCOMPARE(differing(imageAt(id, "mask"), ref), 0);
    // Saved, the block keeps the relative path; a file that is no net is refused.
    QVERIFY(w_->saveFile(file));
    QVERIFY(loadNet(file.toStdString())->blockByName("otsu"));
    const QString bad = writeFile(dir, "bad.inet", "not a net");
    QCOMPARE(w_->insertNetBlock(bad, QPointF(0, 300)), 0);
    QVERIFY2(status().contains("Cannot insert"), qPrintable(status()));
    key(Qt::Key_Z, Qt::ControlModifier);  // the link
    key(Qt::Key_Z, Qt::ControlModifier);  // the insertion
    QVERIFY(!w_->net()->blockByName("otsu"));
  }

  // Sub-nets 5: a selection that cuts a feedback loop is refused with the reason; nothing changes.
  void groupingThatCutsAFeedbackLoopIsRefused() {
    QTemporaryDir dir;
    QFile goal(INET_SOURCE_DIR "/nets/goal-area.inet");
    QVERIFY(goal.open(QIODevice::ReadOnly));
    const QString file = writeFile(dir, "goal.inet", goal.readAll());
    QVERIFY(w_->openFile(file, true));
    const std::string before = saveNetToString(*w_->net());
    const int steps = w_->undoStack()->count();
    key(Qt::Key_F);
    clickBlock(w_->net()->blockByName("threshold")->id());
    const QString why = w_->groupSelection(dir.filePath("subnets/part.inet"));
    qInfo("refused: %s", qPrintable(why));
    QVERIFY2(why.contains("feedback loop of 'threshold' crosses the border") && why.contains("'area' (not selected)"),
             qPrintable(why));
    QCOMPARE(status(), why);
    QCOMPARE(saveNetToString(*w_->net()), before);
    QCOMPARE(w_->undoStack()->count(), steps);
    QVERIFY(!QFile::exists(dir.filePath("subnets/part.inet")));
    // The whole loop goes in, with its rule, and the grouped net runs.
    QVERIFY(run());
    const double wanted = w_->runner()->lastResult().feedback.at(0).chosen.at(0);
    clickBlock(w_->net()->blockByName("threshold")->id());
    clickBlock(w_->net()->blockByName("area")->id(), Qt::ControlModifier);
    QCOMPARE(w_->groupSelection(dir.filePath("subnets/part.inet")), QString());
    QVERIFY(w_->net()->feedbackRules().empty());
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    const int sub = onlyBlock("Net/SubNet");
    QCOMPARE(w_->net()->block(sub)->inputs().size(), std::size_t(1));
    // No outputs: nothing outside used the loop's results.
    QVERIFY(w_->net()->block(sub)->outputs().empty());
    QVERIFY(w_->enterSubNet(sub));
    QVERIFY(w_->net()->feedback(w_->net()->blockByName("threshold")->id()));
    QVERIFY(w_->leaveTo(0));
    auto inner = loadNet(dir.filePath("subnets/part.inet").toStdString());
    QCOMPARE(inner->feedbackRules().size(), std::size_t(1));
    QCOMPARE(inner->feedbackRules()[0].strategy, Strategy::Bisect);
    qInfo("the loop before grouping chose level %g; grouped, the rule is inside", wanted);
  }

  // Autosave: a change is written to the autosave file within the interval; the next start can
  // restore it as unsaved changes of the original file; saving removes it, and so does a clean exit.
  void autosaveWrittenAndRestored() {
    QStandardPaths::setTestModeEnabled(true);
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
    QTemporaryDir dir;
    const QString file = writeFile(dir, "chain.inet", chainNet());
    QVERIFY(w_->openFile(file, true));
    QCOMPARE(w_->autosaveInterval(), 60);  // the default
    w_->setAutosaveInterval(1);
    const QString autosave = MainWindow::autosaveFileFor(file);
    QVERIFY(autosave.startsWith(MainWindow::autosaveDirectory()));
    QTest::qWait(1300);
    QVERIFY2(!QFile::exists(autosave), "nothing to autosave while the net is unchanged");
    const int thr = w_->net()->blockByName("threshold")->id();
    clickBlock(thr);
    typeInto(editor<QDoubleSpinBox>("param-value"), "55");
    const std::string changed = saveNetToString(*w_->net());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosave), 5000);
    // Within an interval or two the file holds the net's exact text (a tick may have come while
    // the edit was on its way; the next one writes it again).
    auto autosaved = [&] {
      QFile a(autosave);
      return a.open(QIODevice::ReadOnly) ? a.readAll() : QByteArray();
    };
    QTRY_COMPARE_WITH_TIMEOUT(autosaved(), QByteArray::fromStdString(changed), 5000);

    // While this window runs, its autosave is not offered to another Designer: it holds a lock.
    QVERIFY(QFile::exists(autosave + ".lock"));
    QVERIFY(MainWindow::restoreCandidates().empty());
    // "The next start" after this window's process died: the lock is let go of (a dead
    // process's lock is stale), the file stays, and a second window finds it.
    w_->abandonAutosaves();
    auto next = std::make_unique<MainWindow>();
    std::vector<AutosaveCandidate> left = MainWindow::restoreCandidates();
    QCOMPARE(left.size(), std::size_t(1));
    QCOMPARE(left[0].autosaveFile, autosave);
    QCOMPARE(left[0].original, QFileInfo(file).absoluteFilePath());
    // At start the window offers it in a dialog; "Restore" takes it (restore(), as the API).
    next->show();
    QVERIFY(QTest::qWaitForWindowExposed(next.get()));
    QString asked;
    bool clicked = false;
    QTimer::singleShot(300, this, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      asked = box->text();
      if (const char* shot = std::getenv("INET_GUI_SCREENSHOT_DIR")) box->grab().save(QString(shot) + "/designer-restore.png");
      for (QAbstractButton* b : box->buttons())
        if (b->text() == "Restore") {
          QTest::mouseClick(b, Qt::LeftButton);
          clicked = true;
        }
    });
    next->offerRestore();
    QVERIFY2(clicked, "no dialog with a Restore button");
    qInfo("the dialog asked: %s", qPrintable(asked));
    QVERIFY(asked.contains(QFileInfo(file).absoluteFilePath()));
    QCOMPARE(saveNetToString(*next->net()), changed);
    QCOMPARE(next->fileName(), QFileInfo(file).absoluteFilePath());
    QVERIFY(next->windowTitle().contains('*'));
    QCOMPARE(formatParam(next->net()->blockByName("threshold")->paramValue("value")), std::string("55"));
    QVERIFY(QFile::exists(autosave + ".lock"));  // the window that restored it holds it now
    QVERIFY(MainWindow::restoreCandidates().empty());
    QVERIFY(next->saveFile(next->fileName()));
    QVERIFY(!QFile::exists(autosave));  // saved: the autosave is gone
    QVERIFY(!QFile::exists(autosave + ".lock"));
    QCOMPARE(loadNet(file.toStdString())->blockByName("threshold")->param<double>("value"), 55.0);
    next.reset();

    // A clean exit removes what the window autosaved.
    typeInto(editor<QDoubleSpinBox>("param-value"), "56");
    QCOMPARE(w_->autosaveNow(), 1);
    QVERIFY(QFile::exists(autosave));
    w_->close();
    QVERIFY(!QFile::exists(autosave));
    QVERIFY(!QFile::exists(autosave + ".lock"));
    QVERIFY(MainWindow::restoreCandidates().empty());
  }
  // A required input without a link is ringed on the canvas (its tooltip says why) from the
  // moment the block is added; F5 then does not start a run: the event log and the status bar
  // say what is missing, the block's badge is red. Linked, the ring goes and the run works.
  void missingInputsAreMarkedAndTheRunSaysWhy() {
    const int thr = addFromPalette("Segmentation/Threshold");
    QVERIFY(thr);
    PortItem* in = w_->scene()->blockItem(thr)->port(true, "image");
    QVERIFY(in && in->isMissing());
    QVERIFY(in->toolTip().contains("Not linked"));
    for (PortItem* p : w_->scene()->blockItem(thr)->ports()) QVERIFY(!p->isMissing() || p == in);
    // The ring as drawn on the screen.
    settle(100);
    const QImage screen = viewport()->grab().toImage();
    const QPointF ringAt = in->anchor() + QPointF(kPortRadius + 1.5, 0);
    const QColor ring = screen.pixelColor(toView(ringAt) * screen.devicePixelRatio());
    qInfo("ring pixel %s", qPrintable(ring.name()));
    const QColor want = NetScene::missingColour();
    QVERIFY2(std::abs(ring.red() - want.red()) < 40 && std::abs(ring.green() - want.green()) < 40 && std::abs(ring.blue() - want.blue()) < 40,
             qPrintable(ring.name()));

    const int rows = w_->logTable()->rowCount();
    QTest::keyClick(w_.get(), Qt::Key_F5);
    settle();
    QVERIFY(!w_->runner()->isRunning());
    QVERIFY2(status().startsWith("Not run:") && status().contains("image"), qPrintable(status()));
    QTableWidget* log = w_->logTable();
    QVERIFY(log->rowCount() > rows);
    bool named = false;
    for (int r = rows; r < log->rowCount(); ++r)
      named = named || (log->item(r, 1)->text() == "warning" && log->item(r, 3)->text().startsWith("Not run:") &&
                        log->item(r, 3)->text().contains("image") && log->item(r, 2)->data(Qt::UserRole).toInt() == thr);
    QVERIFY2(named, "no warning naming the block and its input in the event log");
    QCOMPARE(w_->scene()->blockItem(thr)->status(), BlockStatus::Failed);
    // Continuous runs are refused the same way, and the action does not stay checked.
    QTest::keyClick(w_.get(), Qt::Key_F5, Qt::ControlModifier);
    settle();
    QVERIFY(!w_->runner()->isContinuous());
    QVERIFY(!w_->runContinuouslyAction()->isChecked());

    const int load = addFromPalette("IO/LoadImage");
    QVERIFY(load);
    typeInto(editor<QLineEdit>("param-path"), kFruits);
    const int gray = addFromPalette("Color/ConvertColor");
    QVERIFY(gray);
    key(Qt::Key_F);
    drag(portAt(load, false, "image"), portAt(gray, true, "image"));
    QVERIFY(!w_->scene()->blockItem(gray)->port(true, "image")->isMissing());
    QVERIFY(w_->scene()->blockItem(thr)->port(true, "image")->isMissing());
    drag(portAt(gray, false, "image"), portAt(thr, true, "image"));
    QVERIFY(!w_->scene()->blockItem(thr)->port(true, "image")->isMissing());
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    // Undo of the link: the ring is back.
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(w_->scene()->blockItem(thr)->port(true, "image")->isMissing());
  }

  // A palette entry dragged onto the canvas: the canvas takes the palette's own drag data and
  // adds the block where it is dropped, as one undoable step; other data is not taken.
  void paletteEntryDroppedOnTheCanvas() {
    QTreeWidget* tree = w_->palette()->tree();
    QTreeWidgetItem* entry = nullptr;
    for (QTreeWidgetItemIterator it(tree); *it; ++it)
      if ((*it)->data(0, Qt::UserRole).toString() == "Filter/GaussianBlur") entry = *it;
    QVERIFY(entry);
    std::unique_ptr<QMimeData> mime(tree->model()->mimeData({tree->indexFromItem(entry)}));
    QVERIFY(mime && mime->hasFormat("application/x-inet-block"));
    const QPoint at = viewport()->rect().center() + QPoint(60, 40);
    auto send = [&](const QMimeData* data) {
      QDragEnterEvent enter(at, Qt::CopyAction, data, Qt::LeftButton, {});
      QApplication::sendEvent(viewport(), &enter);
      if (!enter.isAccepted()) return false;
      QDragMoveEvent move(at, Qt::CopyAction, data, Qt::LeftButton, {});
      QApplication::sendEvent(viewport(), &move);
      QDropEvent drop(at, Qt::CopyAction, data, Qt::LeftButton, {});
      QApplication::sendEvent(viewport(), &drop);
      settle();
      return true;
    };
    QMimeData text;
    text.setText("Filter/GaussianBlur");
    QVERIFY(!send(&text));  // plain text is not a palette entry
    QCOMPARE(w_->net()->blockCount(), std::size_t(0));
    const int steps = w_->undoStack()->count();
    QVERIFY(send(mime.get()));
    QCOMPARE(w_->net()->blockCount(), std::size_t(1));
    const Block* b = w_->net()->block(w_->net()->blockIds().front());
    QCOMPARE(b->type(), std::string("Filter/GaussianBlur"));
    auto [x, y] = w_->net()->position(b->id());
    const QPointF dropped = w_->view()->mapToScene(at);
    qInfo("dropped at scene (%.0f, %.0f), the block at (%.0f, %.0f)", dropped.x(), dropped.y(), x, y);
    QVERIFY(w_->scene()->blockItem(b->id())->sceneBoundingRect().adjusted(-20, -20, 20, 20).contains(dropped));
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w_->net()->blockCount(), std::size_t(0));
  }

  // An editor that reports the value its parameter already has (Return again, or the focus
  // passing through it) is no edit: no undo step, and a default is not written to the file.
  void editorsPassingTheFocusChangeNothing() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    const Block* thr = w_->net()->blockByName("threshold");
    clickBlock(thr->id());
    const int steps = w_->undoStack()->count();
    typeInto(editor<QDoubleSpinBox>("param-value"), "55");
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    const std::string edited = saveNetToString(*w_->net());
    QWidget* valueEditor = editor<QDoubleSpinBox>("param-value");
    typeInto(valueEditor, "55");
    // The focus goes through every editor of the property dock, with Return in each.
    QWidget* dockWidget = valueEditor->parentWidget();
    while (dockWidget->parentWidget() && !qobject_cast<QDockWidget*>(dockWidget)) dockWidget = dockWidget->parentWidget();
    int passed = 0;
    for (QWidget* f = QApplication::focusWidget(); f && dockWidget->isAncestorOf(f) && passed < 20; ++passed) {
      QTest::keyClick(f, Qt::Key_Tab);
      settle();
      f = QApplication::focusWidget();
      if (f && dockWidget->isAncestorOf(f)) QTest::keyClick(f, Qt::Key_Return);
      settle();
      f = QApplication::focusWidget();
    }
    QVERIFY(passed >= 3);  // max, type, method at least
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    QCOMPARE(saveNetToString(*w_->net()), edited);
    for (const ParamSpec& p : thr->params())
      QVERIFY2(p.name == "value" || !thr->isParamSet(p.name), p.name.c_str());
  }
  // Across processes: another process holding the lock of an autosave (a Designer that runs)
  // hides it from restoreCandidates(); once that process has died, its lock is stale and the
  // file is offered. The other process is a child that takes the lock and then waits, or
  // exits without letting go of it.
  void autosaveLockOfAnotherProcess() {
    QStandardPaths::setTestModeEnabled(true);
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
    QVERIFY(QDir().mkpath(MainWindow::autosaveDirectory()));
    const QString autosave = MainWindow::autosaveFileFor("/somewhere/net.inet");
    {
      QFile f(autosave), src(autosave + ".source");
      QVERIFY(f.open(QIODevice::WriteOnly) && src.open(QIODevice::WriteOnly));
      f.write(chainNet());
      src.write("/somewhere/net.inet");
    }
    QCOMPARE(MainWindow::restoreCandidates().size(), std::size_t(1));  // no lock: offered
    int ready[2];
    QCOMPARE(pipe(ready), 0);
    const pid_t child = fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      QLockFile lock(autosave + ".lock");
      lock.setStaleLockTime(0);
      const char ok = lock.tryLock(0) ? 1 : 0;
      if (write(ready[1], &ok, 1) != 1) _exit(3);
      if (!ok) _exit(2);
      pause();  // "running" until killed: the lock file stays behind
      _exit(0);
    }
    char ok = 0;
    QCOMPARE(read(ready[0], &ok, 1), ssize_t(1));
    close(ready[0]);
    close(ready[1]);
    QCOMPARE(int(ok), 1);
    QVERIFY(QFile::exists(autosave + ".lock"));
    QVERIFY2(MainWindow::restoreCandidates().empty(), "the autosave of a running Designer was offered");
    QCOMPARE(kill(child, SIGKILL), 0);
    int status = 0;
    QCOMPARE(waitpid(child, &status, 0), child);
    QVERIFY(QFile::exists(autosave + ".lock"));  // left behind, stale now
    std::vector<AutosaveCandidate> left = MainWindow::restoreCandidates();
    QCOMPARE(left.size(), std::size_t(1));
    QCOMPARE(left[0].original, QString("/somewhere/net.inet"));
    QDir(MainWindow::autosaveDirectory()).removeRecursively();
  }

  // Entering a sub-net after the outer net ran: its blocks hold what they computed in that
  // run (the threshold's mask is cv::threshold(97) of the gray fruits) and show it in the
  // viewer at a click, before the level runs on its own.
  void enteredSubNetShowsTheOuterRunsValues() {
    QTemporaryDir dir;
    const int sub = openAndGroupChain(dir);
    QVERIFY(sub);
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QVERIFY(w_->enterSubNet(sub));
    QVERIFY2(status().contains("values of the outer net's last run"), qPrintable(status()));
    const int thr = w_->net()->blockByName("threshold")->id();
    cv::Mat gray, ref;
    cv::cvtColor(cv::imread(kFruits.toStdString()), gray, cv::COLOR_BGR2GRAY);
    cv::threshold(gray, ref, 97, 255, cv::THRESH_BINARY);
    QCOMPARE(differing(imageAt(thr, "image"), ref), 0);
    QVERIFY(w_->net()->block(thr)->isDirty());  // its own run computes it again
    key(Qt::Key_F);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(thr, false, "image"));
    settle();
    QVERIFY2(w_->viewer()->title().startsWith("threshold.image"), qPrintable(w_->viewer()->title()));
    cv::Mat rgb;
    cv::cvtColor(ref, rgb, cv::COLOR_GRAY2RGB);
    QCOMPARE(differingRows(w_->viewer()->image(), rgb), 0);
  }

  // Sub-nets 6: an output removed inside: coming back drops the outer link from it as one
  // undoable step, and older snapshots that still name the port load without that link.
  void portRemovedInsideDropsItsOuterLink() {
    QTemporaryDir dir;
    const QString file = writeFile(dir, "chain.inet", chainNet());
    QVERIFY(w_->openFile(file, true));
    const std::string ungrouped = saveNetToString(*w_->net());
    const int sub = openAndGroupChain(dir);
    QVERIFY(sub);
    const int entropy = w_->net()->blockByName("entropy")->id();
    const std::string gone = w_->net()->linkInto(entropy, "image")->fromPort;
    const int steps = w_->undoStack()->count();
    QVERIFY(w_->enterSubNet(sub));
    int out = 0;
    for (int id : w_->net()->blockIds())
      if (w_->net()->block(id)->type() == "Net/Output" && w_->net()->block(id)->param<std::string>("name") == gone) out = id;
    QVERIFY(out);
    key(Qt::Key_F);
    clickBlock(out);
    key(Qt::Key_Delete);
    QVERIFY(!w_->net()->block(out));
    QVERIFY(w_->saveFile(w_->fileName()));
    QVERIFY(w_->leaveTo(0));
    const Net& n = *w_->net();
    QCOMPARE(n.block(sub)->outputs().size(), std::size_t(1));
    QVERIFY(!n.linkInto(entropy, "image"));
    QVERIFY(n.linkInto(n.blockByName("count")->id(), "image"));
    QCOMPARE(w_->undoStack()->count(), steps + 1);
    QCOMPARE(w_->undoStack()->text(steps), QString("Reload the sub-nets"));
    // Undo of that step: the snapshot names the port that is gone; the net loads without it.
    const int logRows = w_->logTable()->rowCount();
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(w_->net()->block(sub));
    QVERIFY(!w_->net()->linkInto(entropy, "image"));
    bool warned = false;
    for (int r = logRows; r < w_->logTable()->rowCount(); ++r)
      warned = warned || (w_->logTable()->item(r, 3)->text().contains("left out") &&
                          w_->logTable()->item(r, 3)->text().contains(QString::fromStdString(gone)));
    QVERIFY2(warned, "no warning about the link left out");
    // Undo of the grouping: the net as it was, exactly.
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(*w_->net()), ungrouped);
  }
};

INET_GUI_TEST_CLASS(DesignerGui)
#include "TestDesignerGui.moc"
