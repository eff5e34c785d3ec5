// The Designer's event log widget, driven as a user drives it (the filter combo boxes, typing in
// the text filter, mouse clicks on rows, on column headers and on the Clear button). Every
// count is checked against the list of messages the test appended, counted on its own; the
// count diagram by the pixel heights of its bars in a grab() of the widget.

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QHelpEvent>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTime>
#include <QToolTip>
#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "GuiTestMain.h"
#include "EventLogWidget.h"
#include "GuiTestSupport.h"
#include "logicnet/Events.h"

using namespace inet;
using namespace inet::designer;
using inet::designer::test::shot;

namespace {

struct Message {
  int level;
  int blockId;
  QString block;
  QString text;
};

const char* const kNames[] = {"Camera", "Threshold", "Blobs", "Measure", "Writer", "Canny", "Stereo"};

/// A fixed mix of messages: every level, 7 blocks and the net itself (-1), texts with words the
/// text filter looks for.
std::vector<Message> mix(int n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::vector<Message> out;
  for (int i = 0; i < n; ++i) {
    const int level = static_cast<int>(rng() % 4);
    const int id = static_cast<int>(rng() % 8) - 1;
    const QString name = id < 0 ? QString() : QString(kNames[id]);
    const QString word = (rng() % 3 == 0) ? "frame" : (rng() % 2 ? "Cache" : "step");
    out.push_back({level, id, name, QString("%1 %2 number %3").arg(word).arg(i % 13).arg(i)});
  }
  return out;
}

void feed(EventLogWidget& log, const std::vector<Message>& ms) {
  for (const Message& m : ms) log.append(m.level, m.blockId, m.block, m.text);
}

/// The rows the table does not hide, counted on the table itself.
int shownRows(const QTableWidget* t) {
  int n = 0;
  for (int r = 0; r < t->rowCount(); ++r) n += t->isRowHidden(r) ? 0 : 1;
  return n;
}

int levelOfText(const QString& s) {
  for (int l = 0; l <= 3; ++l)
    if (s == toString(static_cast<LogLevel>(l))) return l;
  return -1;
}

/// Pixels of a colour near `want` (each channel within `tol`) inside `r` of `img`.
int pixelsNear(const QImage& img, const QRect& r, const QColor& want, int tol) {
  int n = 0;
  for (int y = std::max(0, r.top()); y <= std::min(img.height() - 1, r.bottom()); ++y)
    for (int x = std::max(0, r.left()); x <= std::min(img.width() - 1, r.right()); ++x) {
      const QColor c = img.pixelColor(x, y);
      n += (std::abs(c.red() - want.red()) <= tol && std::abs(c.green() - want.green()) <= tol &&
            std::abs(c.blue() - want.blue()) <= tol)
               ? 1
               : 0;
    }
  return n;
}

}  // namespace

class EventLogGui : public QObject {
  Q_OBJECT

 private slots:
  void levelFilterHidesExactlyTheRightRows() {
    EventLogWidget log;
    const auto ms = mix(400);
    feed(log, ms);
    QCOMPARE(log.table()->rowCount(), 400);
    // The choices of the combo box as a user picks them, each applied at once.
    const int minimum[] = {0, 1, 2, 3};
    for (int choice = 0; choice < 4; ++choice) {
      log.levelFilterBox()->setCurrentIndex(choice);
      const int want = static_cast<int>(std::count_if(ms.begin(), ms.end(), [&](const Message& m) { return m.level >= minimum[choice]; }));
      QCOMPARE(shownRows(log.table()), want);
      QCOMPARE(log.visibleRows(), want);
      QCOMPARE(log.table()->rowCount(), 400);  // hidden, not removed
      for (int r = 0; r < 400; ++r) {
        const int level = levelOfText(log.table()->item(r, 1)->text());
        QCOMPARE(level, ms[static_cast<std::size_t>(r)].level);
        QCOMPARE(log.table()->isRowHidden(r), level < minimum[choice]);
      }
    }
    // The filter also applies to the messages that come later.
    log.setLevelFilter(EventLogWidget::ErrorsOnly);
    log.append(1, 2, "Blobs", "later info");
    log.append(3, 2, "Blobs", "later error");
    // With rows hidden, new rows wait for the next turn of the event loop (counted at once).
    QCOMPARE(log.count(3), static_cast<long long>(std::count_if(ms.begin(), ms.end(), [](const Message& m) { return m.level == 3; })) + 1);
    QCOMPARE(log.table()->rowCount(), 400);
    QApplication::processEvents();
    QCOMPARE(log.table()->rowCount(), 402);
    QCOMPARE(log.table()->item(401, 3)->text(), QString("later error"));
    QVERIFY(log.table()->isRowHidden(400));
    QVERIFY(!log.table()->isRowHidden(401));
    QCOMPARE(log.levelFilterBox()->currentText(), QString("Errors only"));
  }

  void blockFilterListsEveryBlockAndHidesTheOthers() {
    EventLogWidget log;
    // Blocks 0..6 and the net; block 5 ("Canny") sends no message.
    auto ms = mix(300);
    ms.erase(std::remove_if(ms.begin(), ms.end(), [](const Message& m) { return m.blockId == 5; }), ms.end());
    feed(log, ms);
    QComboBox* box = log.blockFilterBox();
    std::map<int, int> per;
    for (const Message& m : ms) ++per[m.blockId];
    QCOMPARE(box->count(), 1 + static_cast<int>(per.size()));
    QCOMPARE(box->itemText(0), QString("all blocks"));
    QVERIFY(box->findData(5) < 0);
    for (const auto& [id, n] : per) {
      const int at = box->findData(id);
      QVERIFY2(at > 0, qPrintable(QString("no choice for block %1").arg(id)));
      QCOMPARE(box->itemText(at), id < 0 ? QString("net") : QString(kNames[id]));
      box->setCurrentIndex(at);
      QCOMPARE(shownRows(log.table()), n);
      for (int r = 0; r < log.table()->rowCount(); ++r)
        QCOMPARE(log.table()->isRowHidden(r), log.table()->item(r, 2)->data(Qt::UserRole).toInt() != id);
      QCOMPARE(log.blockCount(id), static_cast<long long>(n));
    }
    box->setCurrentIndex(0);
    QCOMPARE(shownRows(log.table()), static_cast<int>(ms.size()));
    // A block that speaks for the first time gets its choice.
    log.append(1, 5, "Canny", "first words");
    QCOMPARE(box->itemText(box->findData(5)), QString("Canny"));
    // A block known first by its id only gets its name once a message names it.
    log.append(1, 42, QString(), "nameless");
    QCOMPARE(box->itemText(box->findData(42)), QString("#42"));
    QCOMPARE(log.table()->item(log.table()->rowCount() - 1, 2)->text(), QString("#42"));
    log.append(1, 42, "Late", "named");
    QCOMPARE(box->itemText(box->findData(42)), QString("Late"));
  }

  void textFilterAndCombinedFilters() {
    EventLogWidget log;
    log.resize(900, 400);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const auto ms = mix(500);
    feed(log, ms);
    // Typed into the filter field, one key at a time; case does not matter.
    QLineEdit* edit = log.textFilterEdit();
    edit->setFocus();
    QTest::keyClicks(edit, "CACHE");
    const auto has = [](const Message& m, const QString& t) {
      return m.text.contains(t, Qt::CaseInsensitive) || m.block.contains(t, Qt::CaseInsensitive);
    };
    int want = static_cast<int>(std::count_if(ms.begin(), ms.end(), [&](const Message& m) { return has(m, "cache"); }));
    QVERIFY(want > 0 && want < 500);
    QCOMPARE(shownRows(log.table()), want);
    // The block column matches too: "blob" is in no message text, only in the block "Blobs".
    edit->clear();
    QTest::keyClicks(edit, "blob");
    want = static_cast<int>(std::count_if(ms.begin(), ms.end(), [](const Message& m) { return m.blockId == 2; }));
    QCOMPARE(shownRows(log.table()), want);
    // All three filters at once: warnings and errors of "Threshold" with "frame".
    edit->clear();
    QTest::keyClicks(edit, "frame");
    log.setLevelFilter(EventLogWidget::WarningsAndErrors);
    log.blockFilterBox()->setCurrentIndex(log.blockFilterBox()->findData(1));
    want = static_cast<int>(std::count_if(ms.begin(), ms.end(), [&](const Message& m) {
      return m.level >= 2 && m.blockId == 1 && has(m, "frame");
    }));
    QVERIFY(want > 0);
    QCOMPARE(shownRows(log.table()), want);
    QApplication::processEvents();
    shot(&log, "eventlog-filtered");
    for (int r = 0; r < 500; ++r) {
      const Message& m = ms[static_cast<std::size_t>(r)];
      QCOMPARE(log.table()->isRowHidden(r), !(m.level >= 2 && m.blockId == 1 && has(m, "frame")));
    }
    // Nothing matches: every row hidden; emptied: every row back.
    edit->clear();
    QTest::keyClicks(edit, "no such words");
    QCOMPARE(shownRows(log.table()), 0);
    edit->clear();
    log.setLevelFilter(EventLogWidget::All);
    log.setBlockFilter(EventLogWidget::allBlocks);
    QCOMPARE(shownRows(log.table()), 500);
    // No row hidden any more: a new message gets its row at once again.
    log.append(2, 3, "Measure", "right away");
    QCOMPARE(log.table()->rowCount(), 501);
    QCOMPARE(log.table()->item(500, 3)->text(), QString("right away"));
  }

  void countersAndTooltipEqualTheMessages() {
    EventLogWidget log;
    const auto ms = mix(1000, 11);
    feed(log, ms);
    long long want[4] = {};
    std::map<int, long long> per;
    for (const Message& m : ms) {
      ++want[m.level];
      ++per[m.blockId];
    }
    for (int l = 0; l < 4; ++l) QCOMPARE(log.count(l), want[l]);
    QCOMPARE(log.diagram()->count(0), want[1]);
    QCOMPARE(log.diagram()->count(1), want[2]);
    QCOMPARE(log.diagram()->count(2), want[3]);
    for (const auto& [id, n] : per) QCOMPARE(log.blockCount(id), n);
    // The five blocks with the most messages, most first.
    std::vector<std::pair<int, long long>> ranked(per.begin(), per.end());
    std::sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    ranked.resize(5);
    QCOMPARE(log.topBlocks(5), ranked);
    const QString tip = log.countsTooltip();
    QVERIFY2(tip.contains(QString("<b>%1</b> info").arg(want[1])), qPrintable(tip));
    QVERIFY(tip.contains(QString("<b>%1</b> warnings").arg(want[2])));
    QVERIFY(tip.contains(QString("<b>%1</b> errors").arg(want[3])));
    QVERIFY(tip.contains(QString("%1 debug").arg(want[0])));
    int at = -1;
    for (const auto& [id, n] : ranked) {
      const QString line = QString("<br>%1: %2").arg(id < 0 ? QString("net") : QString(kNames[id])).arg(n);
      const int here = static_cast<int>(tip.indexOf(line));
      QVERIFY2(here > at, qPrintable(line + " missing or out of order in " + tip));
      at = here;
    }
    QCOMPARE(static_cast<int>(tip.count("<br>")), 6);  // the heading and five blocks
    // The diagram shows that text as its tooltip.
    log.resize(900, 300);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const QPoint at2(log.diagram()->width() / 2, log.diagram()->height() / 2);
    QHelpEvent help(QEvent::ToolTip, at2, log.diagram()->mapToGlobal(at2));
    QApplication::sendEvent(log.diagram(), &help);
    QTRY_VERIFY(QToolTip::isVisible());
    QCOMPARE(QToolTip::text(), tip);
    QToolTip::hideText();
  }

  void diagramBarsAreProportional() {
    // The diagram in the filter bar, at its own size, and a taller one for finer steps.
    EventLogWidget log;
    log.resize(900, 300);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const int counts[3] = {60, 30, 15};  // info, warning, error
    for (int b = 0; b < 3; ++b)
      for (int i = 0; i < counts[b]; ++i) log.append(b + 1, b, kNames[b], "m");
    log.append(0, 0, "Camera", "debug: not drawn");
    LogCountDiagram tall;
    tall.setFixedSize(150, 200);
    tall.setCounts(60, 30, 15);
    tall.show();
    QVERIFY(QTest::qWaitForWindowExposed(&tall));
    for (LogCountDiagram* d : {log.diagram(), &tall}) {
      QCOMPARE(d->count(0), 60LL);
      QCOMPARE(d->count(1), 30LL);
      QCOMPARE(d->count(2), 15LL);
      const QImage img = d->grab().toImage().convertToFormat(QImage::Format_RGB32);
      QCOMPARE(img.size(), d->size());
      const int full = d->fullHeight();
      QVERIFY(full >= 10);
      int measured[3];
      for (int b = 0; b < 3; ++b) {
        const int x = d->barRect(b).center().x();
        measured[b] = pixelsNear(img, QRect(x, 0, 1, img.height()), LogCountDiagram::colour(b), 0);
        const double want = full * counts[b] / 60.0;
        QVERIFY2(std::abs(measured[b] - want) <= 1.0,
                 qPrintable(QString("bar %1: %2 px, want %3").arg(b).arg(measured[b]).arg(want)));
        QCOMPARE(measured[b], d->barRect(b).height());
      }
      qInfo("diagram %dx%d: bars %d %d %d px of %d", d->width(), d->height(), measured[0], measured[1], measured[2], full);
    }
    // A new message moves the bars at once: 60 errors make the error bar the full height.
    for (int i = 0; i < 45; ++i) log.append(3, 4, "Writer", "e");
    QCOMPARE(log.diagram()->count(2), 60LL);
    QApplication::processEvents();
    const QImage img = log.diagram()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    const int x = log.diagram()->barRect(2).center().x();
    QCOMPARE(pixelsNear(img, QRect(x, 0, 1, img.height()), LogCountDiagram::colour(2), 0), log.diagram()->fullHeight());
    // No message: no bar.
    log.clear();
    const QImage empty = log.diagram()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    for (int b = 0; b < 3; ++b) QCOMPARE(pixelsNear(empty, empty.rect(), LogCountDiagram::colour(b), 0), 0);
  }

  void rowClickEmitsTheBlockId() {
    EventLogWidget log;
    log.resize(900, 400);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const auto ms = mix(60, 3);
    feed(log, ms);
    QApplication::processEvents();  // the scroll to the newest row
    shot(&log, "eventlog");
    QSignalSpy spy(&log, &EventLogWidget::blockActivated);
    for (int r : {0, 7, 23, 41, 59}) {
      QTableWidgetItem* it = log.table()->item(r, 3);
      log.table()->scrollToItem(it);
      QApplication::processEvents();
      const QRect cell = log.table()->visualItemRect(it);
      QVERIFY2(log.table()->viewport()->rect().contains(cell.center()), qPrintable(QString("row %1 not in view").arg(r)));
      QTest::mouseClick(log.table()->viewport(), Qt::LeftButton, {}, cell.center());
      QCOMPARE(spy.count(), 1);
      QCOMPARE(spy.takeFirst().at(0).toInt(), ms[static_cast<std::size_t>(r)].blockId);
      QCOMPARE(log.table()->currentRow(), r);
    }
    // After filtering the rows move up: the click still reports the row under the mouse.
    log.setBlockFilter(3);
    int firstShown = -1;
    for (int r = 0; r < log.table()->rowCount() && firstShown < 0; ++r)
      if (!log.table()->isRowHidden(r)) firstShown = r;
    QVERIFY(firstShown >= 0);
    log.table()->scrollToTop();
    QApplication::processEvents();
    const QRect cell = log.table()->visualItemRect(log.table()->item(firstShown, 0));
    QTest::mouseClick(log.table()->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.takeFirst().at(0).toInt(), 3);
  }

  void capDropsTheOldest() {
    EventLogWidget log;
    QCOMPARE(log.maxRows(), 50000);
    log.setMaxRows(100);
    // Block 9 speaks only in the first 120 messages, which are all dropped.
    std::vector<Message> ms;
    for (int i = 0; i < 250; ++i) {
      const int id = i < 120 ? 9 : i % 4;
      ms.push_back({i % 4, id, id == 9 ? "Early" : kNames[id], QString("m%1").arg(i)});
    }
    feed(log, ms);
    QTableWidget* t = log.table();
    QCOMPARE(t->rowCount(), 100);
    for (int r = 0; r < 100; ++r) QCOMPARE(t->item(r, 3)->text(), QString("m%1").arg(150 + r));
    long long want[4] = {};
    std::map<int, long long> per;
    for (int i = 150; i < 250; ++i) {
      ++want[ms[static_cast<std::size_t>(i)].level];
      ++per[ms[static_cast<std::size_t>(i)].blockId];
    }
    for (int l = 0; l < 4; ++l) QCOMPARE(log.count(l), want[l]);
    QCOMPARE(log.blockCount(9), 0LL);
    QVERIFY(log.blockFilterBox()->findData(9) < 0);
    for (const auto& [id, n] : per) QCOMPARE(log.blockCount(id), n);
    QCOMPARE(log.diagram()->count(2), want[3]);
    // Sorted by level (a click on its header) the oldest message is still the one dropped.
    QHeaderView* h = t->horizontalHeader();
    QTest::mouseClick(h->viewport(), Qt::LeftButton, {}, QPoint(h->sectionViewportPosition(1) + h->sectionSize(1) / 2, h->height() / 2));
    for (int i = 250; i < 270; ++i) log.append(i % 4, 1, "Threshold", QString("m%1").arg(i));
    QCOMPARE(t->rowCount(), 100);
    std::vector<int> kept;
    for (int r = 0; r < 100; ++r) kept.push_back(t->item(r, 3)->text().mid(1).toInt());
    std::sort(kept.begin(), kept.end());
    for (int k = 0; k < 100; ++k) QCOMPARE(kept[static_cast<std::size_t>(k)], 170 + k);
    // A smaller cap drops at once.
    log.setMaxRows(10);
    QCOMPARE(t->rowCount(), 10);
    long long total = 0;
    for (int l = 0; l < 4; ++l) total += log.count(l);
    QCOMPARE(total, 10LL);
  }

  void largeCapDropsAHundredthAtOnce() {
    EventLogWidget log;
    log.setMaxRows(1000);
    log.setLevelFilter(EventLogWidget::WarningsAndErrors);
    const auto ms = mix(2500, 23);
    QTableWidget* t = log.table();
    for (std::size_t i = 0; i < ms.size(); ++i) {
      log.append(ms[i].level, ms[i].blockId, ms[i].block, ms[i].text);
      if (i % 97 == 0) QApplication::processEvents();  // bursts of 97 messages
      QVERIFY(t->rowCount() <= 1000);
    }
    log.flush();
    // Dropped 10 at a time: between 991 and 1000 rows, the newest ones, in order.
    const int rows = t->rowCount();
    QVERIFY2(rows >= 991, qPrintable(QString::number(rows)));
    const int firstKept = 2500 - rows;
    long long want[4] = {};
    std::map<int, long long> per;
    int shown = 0;
    for (int r = 0; r < rows; ++r) {
      const Message& m = ms[static_cast<std::size_t>(firstKept + r)];
      QCOMPARE(t->item(r, 3)->text(), m.text);
      QCOMPARE(t->isRowHidden(r), m.level < 2);  // the rows kept keep their filtering
      ++want[m.level];
      ++per[m.blockId];
      shown += m.level >= 2 ? 1 : 0;
    }
    for (int l = 0; l < 4; ++l) QCOMPARE(log.count(l), want[l]);
    for (const auto& [id, n] : per) QCOMPARE(log.blockCount(id), n);
    QCOMPARE(shownRows(t), shown);
    QCOMPARE(log.diagram()->count(0) + log.diagram()->count(1) + log.diagram()->count(2), want[1] + want[2] + want[3]);
  }

  void errorRowsRedWarningsOrange() {
    EventLogWidget log;
    log.resize(900, 300);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    log.append(1, 0, "Camera", "an information message of some length");
    log.append(2, 1, "Threshold", "a warning message of some length");
    log.append(3, 2, "Blobs", "an error message of some length");
    log.append(0, 2, "Blobs", "a debug message of some length");
    QTableWidget* t = log.table();
    const QColor red("#e53935"), orange("#fb8c00");
    for (int c = 0; c < 4; ++c) {
      QCOMPARE(t->item(2, c)->foreground().color(), red);
      QCOMPARE(t->item(1, c)->foreground().color(), orange);
      QCOMPARE(t->item(0, c)->foreground().style(), Qt::NoBrush);
      QCOMPARE(t->item(3, c)->foreground().style(), Qt::NoBrush);
    }
    // And on the screen: the text of the error row has red pixels, of the warning row orange
    // ones, the other rows neither.
    t->clearSelection();
    t->setCurrentItem(nullptr);
    QApplication::processEvents();
    const QImage img = t->viewport()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    const auto row = [&](int r) { return t->visualItemRect(t->item(r, 3)); };
    const int tol = 40;
    QVERIFY(pixelsNear(img, row(2), red, tol) > 20);
    QVERIFY(pixelsNear(img, row(1), orange, tol) > 20);
    QCOMPARE(pixelsNear(img, row(0), red, tol) + pixelsNear(img, row(0), orange, tol), 0);
    QCOMPARE(pixelsNear(img, row(3), red, tol) + pixelsNear(img, row(3), orange, tol), 0);
    QCOMPARE(pixelsNear(img, row(1), red, tol), 0);
    QCOMPARE(pixelsNear(img, row(2), orange, tol), 0);
  }

  void headerClickSortsAndTimeGoesBack() {
    EventLogWidget log;
    log.resize(900, 400);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const auto ms = mix(200, 5);
    feed(log, ms);
    QTableWidget* t = log.table();
    QHeaderView* h = t->horizontalHeader();
    const auto clickHeader = [&](int c) {
      QTest::mouseClick(h->viewport(), Qt::LeftButton, {}, QPoint(h->sectionViewportPosition(c) + h->sectionSize(c) / 2, h->height() / 2));
    };
    const auto numberOf = [&](int r) { return t->item(r, 3)->text().section(' ', -1).toInt(); };
    // Level, ascending: by level, and within a level in arrival order (a stable sort).
    clickHeader(1);
    for (int r = 1; r < 200; ++r) {
      const int a = levelOfText(t->item(r - 1, 1)->text()), b = levelOfText(t->item(r, 1)->text());
      QVERIFY(a < b || (a == b && numberOf(r - 1) < numberOf(r)));
    }
    // New messages go to their place in that order.
    log.append(2, 0, "Camera", "late warning number 1000");
    log.append(0, 0, "Camera", "late debug number 1001");
    QCOMPARE(t->rowCount(), 202);
    for (int r = 1; r < 202; ++r) {
      const int a = levelOfText(t->item(r - 1, 1)->text()), b = levelOfText(t->item(r, 1)->text());
      QVERIFY(a < b || (a == b && numberOf(r - 1) < numberOf(r)));
    }
    // Again: descending.
    clickHeader(1);
    for (int r = 1; r < 202; ++r)
      QVERIFY(levelOfText(t->item(r - 1, 1)->text()) >= levelOfText(t->item(r, 1)->text()));
    QCOMPARE(h->sortIndicatorSection(), 1);
    QCOMPARE(h->sortIndicatorOrder(), Qt::DescendingOrder);
    // Block: by name.
    clickHeader(2);
    for (int r = 1; r < 202; ++r) QVERIFY(t->item(r - 1, 2)->text().compare(t->item(r, 2)->text(), Qt::CaseInsensitive) <= 0);
    // Time: arrival order again, the two late ones last.
    clickHeader(0);
    for (int r = 0; r < 200; ++r) QCOMPARE(numberOf(r), r);
    QCOMPARE(numberOf(200), 1000);
    QCOMPARE(numberOf(201), 1001);
    // Filters still apply after sorting.
    clickHeader(1);
    log.setLevelFilter(EventLogWidget::ErrorsOnly);
    int errors = 0;
    for (const Message& m : ms) errors += m.level == 3 ? 1 : 0;
    QCOMPARE(shownRows(t), errors);
    for (int r = 0; r < t->rowCount(); ++r) QCOMPARE(t->isRowHidden(r), t->item(r, 1)->text() != "error");
  }

  void clearButtonEmptiesTheLog() {
    EventLogWidget log;
    log.resize(900, 300);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    feed(log, mix(120));
    log.setBlockFilter(2);
    QTest::mouseClick(log.clearButton(), Qt::LeftButton);
    QCOMPARE(log.table()->rowCount(), 0);
    for (int l = 0; l < 4; ++l) QCOMPARE(log.count(l), 0LL);
    for (int b = 0; b < 3; ++b) QCOMPARE(log.diagram()->count(b), 0LL);
    QVERIFY(log.topBlocks(5).empty());
    // The block chosen stays chosen (with no rows); the others are gone from the list.
    QCOMPARE(log.blockFilterBox()->count(), 2);
    QCOMPARE(log.blockFilter(), 2);
    log.append(1, 2, "Blobs", "after");
    log.append(1, 3, "Measure", "after");
    log.flush();
    QCOMPARE(log.table()->rowCount(), 2);
    QCOMPARE(shownRows(log.table()), 1);
    QCOMPARE(log.count(1), 2LL);
    QCOMPARE(log.blockFilterBox()->count(), 3);
  }

  void timeStampedOnArrival() {
    EventLogWidget log;
    const QTime before = QTime::currentTime();
    log.append(1, 0, "Camera", "now");
    const QTime after = QTime::currentTime();
    const QString s = log.table()->item(0, 0)->text();
    QVERIFY2(QRegularExpression("^\\d\\d:\\d\\d:\\d\\d\\.\\d\\d\\d$").match(s).hasMatch(), qPrintable(s));
    const QTime t = QTime::fromString(s, "hh:mm:ss.zzz");
    QVERIFY(t.isValid());
    if (before <= after) QVERIFY2(before.msecsTo(t) >= 0 && t.msecsTo(after) >= 0, qPrintable(before.toString("hh:mm:ss.zzz") + " " + s));
    QTest::qWait(20);
    log.append(1, 0, "Camera", "later");
    const QTime t2 = QTime::fromString(log.table()->item(1, 0)->text(), "hh:mm:ss.zzz");
    if (t2 > t) QVERIFY(t.msecsTo(t2) >= 20);
    QCOMPARE(log.table()->horizontalHeaderItem(0)->text(), QString("Time"));
    QCOMPARE(log.table()->horizontalHeaderItem(1)->text(), QString("Level"));
    QCOMPARE(log.table()->horizontalHeaderItem(2)->text(), QString("Block"));
    QCOMPARE(log.table()->horizontalHeaderItem(3)->text(), QString("Message"));
    QCOMPARE(log.table()->item(0, 2)->data(Qt::UserRole).toInt(), 0);
  }

  void levelsOutOfRangeAreClamped() {
    EventLogWidget log;
    log.append(7, 1, "Threshold", "above error");
    log.append(-3, 1, "Threshold", "below debug");
    log.append(1, -8, QString(), "odd id");
    QCOMPARE(log.table()->item(0, 1)->text(), QString("error"));
    QCOMPARE(log.table()->item(1, 1)->text(), QString("debug"));
    QCOMPARE(log.table()->item(2, 2)->data(Qt::UserRole).toInt(), -1);
    QCOMPARE(log.count(3), 1LL);
    QCOMPARE(log.count(0), 1LL);
    QCOMPARE(log.count(1), 1LL);
    QCOMPARE(log.count(9), 0LL);
    QCOMPARE(log.count(-1), 0LL);
    log.setMaxRows(0);
    QCOMPARE(log.maxRows(), 1);
    QCOMPARE(log.table()->rowCount(), 1);
    QCOMPARE(log.table()->item(0, 3)->text(), QString("odd id"));
  }

  void tenThousandMessages() {
    EventLogWidget log;
    log.resize(900, 400);
    log.show();
    QVERIFY(QTest::qWaitForWindowExposed(&log));
    const auto ms = mix(10000, 13);
    long long want[4] = {};
    for (const Message& m : ms) ++want[m.level];
    QElapsedTimer timer;
    timer.start();
    feed(log, ms);
    const double appendMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    QApplication::processEvents();
    const double withPaintMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    QCOMPARE(log.table()->rowCount(), 10000);
    for (int l = 0; l < 4; ++l) QCOMPARE(log.count(l), want[l]);
    for (int r = 0; r < 10000; r += 997) QCOMPARE(log.table()->item(r, 3)->text(), ms[static_cast<std::size_t>(r)].text);
    timer.restart();
    log.setLevelFilter(EventLogWidget::WarningsAndErrors);
    const double filterMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    QCOMPARE(shownRows(log.table()), static_cast<int>(want[2] + want[3]));
    timer.restart();
    log.setLevelFilter(EventLogWidget::All);
    const double unfilterMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    QCOMPARE(shownRows(log.table()), 10000);
    // 10 000 more at the cap, every append drops the oldest row: first without a filter,
    // then 10 000 more with one.
    log.setMaxRows(10000);
    const auto first = mix(10000, 19);
    timer.restart();
    feed(log, first);
    const double cappedMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    // Dropped 100 at a time: 9901..10000 rows, the newest.
    QVERIFY(log.table()->rowCount() >= 9901 && log.table()->rowCount() <= 10000);
    QCOMPARE(log.table()->item(0, 3)->text(), first[static_cast<std::size_t>(10000 - log.table()->rowCount())].text);
    log.setLevelFilter(EventLogWidget::ErrorsOnly);
    const auto more = mix(10000, 17);
    timer.restart();
    feed(log, more);
    log.flush();
    const double cappedFilteredMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    const int rows = log.table()->rowCount();
    QVERIFY(rows >= 9901 && rows <= 10000);
    long long errors = 0;
    for (std::size_t i = 10000 - static_cast<std::size_t>(rows); i < more.size(); ++i) errors += more[i].level == 3 ? 1 : 0;
    QCOMPARE(log.count(3), errors);
    QCOMPARE(shownRows(log.table()), static_cast<int>(errors));
    QCOMPARE(log.table()->item(0, 3)->text(), more[static_cast<std::size_t>(10000 - rows)].text);
    timer.restart();
    log.clear();
    const double clearMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    // 10 000 into an empty log with that filter on (no cap reached).
    log.setMaxRows(50000);
    timer.restart();
    for (std::size_t i = 0; i < more.size(); ++i) {
      log.append(more[i].level, more[i].blockId, more[i].block, more[i].text);
      if (i % 100 == 99) QApplication::processEvents();  // bursts of 100 messages
    }
    log.flush();
    const double filteredMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    const long long allErrors = std::count_if(more.begin(), more.end(), [](const Message& m) { return m.level == 3; });
    QCOMPARE(log.table()->rowCount(), 10000);
    QCOMPARE(log.count(3), allErrors);
    QCOMPARE(shownRows(log.table()), static_cast<int>(allErrors));
    qInfo("10000 appends %.1f ms (%.1f with the repaint), filter %.1f ms, unfilter %.1f ms, "
          "10000 appends at the cap %.1f ms, with a filter %.1f ms, clear %.1f ms, "
          "10000 appends with a filter in bursts of 100 %.1f ms",
          appendMs, withPaintMs, filterMs, unfilterMs, cappedMs, cappedFilteredMs, clearMs, filteredMs);
  }
};

INET_GUI_TEST_CLASS(EventLogGui)
#include "TestEventLog.moc"
