// Sub-nets in the Designer: a selection grouped into a sub-net file, entered, edited and left by
// the breadcrumb, parameters exposed and taken back, nets inserted as blocks, feedback loops kept
// whole. Runs are checked against plain OpenCV, files and undo against the net's own text.

#include <QApplication>
#include <QContextMenuEvent>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>
#include <algorithm>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
#include "PropertyWidget.h"
#include "RunController.h"
#include "ViewerWidget.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerSubNetsGui : public DesignerFixture {
  Q_OBJECT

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
  // Sub-nets 1: gray and threshold chosen with the rubber band and grouped; the inner file has
  // them with a Net/Input and two Net/Outputs, the run gives the same pixels, undo the same text.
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

  // Entering a sub-net after the outer net ran: its blocks hold what they computed in that
  // run (the threshold's mask is cv::threshold(97) of the gray fruits) and show it in the
  // viewer at a click, before the level runs on its own.
  // Run in an engine process, the values come from it a moment after the level is shown.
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
    QTRY_COMPARE_WITH_TIMEOUT(differing(imageAt(thr, "image"), ref), 0, 5000);
    QVERIFY(w_->net()->block(thr)->isDirty());  // its own run computes it again
    key(Qt::Key_F);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, portAt(thr, false, "image"));
    settle();
    QVERIFY2(w_->viewer()->title().startsWith("threshold.image"), qPrintable(w_->viewer()->title()));
    cv::Mat rgb;
    cv::cvtColor(ref, rgb, cv::COLOR_GRAY2RGB);
    QCOMPARE(differingRows(w_->viewer()->image(), rgb), 0);
  }

  // A Net/ForEach is entered like a sub-net: the level is its sub-net, whose blocks show what
  // they computed for the last element they ran in the outer net's run.
  void forEachIsEnteredLikeASubNet() {
    QVERIFY(w_->openFile(INET_SOURCE_DIR "/nets/calibrate-camera.inet", true));
    QVERIFY(run());
    QCOMPARE(w_->runner()->lastResult().status, RunStatus::Done);
    QCOMPARE(w_->net()->blockByName("calibrate")->output("views-used").describe(), std::string("13"));
    QVERIFY(w_->enterSubNet(w_->net()->blockByName("boards")->id()));
    QVERIFY(w_->net()->blockByName("board"));
    QTRY_COMPARE_WITH_TIMEOUT(w_->net()->blockByName("board")->output("corners").describe(), std::string("54 points"), 5000);
    QVERIFY(w_->leaveTo(0));
    QVERIFY(w_->net()->blockByName("boards"));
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

INET_GUI_TEST_CLASS(DesignerSubNetsGui)
#include "TestDesignerSubNets.moc"
