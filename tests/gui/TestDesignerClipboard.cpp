// The Designer's clipboard: copy, cut, paste, duplicate and delete on the canvas, with the links
// between the blocks chosen, whole feedback loops, and texts that are no net. The pasted nets are
// checked against their own file format and, run, against plain OpenCV.

#include <QApplication>
#include <QClipboard>
#include <QMimeData>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "DesignerFixture.h"
#include "GuiTestMain.h"
#include "NetScene.h"
#include "NetView.h"
#include "RunController.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::designer;
using namespace inet::designer::test;

class DesignerClipboardGui : public DesignerFixture {
  Q_OBJECT

 private slots:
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
};

INET_GUI_TEST_CLASS(DesignerClipboardGui)
#include "TestDesignerClipboard.moc"
