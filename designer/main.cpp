// imagenet-designer [NET | --attach ADDRESS [--token-file FILE]] [--in-process] [--run] [--show NAME.PORT]... [--save NAME.PORT=FILE]...
//                   [--screenshot FILE] [--quit]

#include <QApplication>
#include <QCommandLineParser>
#include <QScreen>
#include <QThread>
#include <QFile>
#include <QTimer>
#include <QWindow>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "MainWindow.h"
#include "NetScene.h"
#include "NetView.h"
#include "ResultViews.h"
#include "ViewerWidget.h"
#include "RunController.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"
#include "logicnet/Types.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/Memory.h"
#include "logicnet/PluginManager.h"

using namespace inet::designer;

namespace {
// Calls `done` once, after the watched window's first expose has been handled (painted).
class QuitWhenExposed : public QObject {
 public:
  QuitWhenExposed(QObject* parent, std::function<void()> done) : QObject(parent), done_(std::move(done)) {}
  bool eventFilter(QObject* o, QEvent* e) override {
    if (done_ && e->type() == QEvent::Expose && static_cast<QWindow*>(o)->isExposed())
      QTimer::singleShot(0, parent(), std::exchange(done_, nullptr));
    return false;
  }

 private:
  std::function<void()> done_;
};
}  // namespace

int main(int argc, char** argv) {
  inet::keepFreedMemory();  // runs reuse their buffers instead of faulting in fresh pages
  inet::shareOpenCvThreads();  // OpenCV's loops run on the threads of the block that calls them
  QApplication app(argc, argv);
  QApplication::setApplicationName("ImageNet Designer");
  QApplication::setOrganizationName("ImageNets");
  QCommandLineParser cli;
  cli.setApplicationDescription("The ImageNet Designer: build, run and debug ImageNets nets.");
  cli.addHelpOption();
  cli.addPositionalArgument("net", "The .inet file to open.");
  QCommandLineOption run("run", "Run the net once it is open.");
  QCommandLineOption shot("screenshot", "Write a screenshot of the main window to FILE (after the run with --run).", "FILE");
  QCommandLineOption save("save", "After the run, write output NAME.PORT to FILE (as inet-run --save).", "NAME.PORT=FILE");
  QCommandLineOption showPort("show",
                              "After the run, show output NAME.PORT as a click on it would: in the viewer, and "
                              "point clouds, poses, cameras and robots in the 3D view too.",
                              "NAME.PORT");
  QCommandLineOption quit("quit", "Exit after the run and the screenshot.");
  QCommandLineOption attach("attach",
                            "Attach to the engine at ADDRESS (inet-run NET --serve ADDRESS) instead of opening a file: "
                            "its net is shown, and runs and edits go to it.",
                            "ADDRESS");
  QCommandLineOption tokenFile("token-file", "With --attach: the engine's token, the first line of FILE "
                                             "(also read from the environment variable INET_ENGINE_TOKEN).", "FILE");
  QCommandLineOption inProcess("in-process", "Run nets in the Designer's own process, not in an engine process of their "
                                            "own (Run > Run in a separate process; the setting is kept).");
  QCommandLineOption isolated("isolated", "Run nets in an engine process of their own, which a block that crashes takes "
                                         "down instead of the Designer (Run > Run in a separate process).");
  QCommandLineOption set("set",
                         "After opening the net, set parameter NAME.PARAM to VALUE (as inet-run --set), as an edit that "
                         "is not saved until File > Save; may be given several times.",
                         "NAME.PARAM=VALUE");
  cli.addOptions({run, shot, showPort, save, quit, attach, tokenFile, inProcess, isolated, set});
  cli.process(app);

  // Plug-ins the description cache knows load when the net needs them; the window comes up
  // with those, and the rest load on a thread of their own while it shows (the palette lists
  // them when they are in). A screenshot shows the whole palette: it waits for them all.
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  bool batch = cli.isSet(quit);
  if (cli.isSet(shot)) pm.loadDeferred();
  std::optional<inet::PluginManager::ListLoadedOnly> listLoadedOnly;
  listLoadedOnly.emplace();
  MainWindow w;
  if (cli.isSet(inProcess)) w.setIsolatedRuns(false);
  if (cli.isSet(isolated)) w.setIsolatedRuns(true);
  for (const auto& f : pm.failures())
    std::cerr << "imagenet-designer: plug-in " << f.path << " not loaded: " << f.error << "\n";
  app.setProperty("inetQuitting", batch);
  int exitCode = 0;
  if (cli.isSet(attach)) {
    QString token = qEnvironmentVariable("INET_ENGINE_TOKEN");
    if (cli.isSet(tokenFile)) {
      QFile f(cli.value(tokenFile));
      if (!f.open(QIODevice::ReadOnly)) {
        std::cerr << "imagenet-designer: --token-file: cannot read " << cli.value(tokenFile).toStdString() << "\n";
        return 2;
      }
      token = QString::fromUtf8(f.readLine()).trimmed();
    }
    if (!w.attach(cli.value(attach), token, batch) && batch) return 2;
  } else if (!cli.positionalArguments().isEmpty() && !w.openFile(cli.positionalArguments().first(), batch)) {
    if (batch) return 2;
  }
  for (const QString& a : cli.values(set)) {
    const int eq = a.indexOf('='), dot = a.indexOf('.');
    const inet::Block* b = dot > 0 && eq > dot ? w.net()->blockByName(a.left(dot).toStdString()) : nullptr;
    const QString why = eq < 0 || dot < 0 || dot > eq ? QString("needs NAME.PARAM=VALUE")
                        : !b                         ? QString("no block named '%1' in the net").arg(a.left(dot))
                                                     : w.setParam(b->id(), a.mid(dot + 1, eq - dot - 1), a.mid(eq + 1));
    if (why.isEmpty()) continue;
    std::cerr << "imagenet-designer: --set " << a.toStdString() << ": " << why.toStdString() << "\n";
    if (batch) return 2;
  }
  w.show();
  listLoadedOnly.reset();
  std::unique_ptr<QThread> loader;
  if (pm.hasDeferred() && !batch) {
    loader.reset(QThread::create([&pm] { pm.loadDeferred(); }));
    QObject::connect(loader.get(), &QThread::finished, &w, [&w] { w.pluginsLoaded(); });
    loader->start(QThread::LowPriority);
  }

  auto finish = [&] {
    for (const QString& s : cli.values(showPort)) {
      int dot = s.indexOf('.');
      inet::Block* b = dot > 0 ? w.net()->blockByName(s.left(dot).toStdString()) : nullptr;
      if (!b || b->outputIndex(s.mid(dot + 1).toStdString()) < 0) {
        std::cerr << "imagenet-designer: --show: no output " << s.toStdString() << " (NAME.PORT)\n";
        exitCode = 2;
        continue;
      }
      w.showPort(b->id(), s.mid(dot + 1), true);
      // Say how it is shown, for scripts and for the terminal.
      static const char* pages[] = {"message", "image", "histogram", "number", "table", "text"};
      for (ViewerWidget* v : w.results()->viewers())
        if (v->what() == s)
          std::cout << "imagenet-designer: " << s.toStdString() << " shown as " << pages[static_cast<int>(v->page())] << ": "
                    << b->output(s.mid(dot + 1).toStdString()).describe() << "\n";
    }
    if (cli.isSet(showPort) && !w.results()->view3D()->layerKeys().isEmpty()) w.results()->view3D()->view()->fitView();
    for (const QString& s : cli.values(save)) {
      int eq = s.indexOf('=');
      int dot = s.indexOf('.');
      if (eq < 0 || dot < 0 || dot > eq) {
        std::cerr << "imagenet-designer: --save needs NAME.PORT=FILE\n";
        exitCode = 2;
        continue;
      }
      inet::Block* b = w.net()->blockByName(s.left(dot).toStdString());
      std::string port = s.mid(dot + 1, eq - dot - 1).toStdString();
      if (!b || b->outputIndex(port) < 0) {
        std::cerr << "imagenet-designer: --save: no output " << s.left(eq).toStdString() << "\n";
        exitCode = 2;
        continue;
      }
      std::string warning, err = inet::writeValue(b->output(port), s.mid(eq + 1).toStdString(), warning);
      if (!err.empty()) {
        std::cerr << "imagenet-designer: --save " << s.toStdString() << ": " << err << "\n";
        exitCode = 1;
      }
    }
    if (cli.isSet(shot)) {
      for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();  // shown values drawn
      if (!View3DPanel::grabWithViews(&w).save(cli.value(shot))) {
        std::cerr << "imagenet-designer: cannot write the screenshot " << cli.value(shot).toStdString() << "\n";
        exitCode = 1;
      }
    }
    if (batch) {
      w.close();
      app.exit(exitCode);
    }
  };
  if (cli.isSet(run)) {
    QObject::connect(&w, &MainWindow::runFinished, &app, [&] {
      if (w.runner()->lastResult().status != inet::RunStatus::Done) exitCode = 1;
      QTimer::singleShot(300, &app, finish);
    });
    QTimer::singleShot(200, &w, [&] {
      if (w.isAttached())  // the engine sends the values of the ports shown: shown before the run
        for (const QString& s : cli.values(showPort)) {
          const int dot = s.indexOf('.');
          if (inet::Block* b = dot > 0 ? w.net()->blockByName(s.left(dot).toStdString()) : nullptr) w.showPort(b->id(), s.mid(dot + 1));
        }
      if (w.runNet()) return;
      // The net has problems (the event log has them): nothing ran.
      for (const inet::Problem& p : w.net()->validate()) std::cerr << "imagenet-designer: not run: " << p.text << "\n";
      exitCode = 1;
      QTimer::singleShot(300, &app, finish);
    });
  } else if (cli.isSet(shot)) {
    QTimer::singleShot(500, &app, finish);  // (the docks settle before the picture is taken)
  } else if (batch) {
    // Done once the window is on the screen and painted: the first expose comes from the
    // display server; the finish is queued behind its painting.
    if (w.windowHandle() && w.windowHandle()->isExposed())
      QTimer::singleShot(0, &app, finish);
    else
      w.windowHandle()->installEventFilter(new QuitWhenExposed(&app, finish));
  }
  // Work left unsaved by a Designer that did not close cleanly (never in batch runs).
  if (!batch && !cli.isSet(run) && !cli.isSet(shot)) QTimer::singleShot(0, &w, [&] { w.offerRestore(); });
  int rc = app.exec();
  if (loader) loader->wait();  // (a plug-in being loaded cannot be stopped half-way)
  return rc ? rc : exitCode;
}
