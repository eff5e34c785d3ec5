#pragma once
// Shared by the Designer's QTest GUI tests.

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QSignalSpy>
#include <QString>
#include <QTest>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <cstdlib>
#include <memory>

#include "logicnet/Memory.h"
#include "logicnet/PluginManager.h"
#include "view3d/View3DPanel.h"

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

/// The start of a Designer GUI test program (initTestCase()): the application's names (its
/// settings), closing never asks to save, the plug-ins loaded, and freed memory kept for reuse
/// as the Designer's main() does.
inline void startDesignerTests() {
  keepFreedMemory();
  QApplication::setApplicationName("ImageNet Designer tests");
  QApplication::setOrganizationName("ImageNets");
  qApp->setProperty("inetQuitting", true);
  PluginManager::loadGlobalOnce();
}

/// Stops the run of window `w` (a MainWindow), closes it and lets it go (cleanup()).
template <class Window>
void closeWindow(std::unique_ptr<Window>& w) {
  if (!w) return;
  w->runner()->stop();
  w->close();
  w.reset();
}

/// Saves `picture` as NAME.png in the folder INET_GUI_SCREENSHOT_DIR names, when that is set
/// (pictures for a person to look at, and for the documentation).
inline void saveShot(const QImage& picture, const QString& name) {
  const char* dir = std::getenv("INET_GUI_SCREENSHOT_DIR");
  if (!dir || !*dir) return;
  QDir().mkpath(dir);
  picture.save(QString(dir) + "/" + name + ".png");
}
inline void shot(QWidget* w, const QString& name) { saveShot(View3DPanel::grabWithViews(w), name); }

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

/// Measures how late the GUI thread's event loop answers: a precise 10 ms timer whose largest
/// gap between two ticks is the worst latency a click or a repaint would have seen. Ticks
/// count only while `measuring` is true.
struct EventLoopGaps {
  QElapsedTimer clock;
  QTimer timer;
  qint64 last = 0, worst = 0, worstAt = 0;  // worstAt: when the largest gap ended, ns after the start
  int ticks = 0;
  bool measuring = true;
  EventLoopGaps() {
    timer.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      const qint64 now = clock.nsecsElapsed();
      if (measuring) {
        if (now - last > worst) worst = now - last, worstAt = now;
        ++ticks;
      }
      last = now;
    });
    clock.start();
    timer.start(10);
  }
  void stop() { timer.stop(); }
  double worstMs() const { return static_cast<double>(worst) / 1e6; }
  double worstAtMs() const { return static_cast<double>(worstAt) / 1e6; }
};

}  // namespace inet::designer::test
