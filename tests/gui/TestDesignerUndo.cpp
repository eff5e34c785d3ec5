// Undo and redo in the Designer: each step changes only what its edit changed. A block deleted
// and brought back is the very block it was, results and all; the blocks the step did not touch
// keep their results and stay up to date; the canvas builds no item again; a feedback rule, an
// exposed parameter and a parameter set back to its default come back exactly.

#include <QTest>
#include <QUndoStack>
#include <map>
#include <opencv2/imgproc.hpp>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerUndoGui : public DesignerFixture {
  Q_OBJECT

 private slots:
  void undoOfADeleteBringsTheBlockBack() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    QVERIFY(run());
    Net& n = *w_->net();
    const std::string text = saveNetToString(n);
    const int gray = n.blockByName("gray")->id(), load = n.blockByName("load")->id();
    const Block* grayBlock = n.block(gray);
    const void* grayResult = grayBlock->outputValues()[0].identity();
    const void* loadResult = n.block(load)->outputValues()[0].identity();
    NetScene* scene = w_->scene();
    const std::size_t built = scene->itemsBuilt();

    clickBlock(gray);
    key(Qt::Key_Delete);
    QVERIFY(!n.block(gray));
    QCOMPARE(n.links().size(), std::size_t(1));  // threshold -> count only
    key(Qt::Key_Z, Qt::ControlModifier);
    // The same object, with the result it computed; the net as it was, link for link.
    QCOMPARE(n.block(gray), grayBlock);
    QCOMPARE(n.block(gray)->outputValues()[0].identity(), grayResult);
    QCOMPARE(saveNetToString(n), text);
    QVERIFY(!n.block(load)->isDirty());
    QCOMPARE(n.block(load)->outputValues()[0].identity(), loadResult);
    QVERIFY(scene->blockItem(gray) && scene->linkItem(gray, "image"));
    QCOMPARE(scene->itemsBuilt(), built + 1);  // the block's item only
    // Redo deletes it again; undo once more, then the run gives the same pixels as OpenCV.
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!n.block(gray));
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(run());
    cv::Mat want;
    cv::cvtColor(n.block(load)->output("image").get<cv::Mat>(), want, cv::COLOR_BGR2GRAY);
    QCOMPARE(cv::norm(n.block(gray)->output("image").get<cv::Mat>(), want, cv::NORM_INF), 0.0);
  }

  void undoPutsParametersRulesAndExposuresBackExactly() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    Net& n = *w_->net();
    const int thr = n.blockByName("threshold")->id();
    const std::string text = saveNetToString(n);
    const int steps = w_->undoStack()->count();
    // A parameter never set (its default, not written to the file), then set.
    QVERIFY(!n.block(thr)->isParamSet("max"));
    QCOMPARE(w_->setParam(thr, "max", "200"), QString());
    // A rule and an exposed parameter, each one edit.
    FeedbackRule rule;
    rule.block = thr;
    rule.params = {{"value", 0, 255, 1, {}, 0}};
    rule.objective = Objective::Minimize;
    rule.maxIterations = 300;
    QVERIFY(w_->edit("Add a rule", -1, [&] { QCOMPARE(n.setFeedback(rule), std::string()); }));
    QVERIFY(w_->edit("Expose", -1, [&] { QCOMPARE(n.exposeParam({thr, "value", "level"}), std::string()); }));
    QVERIFY(w_->edit("Rename", -1, [&] { n.renameBlock(thr, "binary"); }));
    QCOMPARE(w_->undoStack()->count(), steps + 4);
    for (int k = 0; k < 4; ++k) key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(saveNetToString(n), text);  // "max" left out again, no rule, nothing exposed, the old name
    QVERIFY(!n.block(thr)->isParamSet("max"));
    for (int k = 0; k < 4; ++k) key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(n.block(thr)->name(), std::string("binary"));
    QVERIFY(n.feedback(thr) && *n.feedback(thr) == rule);
    QCOMPARE(n.exposedParams().size(), std::size_t(1));
    QCOMPARE(n.block(thr)->param<double>("max"), 200.0);
  }

  void aFailedEditLeavesNoTrace() {
    QTemporaryDir dir;
    QVERIFY(w_->openFile(writeFile(dir, "chain.inet", chainNet()), true));
    Net& n = *w_->net();
    const std::string text = saveNetToString(n);
    const int steps = w_->undoStack()->count();
    // Half done, then it throws: what it did is taken back, and no step is recorded.
    bool threw = false;
    try {
      w_->edit("Half an edit", -1, [&] {
        n.removeBlock(n.blockByName("gray")->id());
        n.setPosition(n.blockByName("load")->id(), 500, 500);
        throw Error("refused half-way");
      });
    } catch (const Error&) {
      threw = true;
    }
    QVERIFY(threw);
    QCOMPARE(saveNetToString(n), text);
    QCOMPARE(w_->undoStack()->count(), steps);
  }
};

INET_GUI_TEST_CLASS(DesignerUndoGui)
#include "TestDesignerUndo.moc"
