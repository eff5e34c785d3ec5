// imagenet-designer [NET] [--run] [--show NAME.PORT]... [--save NAME.PORT=FILE]... [--screenshot FILE] [--quit]

#include <QApplication>
#include <QCommandLineParser>
#include <QScreen>
#include <QTimer>
#include <iostream>

#include "MainWindow.h"
#include "NetScene.h"
#include "NetView.h"
#include "ResultViews.h"
#include "ViewerWidget.h"
#include "RunController.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"
#include "logicnet/Types.h"
#include "logicnet/Memory.h"
#include "logicnet/PluginManager.h"

using namespace inet::designer;

int main(int argc, char** argv) {
  inet::keepFreedMemory();  // runs reuse their buffers instead of faulting in fresh pages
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
  cli.addOptions({run, shot, showPort, save, quit});
  cli.process(app);

  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  MainWindow w;
  for (const auto& f : pm.failures())
    std::cerr << "imagenet-designer: plug-in " << f.path << " not loaded: " << f.error << "\n";
  bool batch = cli.isSet(quit);
  app.setProperty("inetQuitting", batch);
  int exitCode = 0;
  if (!cli.positionalArguments().isEmpty() && !w.openFile(cli.positionalArguments().first(), batch)) {
    if (batch) return 2;
  }
  w.show();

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
      if (w.runNet()) return;
      // The net has problems (the event log has them): nothing ran.
      for (const inet::Problem& p : w.net()->validate()) std::cerr << "imagenet-designer: not run: " << p.text << "\n";
      exitCode = 1;
      QTimer::singleShot(300, &app, finish);
    });
  } else if (cli.isSet(shot) || batch) {
    QTimer::singleShot(500, &app, finish);
  }
  // Work left unsaved by a Designer that did not close cleanly (never in batch runs).
  if (!batch && !cli.isSet(run) && !cli.isSet(shot)) QTimer::singleShot(0, &w, [&] { w.offerRestore(); });
  int rc = app.exec();
  return rc ? rc : exitCode;
}
