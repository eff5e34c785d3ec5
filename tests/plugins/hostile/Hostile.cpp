// Plug-ins that take their process down while they load, each its own way (HOSTILE_HOW: crash,
// exit, hang). PluginManager describes plug-ins in a process of their own: the program that
// looks for them must survive each, say which and why, and load every other.
#include <QObject>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "logicnet/PluginManager.h"

namespace {
class Never : public inet::Block {
 public:
  static inet::BlockInfo describe() { return inet::BlockInfo("Hostile/Never", "Never registered."); }
  void process(inet::ProcessContext&) override {}
};

// (Not instrumented: a sanitizer would report the store itself and exit instead of the signal.)
__attribute__((no_sanitize("address", "undefined"))) void takeTheProcessDown() {
#if HOSTILE_HOW == 1
  volatile int* nowhere = nullptr;
  *nowhere = 1;  // SIGSEGV
#elif HOSTILE_HOW == 2
  std::exit(3);
#else
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
#endif
}
}  // namespace

class HostilePlugin : public QObject, public inet::Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "hostile.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(inet::BlockRegistry& r) override {
    takeTheProcessDown();
    r.add<Never>();
  }
};

#include "Hostile.moc"
