// Two QTest classes in one program on inet_gui_test_main, for check-qtest-main.sh: what the
// program lists, runs and refuses is what the GUI tests' ctest discovery relies on.

#include <QTest>

#include "GuiTestMain.h"

/// Registered first, sorted after AlphaTests: a full run goes by class name.
class BetaTests : public QObject {
  Q_OBJECT
 private slots:
  void betaAdds() { QCOMPARE(2 + 3, 5); }
  void betaFails() { QCOMPARE(2 + 2, 5); }  // the failure a full run must report
};

class AlphaTests : public QObject {
  Q_OBJECT
  void notATest() {}  // private, but no slot
 public slots:
  void notATestEither() {}  // a slot, but public
 private slots:
  void init() {}  // the fixture's slots are no test functions
  void alphaCounts() { QCOMPARE(QString("abc").size(), 3); }
  INET_RUN_SERIAL void alphaMeasures() { QVERIFY(QString("x").startsWith('x')); }
  void alphaData_data() {}
};

INET_GUI_TEST_CLASS(BetaTests)
INET_GUI_TEST_CLASS(AlphaTests)
#include "QtTestMainClasses.moc"
