#pragma once
// Shared by the Designer's QTest GUI tests.

#include <QSignalSpy>
#include <QString>
#include <QTest>
#include <QWidget>

namespace inet::designer::test {

/// The visible child `name` of type T of `parent` (the property dock's editors). Editors made by
/// an edit are shown by a queued event, so this waits for one (up to 2 s) rather than looking once.
template <class T>
T* visibleChild(const QWidget* parent, const QString& name) {
  for (int i = 0; i < 200; ++i) {
    for (T* c : parent->findChildren<T*>(name))
      if (c->isVisible()) return c;
    QTest::qWait(10);
  }
  return nullptr;
}

/// Shows `w` and waits until it is on the screen and active (keyboard events go to it).
inline bool showAndActivate(QWidget* w) {
  w->show();
  if (!QTest::qWaitForWindowExposed(w)) return false;
  w->activateWindow();
  return QTest::qWaitForWindowActive(w);
}

/// Presses F5 in `w` (a MainWindow) and waits for the end of the run; false after 60 s.
template <class Window>
bool runAndWait(Window* w) {
  QSignalSpy done(w, &Window::runFinished);
  QTest::keyClick(w, Qt::Key_F5);
  return done.wait(60000);
}

}  // namespace inet::designer::test
