#pragma once
// For the ROS tests and benchmarks: the process enters network and process namespaces of its
// own before anything else. ROS nodes listen on every interface; inside the network namespace
// there is only a loopback interface, which is brought up. The work runs in the first process
// of the new process namespace, a child of this one: when it ends, however it ends (killed by a
// test's timeout), the kernel ends every process it started (masters, publishers, nodes).

#include <arpa/inet.h>
#include <fcntl.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "ChildProcess.h"

namespace inet::test {

namespace rosns {

inline bool writeFile(const char* path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f.flush());
}

inline std::string unshareAll() {
  const uid_t uid = getuid();
  const gid_t gid = getgid();
  if (unshare(CLONE_NEWNET | CLONE_NEWPID) == 0) return "";
  // Not root: inside a user namespace that maps this user to root in it.
  if (unshare(CLONE_NEWUSER | CLONE_NEWNET | CLONE_NEWPID) != 0)
    return std::string("cannot make network and process namespaces: ") + std::strerror(errno);
  writeFile("/proc/self/setgroups", "deny");
  if (!writeFile("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1\n") ||
      !writeFile("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1\n"))
    return "cannot map the user into the namespace";
  return "";
}

inline std::string loopbackUp() {
  const int s = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
  bool up = s >= 0 && ioctl(s, SIOCGIFFLAGS, &ifr) == 0;
  if (up) {
    ifr.ifr_flags |= IFF_UP | IFF_RUNNING;
    up = ioctl(s, SIOCSIFFLAGS, &ifr) == 0;
  }
  const std::string why = up ? "" : std::string("cannot bring the loopback interface up: ") + std::strerror(errno);
  if (s >= 0) close(s);
  return why;
}

}  // namespace rosns

/// Enters the namespaces; in the parent, waits for the child and exits with its status. In the
/// child, returns "" or why the namespaces could not be had (then the caller runs nothing that
/// talks ROS). Sets the ROS environment of the namespace: a master at 127.0.0.1:11311, and ROS's
/// files in `rosHome` (made with mkdtemp; the caller removes it).
inline std::string enterRosNamespaces(std::string& rosHome) {
  std::string why = rosns::unshareAll();
  if (why.empty()) {
    const pid_t child = fork();
    if (child < 0) std::exit(1);
    if (child > 0) {
      int status = 0;
      while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
      }
      std::exit(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    }
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the parent killed: this one and all it started end too
    why = rosns::loopbackUp();
  }
  setenv("ROS_MASTER_URI", "http://127.0.0.1:11311", 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  unsetenv("ROS_HOSTNAME");
  unsetenv("ROS_NAMESPACE");
  char home[] = "/tmp/inet-ros-XXXXXX";
  if (mkdtemp(home)) {
    rosHome = home;
    setenv("ROS_HOME", home, 1);
    setenv("ROS_LOG_DIR", (rosHome + "/log").c_str(), 1);
  }
  return why;
}

/// The namespace's master (rosmaster, of ros-core) at 127.0.0.1:11311; nullptr when it does not
/// answer within 20 s.
inline std::unique_ptr<ChildProcess> startRosMaster() {
  auto master = std::make_unique<ChildProcess>("/usr/bin/rosmaster", std::vector<std::string>{"--core", "-p", "11311"}, true);
  auto listening = [] {
    const int s = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(11311);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = s >= 0 && connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    if (s >= 0) close(s);
    return ok;
  };
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (master->started() && !listening() && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return master->started() && listening() ? std::move(master) : nullptr;
}

}  // namespace inet::test
