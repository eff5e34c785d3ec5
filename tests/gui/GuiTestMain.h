#pragma once
// The main() of every GUI test program (the library inet_gui_test_main): it runs any number of
// QTest classes in one executable, so that a program's areas need one link, not one each.
//
//   class EventLogGui : public QObject { Q_OBJECT private slots: void capDropsTheOldest(); ... };
//   INET_GUI_TEST_CLASS(EventLogGui)
//
// A program takes QTest's options and function names, whichever class they belong to:
//   prog                       runs every class
//   prog capDropsTheOldest     runs that function (with its class's initTestCase, init, ...)
//   prog -functions            lists every test function, one "name()" a line, as QTest does
//   prog -serial-functions     lists only the functions tagged INET_RUN_SERIAL
// The build lists the functions this way and makes one ctest test of each (cmake/InetQtTests.cmake).

#include <QMetaObject>
#include <QObject>
#include <memory>

/// Tags a test function that must run alone, not beside other tests on the cores (it measures
/// the event loop's gaps): `INET_RUN_SERIAL void guiStaysResponsive();`. moc records the tag
/// (QMetaMethod::tag()); ctest gets RUN_SERIAL for it.
#ifndef Q_MOC_RUN
#define INET_RUN_SERIAL
#endif

namespace inet::designer::test {

/// Adds a QTest class to the program; `make` creates it once the application exists. Returns
/// true (for the static initialiser of INET_GUI_TEST_CLASS).
bool registerTestClass(const QMetaObject& meta, std::unique_ptr<QObject> (*make)());

}  // namespace inet::designer::test

/// Registers class T (a QObject whose private slots are QTest functions) with the program's main().
/// Write it at file scope, after the class and without a semicolon, as QTEST_MAIN.
#define INET_GUI_TEST_CLASS(T)                                                                  \
  namespace {                                                                                   \
  [[maybe_unused]] const bool inetRegistered##T = inet::designer::test::registerTestClass(      \
      T::staticMetaObject, []() -> std::unique_ptr<QObject> { return std::make_unique<T>(); }); \
  }
