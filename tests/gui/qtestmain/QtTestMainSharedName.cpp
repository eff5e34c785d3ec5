// Two QTest classes with a test function of the same name: their ctest tests would have one
// name, so the program refuses to list them (check-qtest-main.sh).

#include <QTest>

#include "GuiTestMain.h"

class FirstTests : public QObject {
  Q_OBJECT
 private slots:
  void sameName() { QVERIFY(true); }
};

class SecondTests : public QObject {
  Q_OBJECT
 private slots:
  void sameName() { QVERIFY(true); }
};

INET_GUI_TEST_CLASS(FirstTests)
INET_GUI_TEST_CLASS(SecondTests)
#include "QtTestMainSharedName.moc"
