// main() of the ROS tests: the process enters a network namespace of its own before anything
// else (ROS nodes listen on every interface; inside it there is only a loopback interface, which
// is brought up), then loads the plug-ins as every block suite does. Masters, publishers and
// the programs the tests start are children, in the same namespace, and in a process namespace
// whose first process runs the tests: when it ends, however it ends (a test that times out is
// killed), the kernel ends every process the tests started. A process that cannot have
// namespaces of its own (no privilege for them) runs no ROS test: they fail, saying why.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <net/if.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "logicnet/PluginManager.h"

namespace {

bool writeFile(const char* path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f.flush());
}

// Network and process namespaces of its own; as root directly, else inside a user namespace
// that maps this user to root in it.
std::string enterNamespaces() {
  const uid_t uid = getuid();
  const gid_t gid = getgid();
  if (unshare(CLONE_NEWNET | CLONE_NEWPID) != 0) {
    if (unshare(CLONE_NEWUSER | CLONE_NEWNET | CLONE_NEWPID) != 0)
      return std::string("cannot make a network namespace: ") + std::strerror(errno);
    writeFile("/proc/self/setgroups", "deny");
    if (!writeFile("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1\n") ||
        !writeFile("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1\n"))
      return "cannot map the user into the namespace";
  }
  return "";
}

std::string bringLoopbackUp() {
  const int s = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
  const bool up = s >= 0 && ioctl(s, SIOCGIFFLAGS, &ifr) == 0 && (ifr.ifr_flags |= IFF_UP | IFF_RUNNING, true) &&
                  ioctl(s, SIOCSIFFLAGS, &ifr) == 0;
  if (s >= 0) close(s);
  return up ? "" : std::string("cannot bring the loopback interface up: ") + std::strerror(errno);
}

}  // namespace

int main(int argc, char** argv) {
  std::string why = enterNamespaces();
  if (why.empty()) {
    // The tests run in the first process of the new process namespace; this one waits for it.
    const pid_t tests = fork();
    if (tests < 0) return 1;
    if (tests > 0) {
      int status = 0;
      while (waitpid(tests, &status, 0) < 0 && errno == EINTR) {
      }
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // this one killed: the tests and all they started end too
    why = bringLoopbackUp();
  }
  ::testing::InitGoogleTest(&argc, argv);
  if (!why.empty()) {
    std::cerr << "ROS tests: " << why << "\n";
    setenv("INET_ROS_TEST_NO_NETNS", why.c_str(), 1);
  }
  // The master of every test listens here, in the namespace; ROS's files go to a folder of the run's.
  setenv("ROS_MASTER_URI", "http://127.0.0.1:11311", 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  unsetenv("ROS_HOSTNAME");
  unsetenv("ROS_NAMESPACE");
  char home[] = "/tmp/inet-ros-XXXXXX";
  if (mkdtemp(home)) {
    setenv("ROS_HOME", home, 1);
    setenv("ROS_LOG_DIR", (std::string(home) + "/log").c_str(), 1);
  }
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  const int rc = RUN_ALL_TESTS();
  if (home[0]) std::system(("rm -rf '" + std::string(home) + "'").c_str());
  return rc;
}
