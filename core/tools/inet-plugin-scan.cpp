// inet-plugin-scan FILE: loads one plug-in in a process of its own and describes it, for
// PluginManager (core/src/PluginScan.cpp): a plug-in that crashes, ends the process or hangs
// while it loads takes this process down, not the program that looks for plug-ins.
//
// The description goes to descriptor 3 as one JSON object (name, version, description, loaded,
// error, blocks, types, strategies); what the plug-in writes goes where this process's output
// goes. Exit codes: 0 described (loaded or not), 2 usage error.

#include <csignal>
#include <cstdlib>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <string>

#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"

namespace {
QJsonArray toJson(const std::vector<std::string>& v) {
  QJsonArray a;
  for (const auto& s : v) a.append(QString::fromStdString(s));
  return a;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: inet-plugin-scan FILE (the description goes to descriptor 3)\n");
    return 2;
  }
  // A plug-in that crashes ends this process with its signal (no handler of a sanitizer runtime
  // turns it into an exit code), and one that calls exit() ends it with its code: nothing runs
  // after it (no leak report, no destructor of a half-loaded plug-in).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
  ::on_exit([](int status, void*) { ::_exit(status); }, nullptr);
  inet::PluginManager pm(inet::BlockRegistry::global());
  const inet::PluginRecord& r = pm.load(argv[1]);
  QJsonObject o;
  o.insert("name", QString::fromStdString(r.name));
  o.insert("version", QString::fromStdString(r.version));
  o.insert("description", QString::fromStdString(r.description));
  o.insert("loaded", r.loaded);
  o.insert("error", QString::fromStdString(r.error));
  o.insert("blocks", toJson(r.blocks));
  o.insert("types", toJson(r.types));
  o.insert("strategies", toJson(r.strategies));
  const QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Compact);
  for (qsizetype done = 0; done < text.size();) {
    const ssize_t n = ::write(3, text.constData() + done, static_cast<std::size_t>(text.size() - done));
    if (n <= 0) return 3;
    done += n;
  }
  ::close(3);
  // The plug-in's own static objects are not destroyed: a plug-in that crashes at its end
  // says nothing about how it loads.
  std::fflush(nullptr);
  ::_exit(0);
}
