// inet_start_baseline: the floor of the Designer's start-up, a Qt Widgets program that shows an
// empty main window of the Designer's size and quits as soon as the window has been exposed and
// painted, as `imagenet-designer NET --quit` does. Timed as a whole process beside the Designer by
// tests/bench/perfpage.py.
#include <QApplication>
#include <QEvent>
#include <QMainWindow>
#include <QTimer>
#include <QWindow>

namespace {
// Quits once the window is on the screen: the first expose arrives from the X server
// asynchronously; the quit is queued so that the window paints before the program ends.
class QuitWhenExposed : public QObject {
 public:
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::Expose && static_cast<QWindow*>(o)->isExposed())
      QTimer::singleShot(0, qApp, &QCoreApplication::quit);
    return false;
  }
};
}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QMainWindow w;
  w.resize(1400, 900);
  QuitWhenExposed quitter;
  w.winId();  // makes the native window, so that the filter sees its first expose
  w.windowHandle()->installEventFilter(&quitter);
  w.show();
  return app.exec();
}
