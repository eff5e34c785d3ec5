#include "logicnet/ChildEngine.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <future>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "SharedArena.h"
#include "logicnet/CrashReport.h"
#include "logicnet/Error.h"

extern char** environ;

namespace inet::remote {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

constexpr std::size_t kLastLines = 20;

std::string signalName(int sig) {
  if (const char* known = CrashReport::signalText(sig)) return known;
  const char* d = ::strsignal(sig);
  return "signal " + std::to_string(sig) + (d ? std::string(" (") + d + ")" : std::string());
}

/// A private folder for the socket: under $XDG_RUNTIME_DIR (the user's own), else /tmp.
std::string makeSocketDir() {
  std::vector<std::string> bases;
  if (const char* x = std::getenv("XDG_RUNTIME_DIR"); x && *x) bases.emplace_back(x);
  bases.emplace_back(fs::temp_directory_path().string());
  for (const std::string& base : bases) {
    std::string tmpl = base + "/imagenets-engine-XXXXXX";
    if (tmpl.size() + 13 > 100) continue;  // a Unix socket's path holds at most 107 bytes
    if (::mkdtemp(tmpl.data())) return tmpl;  // mode 0700: no other user can connect
  }
  throw Error(std::string("cannot make a folder for the engine's socket: ") + std::strerror(errno));
}

std::string findProgram() {
  if (const char* p = std::getenv("INET_ENGINE_PROGRAM"); p && *p) return p;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& p : {exe.parent_path() / "inet-run", exe.parent_path().parent_path() / "bin" / "inet-run"})
      if (::access(p.c_str(), X_OK) == 0) return p.string();
  return "inet-run";  // posix_spawnp looks on the PATH
}

}  // namespace

std::string EngineExit::text() const {
  const std::string who = block.empty() ? std::string() : "block '" + block + "' (" + blockType + ") ";
  switch (kind) {
    case Kind::Crashed:
      return (who.empty() ? "the engine crashed outside any block: " : who + "crashed: ") +
             (reason.empty() ? signalName(signal) : reason);
    case Kind::Hung: return (who.empty() ? "a block " : who) + (reason.empty() ? "hung" : reason);
    case Kind::OutOfMemory: return (who.empty() ? "a block " : who) + (reason.empty() ? "ran out of memory" : reason);
    case Kind::Exited: break;
  }
  if (signal != 0) return "the engine was ended by " + signalName(signal);
  return "the engine ended by itself (exit code " + std::to_string(exitCode) + ")";
}

bool parseCrashLine(const std::string& line, EngineExit& exit) {
  // "PREFIX: crashed in block 'NAME' (TYPE): REASON", "PREFIX: hung in block ...",
  // "PREFIX: crashed outside any block: REASON"
  for (const auto& [marker, kind] : {std::pair{": crashed in block '", EngineExit::Kind::Crashed},
                                     std::pair{": hung in block '", EngineExit::Kind::Hung},
                                     std::pair{": out of memory in block '", EngineExit::Kind::OutOfMemory}}) {
    const auto at = line.find(marker);
    if (at == std::string::npos) continue;
    const auto nameStart = at + std::strlen(marker);
    const auto nameEnd = line.find("' (", nameStart);
    if (nameEnd == std::string::npos) return false;
    const auto typeEnd = line.find("): ", nameEnd + 3);
    if (typeEnd == std::string::npos) return false;
    exit.kind = kind;
    exit.block = line.substr(nameStart, nameEnd - nameStart);
    exit.blockType = line.substr(nameEnd + 3, typeEnd - nameEnd - 3);
    exit.reason = line.substr(typeEnd + 3);
    return true;
  }
  const std::string outside = ": crashed outside any block: ";
  if (const auto at = line.find(outside); at != std::string::npos) {
    exit.kind = EngineExit::Kind::Crashed;
    exit.block.clear();
    exit.blockType.clear();
    exit.reason = line.substr(at + outside.size());
    return true;
  }
  return false;
}

struct ChildEngine::Impl {
  ChildEngineOptions options;
  std::string program;

  mutable std::mutex m;
  std::condition_variable reapedCv;
  pid_t pid = 0;
  pid_t reaped = 0;  // the last child the reader has reaped
  int stdinFd = -1;  // our end of the engine's standard input
  std::string dir, address;
  int sharedFd = -1;  // the memfd the engine inherited as its descriptor 3
  std::thread reader;  // reads the engine's output, then reaps it
  std::function<void(const EngineExit&)> onExit;
  std::function<void(const std::string&)> onOutput;

  void endLocked(std::unique_lock<std::mutex>& lock);
  void read(pid_t child, int outFd, std::string socketDir, std::shared_ptr<std::promise<std::string>> ready);
};

ChildEngine::ChildEngine(ChildEngineOptions options) : impl_(std::make_shared<Impl>()) {
  impl_->options = std::move(options);
  impl_->program = impl_->options.program.empty() ? findProgram() : impl_->options.program;
}

ChildEngine::~ChildEngine() { stop(); }

const ChildEngineOptions& ChildEngine::options() const { return impl_->options; }
std::string ChildEngine::program() const { return impl_->program; }

void ChildEngine::setExitHandler(std::function<void(const EngineExit&)> handler) {
  std::lock_guard lock(impl_->m);
  impl_->onExit = std::move(handler);
}

void ChildEngine::setOutputHandler(std::function<void(const std::string&)> handler) {
  std::lock_guard lock(impl_->m);
  impl_->onOutput = std::move(handler);
}

bool ChildEngine::isRunning() const {
  std::lock_guard lock(impl_->m);
  return impl_->pid > 0;
}

int ChildEngine::pid() const {
  std::lock_guard lock(impl_->m);
  return impl_->pid;
}

std::string ChildEngine::address() const {
  std::lock_guard lock(impl_->m);
  return impl_->address;
}

int ChildEngine::sharedMemoryFd() const {
  std::lock_guard lock(impl_->m);
  return impl_->pid > 0 ? impl_->sharedFd : -1;
}

void ChildEngine::Impl::read(pid_t child, int outFd, std::string socketDir, std::shared_ptr<std::promise<std::string>> ready) {
  EngineExit exit;
  std::deque<std::string> last;
  std::string buffer, servedAt;
  bool served = false, crashLine = false;
  auto line = [&](const std::string& l) {
    if (!served) {
      // "serving an empty net at unix:/path (token required)"
      if (l.rfind("serving ", 0) == 0)
        if (const auto at = l.find(" at "); at != std::string::npos) {
          servedAt = l.substr(at + 4);
          if (const auto sp = servedAt.find(' '); sp != std::string::npos) servedAt.resize(sp);
          served = true;
          ready->set_value(servedAt);
          return;
        }
    }
    last.push_back(l);
    if (last.size() > kLastLines) last.pop_front();
    EngineExit parsed;
    if (!crashLine && parseCrashLine(l, parsed)) {  // the first names the block that did it
      crashLine = true;
      exit.kind = parsed.kind;
      exit.block = parsed.block;
      exit.blockType = parsed.blockType;
      exit.reason = parsed.reason;
      return;
    }
    if (parseCrashLine(l, parsed) || l.find(") was running too") != std::string::npos) return;
    std::function<void(const std::string&)> out;
    {
      std::lock_guard lock(m);
      out = onOutput;
    }
    if (out) out(l);
  };
  char buf[4096];
  int status = 0;
  bool gone = false;
  auto take = [&](ssize_t n) {
    buffer.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = buffer.find('\n')) != std::string::npos;) {
      line(buffer.substr(0, nl));
      buffer.erase(0, nl + 1);
    }
  };
  for (;;) {
    pollfd p{outFd, POLLIN, 0};
    const int r = ::poll(&p, 1, 200);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) {
      // A process the engine started may hold the pipe open after the engine has gone.
      if (::waitpid(child, &status, WNOHANG) == child) {
        gone = true;
        ::fcntl(outFd, F_SETFL, O_NONBLOCK);
        for (ssize_t n; (n = ::read(outFd, buf, sizeof buf)) > 0;) take(n);
        break;
      }
      continue;
    }
    const ssize_t n = ::read(outFd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    take(n);
  }
  if (!buffer.empty()) line(buffer);
  ::close(outFd);
  while (!gone && ::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  {
    std::lock_guard lock(m);
    reaped = child;
  }
  reapedCv.notify_all();
  if (WIFSIGNALED(status)) {
    exit.signal = WTERMSIG(status);
    if (!crashLine) exit.kind = exit.signal == SIGKILL || exit.signal == SIGTERM || exit.signal == SIGINT
                                    ? EngineExit::Kind::Exited
                                    : EngineExit::Kind::Crashed;
  } else if (WIFEXITED(status)) {
    exit.exitCode = WEXITSTATUS(status);
  }
  exit.lastLines.assign(last.begin(), last.end());
  std::error_code ec;
  fs::remove_all(socketDir, ec);
  if (!served) {
    std::string why;
    for (const std::string& l : exit.lastLines) why += (why.empty() ? "" : "; ") + l;
    if (why.empty()) why = exit.text();
    ready->set_exception(std::make_exception_ptr(Error("the engine (" + program + ") did not start: " + why)));
  }
  std::function<void(const EngineExit&)> handler;
  {
    std::lock_guard lock(m);
    if (pid != child) return;  // stopped, or another one started meanwhile
    pid = 0;
    address.clear();
    if (stdinFd >= 0) ::close(stdinFd);
    stdinFd = -1;
    if (!served) return;
    handler = onExit;
  }
  if (handler) handler(exit);
}

void ChildEngine::Impl::endLocked(std::unique_lock<std::mutex>& lock) {
  const pid_t child = pid;
  if (child > 0) {
    pid = 0;  // (so the reader tells no exit: it was asked for)
    address.clear();
    if (stdinFd >= 0) ::close(stdinFd);  // inet-run --end-with-stdin: it stops as SIGINT does
    stdinFd = -1;
    if (!reapedCv.wait_for(lock, 2s, [&] { return reaped == child; })) {
      ::kill(child, SIGKILL);
      reapedCv.wait(lock, [&] { return reaped == child; });
    }
  }
  if (sharedFd >= 0) {
    ::close(sharedFd);
    sharedFd = -1;
  }
  if (reader.joinable()) {
    std::thread t = std::move(reader);
    lock.unlock();
    if (t.get_id() == std::this_thread::get_id()) t.detach();
    else t.join();
    lock.lock();
  }
}

void ChildEngine::stop() {
  std::unique_lock lock(impl_->m);
  impl_->endLocked(lock);
}

void ChildEngine::start() {
  std::unique_lock lock(impl_->m);
  impl_->endLocked(lock);
  const std::string dir = makeSocketDir();
  std::vector<std::string> args{impl_->program, "--serve", "unix:" + dir + "/engine.sock", "--idle", "--quiet",
                                "--end-with-stdin"};
  const ChildEngineOptions& o = impl_->options;
  if (o.memoryLimitMiB > 0) args.insert(args.end(), {"--memory-limit", std::to_string(o.memoryLimitMiB)});
  if (o.blockTimeLimit.count() > 0)
    args.insert(args.end(), {"--block-time-limit", std::to_string(static_cast<double>(o.blockTimeLimit.count()) / 1000.0)});
  if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
  int shared = -1;
  if (o.sharedMemoryBytes > 0) {
    shared = SharedArena::create(o.sharedMemoryBytes, nullptr);
    if (shared >= 0 && shared <= 3) {  // (a dup2 onto itself would keep it close-on-exec)
      const int moved = ::fcntl(shared, F_DUPFD_CLOEXEC, 10);
      ::close(shared);
      shared = moved;
    }
    if (shared >= 0) args.insert(args.end(), {"--shared-memory-fd", "3"});  // (else images take the socket)
  }

  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw Error(std::string("cannot start the engine: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw Error(std::string("cannot start the engine: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, out[1], 2);
  if (shared >= 0) posix_spawn_file_actions_adddup2(&fa, shared, 3);  // (dup2 clears close-on-exec)
  // Its own process group: a Ctrl+C in the terminal reaches this process, which ends the engine.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  const int rc = ::posix_spawnp(&child, impl_->program.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  ::close(out[1]);
  if (rc != 0) {
    ::close(in[1]);
    ::close(out[0]);
    if (shared >= 0) ::close(shared);
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw Error("cannot start the engine (" + impl_->program + "): " + std::strerror(rc));
  }
  impl_->pid = child;
  impl_->stdinFd = in[1];
  impl_->sharedFd = shared;
  impl_->dir = dir;
  auto ready = std::make_shared<std::promise<std::string>>();
  std::future<std::string> served = ready->get_future();
  impl_->reader = std::thread([impl = impl_, child, fd = out[0], dir, ready] { impl->read(child, fd, dir, ready); });
  lock.unlock();
  if (served.wait_for(o.startTimeout) != std::future_status::ready) {
    stop();
    throw Error("the engine (" + impl_->program + ") did not start within " +
                std::to_string(o.startTimeout.count() / 1000) + " s");
  }
  const std::string address = served.get();  // throws the engine's words when it ended first
  lock.lock();
  if (impl_->pid == child) impl_->address = address;
}

}  // namespace inet::remote
