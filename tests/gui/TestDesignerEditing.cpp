// The Designer driven like a user drives it, editing: key strokes into the palette search, the
// property editors and the block search, mouse drags between ports on the canvas, shortcuts, undo.
// Results are checked against plain OpenCV on the same image, against the demo net of the same
// task and against the net's own file format.

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFile>
#include <QGraphicsPathItem>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "BlockSearchPopup.h"
#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
#include "PaletteWidget.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Executor.h"
#include "logicnet/NetFile.h"
#include "logicnet/DataPath.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerEditingGui : public DesignerFixture {
  Q_OBJECT

 private slots:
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
    // The demo names its image on the data search path; the user typed the whole path of it.
    QCOMPARE(findDataFile(INET_SOURCE_DIR "/nets", demo->blockByName("load")->param<std::string>("path")), kFruits.toStdString());
    demo->setParamText("load.path", kFruits.toStdString());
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
    // LoadImage's only input takes a file name, not a number: refused, with the reason.
    drag(portAt(thr, false, "threshold"), toView(w_->scene()->blockItem(load)->mapToScene(QPointF(95, 45))));
    QCOMPARE(w_->net()->links().size(), std::size_t(1));
    QVERIFY2(status().contains("Link refused") && status().contains("accepts string"), qPrintable(status()));
    // Test/Pattern has no input at all: refused, saying so.
    int pattern = addFromPalette("TestPattern");
    QVERIFY(pattern);
    key(Qt::Key_F);
    drag(portAt(thr, false, "threshold"), toView(w_->scene()->blockItem(pattern)->mapToScene(QPointF(95, 45))));
    QCOMPARE(w_->net()->links().size(), std::size_t(1));
    QVERIFY2(status().contains("has no free input"), qPrintable(status()));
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
      std::vector<std::string> types;  // of the fixed inputs and of the repeated ones
      for (const PortSpec& p : b->inputs) types.push_back(p.type);
      for (const PortGroup& g : b->inputGroups) types.push_back(g.type);
      for (const std::string& t : types) {
        const TypeInfo ti = TypeRegistry::instance().info(t);
        takes = takes || t == type::Image || t == type::Any ||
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
  <block id="4" type="Measure/KapurEntropy" name="entropy" x="750" y="0"/>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="2" out="image" to="4" in="image"/>
  <link from="3" out="threshold" to="4" in="t"/>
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
    // Kapur's criterion is to be maximised.
    QComboBox* objective = editor<QComboBox>("feedback-objective");
    QVERIFY(objective);
    objective->setCurrentText("maximize");
    settle();
    typeInto(editor<QLineEdit>("feedback-initial-value"), "0");
    rule = n.feedback(thr);
    QCOMPARE(rule->objective, Objective::Maximize);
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
    objective = editor<QComboBox>("feedback-objective");
    QVERIFY(objective);
    objective->setCurrentText("minimize");
    settle();
    QCOMPARE(n.feedback(thr)->objective, Objective::Minimize);
    while (w_->undoStack()->index() > undoBefore) key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!w_->net()->feedback(thr));
    QVERIFY(!w_->net()->linkInto(thr, FeedbackInput));
  }

  // The canvas follows the net's change notifications: in a net of 500 blocks, a parameter
  // edit touches the item of its block only, a move only the block moved, a removed link no
  // block item at all; no item is made again.
  void oneEditInALargeNetTouchesOneItem() {
    QByteArray text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<inet version=\"1\">\n";
    for (int c = 0; c < 25; ++c)
      for (int i = 0; i < 20; ++i) {
        const QByteArray id = QByteArray::number(c * 20 + i + 1);
        text += "  <block id=\"" + id + "\" type=\"" + (i == 0 ? "Test/Constant" : "Test/Add") + "\" name=\"b" + id +
                "\" x=\"" + QByteArray::number(i * 240) + "\" y=\"" + QByteArray::number(c * 120) + "\"/>\n";
        if (i > 0)
          text += "  <link from=\"" + QByteArray::number(c * 20 + i) + "\" out=\"" + (i == 1 ? "value" : "sum") +
                  "\" to=\"" + id + "\" in=\"a\"/>\n";
      }
    text += "</inet>\n";
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "big.inet", text), true));
    QCOMPARE(w_->net()->blockCount(), std::size_t(500));
    NetScene* scene = w_->scene();
    const std::size_t built = scene->itemsBuilt();
    const int id = 250;
    QCOMPARE(w_->setParam(id, "bias", "3"), QString());
    QCOMPARE(w_->net()->block(id)->param<double>("bias"), 3.0);
    QCOMPARE(scene->touchedBySync(), std::set<int>{id});
    QCOMPARE(scene->itemsBuilt(), built);
    // A move (as a drag reports it).
    const QPointF to = scene->blockItem(id)->pos() + QPointF(30, 500);
    emit scene->requestMove({{id, to}});
    settle();
    QCOMPARE(w_->net()->position(id), std::make_pair(to.x(), to.y()));
    QCOMPARE(scene->blockItem(id)->pos(), to);
    QCOMPARE(scene->touchedBySync(), std::set<int>{id});
    QCOMPARE(scene->itemsBuilt(), built);
    // The link into it, selected and removed: its curve goes, its input is ringed.
    QGraphicsPathItem* link = scene->linkItem(id, "a");
    QVERIFY(link);
    link->setSelected(true);
    key(Qt::Key_Delete);
    QVERIFY(!w_->net()->linkInto(id, "a"));
    QVERIFY(!scene->linkItem(id, "a"));
    QVERIFY(scene->blockItem(id)->port(true, "a")->isMissing());
    QVERIFY(scene->touchedBySync().empty());
    QCOMPARE(scene->itemsBuilt(), built);
    // Undo changes only what its step names: the link comes back, no block item is built again.
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(scene->linkItem(id, "a"));
    QVERIFY(!scene->blockItem(id)->port(true, "a")->isMissing());
    QCOMPARE(scene->itemsBuilt(), built);
    // And the move's undo moves that one item back.
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(scene->touchedBySync(), std::set<int>{id});
    QCOMPARE(scene->itemsBuilt(), built);
    QVERIFY(scene->blockItem(id)->pos() != to);
  }

  // Run, move a block, undo the move: every block keeps its result (the undo changed no block).
  void undoOfAMoveKeepsEveryResult() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QVERIFY(run());
    const Net& n = *w_->net();
    const int gray = n.blockByName("gray")->id();
    std::map<int, const void*> results;
    for (int id : n.blockIds()) {
      if (n.block(id)->outputValues().empty() || n.block(id)->outputValues()[0].empty()) qInfo("DEBUG empty %s", n.block(id)->name().c_str());
      QVERIFY(!n.block(id)->outputValues().empty() && !n.block(id)->outputValues()[0].empty());
      results[id] = n.block(id)->outputValues()[0].identity();
    }
    const auto before = n.position(gray);
    drag(headerAt(gray), headerAt(gray) + QPoint(60, 140));
    QVERIFY(n.position(gray) != before);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w_->net()->position(gray), before);
    for (int id : w_->net()->blockIds()) {
      const Block& b = *w_->net()->block(id);
      QVERIFY2(!b.isDirty(), b.name().c_str());
      QCOMPARE(b.outputValues()[0].identity(), results[id]);  // the very same result
    }
    QVERIFY(!w_->viewer()->isOutOfDate());
  }
};

INET_GUI_TEST_CLASS(DesignerEditingGui)
#include "TestDesignerEditing.moc"
