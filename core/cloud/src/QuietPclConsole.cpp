#include "QuietPclConsole.h"

#include <mutex>
#include <pcl/console/print.h>

namespace inet::cloud {

namespace {
std::mutex gMutex;
int gUsers = 0;
pcl::console::VERBOSITY_LEVEL gSaved = pcl::console::L_INFO;
}  // namespace

QuietPclConsole::QuietPclConsole() {
  std::lock_guard lock(gMutex);
  if (gUsers++ == 0) {
    gSaved = pcl::console::getVerbosityLevel();
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
}

QuietPclConsole::~QuietPclConsole() {
  std::lock_guard lock(gMutex);
  if (--gUsers == 0) pcl::console::setVerbosityLevel(gSaved);
}

}  // namespace inet::cloud
