#include "PluginScan.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "logicnet/CrashReport.h"

extern char** environ;

namespace inet::scan {

namespace fs = std::filesystem;

std::string scannerPath() {
  if (const char* e = std::getenv("INET_PLUGIN_SCANNER")) {
    const std::string s(e);
    if (s == "off") return {};
    if (!s.empty()) return s;
  }
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&scannerPath), &info) || !info.dli_fname) return {};
  const fs::path p = fs::path(info.dli_fname).parent_path() / "imagenets" / "inet-plugin-scan";
  return ::access(p.c_str(), X_OK) == 0 ? p.string() : std::string();
}

std::chrono::milliseconds timeout() {
  if (const char* e = std::getenv("INET_PLUGIN_SCAN_TIMEOUT")) {
    char* end = nullptr;
    const double s = std::strtod(e, &end);
    if (end != e && s > 0 && s < 3600) return std::chrono::milliseconds(static_cast<long long>(s * 1000));
  }
  return std::chrono::seconds(20);
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> fromJson(const QJsonValue& v) {
  std::vector<std::string> out;
  for (const QJsonValue& e : v.toArray()) out.push_back(e.toString().toStdString());
  return out;
}

/// The last line a scanner wrote, for the message (at most 300 characters).
std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const auto nl = t.rfind('\n');
  std::string line = nl == std::string::npos ? t : t.substr(nl + 1);
  if (line.size() > 300) line = line.substr(0, 297) + "...";
  return line;
}

struct Child {
  std::size_t index = 0;
  pid_t pid = -1;
  int out = -1, err = -1;  // the description (its descriptor 3), its standard error
  std::string description, errText;
  Clock::time_point deadline;
  bool hung = false;
};

/// Starts the scanner on `path`; false with `why` when it cannot.
bool spawn(const std::string& scanner, const std::string& path, Child& c, std::string& why) {
  int d[2], e[2];
  if (::pipe2(d, O_CLOEXEC) != 0) {
    why = std::string("cannot make a pipe: ") + std::strerror(errno);
    return false;
  }
  if (::pipe2(e, O_CLOEXEC) != 0) {
    why = std::string("cannot make a pipe: ") + std::strerror(errno);
    ::close(d[0]);
    ::close(d[1]);
    return false;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, e[1], 2);
  posix_spawn_file_actions_adddup2(&fa, d[1], 3);
  // The scanner loads the one plug-in it is given, never others behind the caller's back.
  std::vector<std::string> env;
  for (char** p = environ; p && *p; ++p)
    if (std::strncmp(*p, "INET_PLUGIN_SCANNER=", 20) != 0) env.emplace_back(*p);
  env.emplace_back("INET_PLUGIN_SCANNER=off");
  std::vector<char*> envp;
  for (auto& s : env) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string prog = scanner, file = path;
  char* argv[] = {prog.data(), file.data(), nullptr};
  const int rc = posix_spawn(&c.pid, scanner.c_str(), &fa, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&fa);
  ::close(d[1]);
  ::close(e[1]);
  if (rc != 0) {
    why = "cannot start the plug-in scanner " + scanner + ": " + std::strerror(rc);
    ::close(d[0]);
    ::close(e[0]);
    c.pid = -1;
    return false;
  }
  c.out = d[0];
  c.err = e[0];
  return true;
}

Outcome finish(Child& c, std::chrono::milliseconds limit) {
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  Outcome o;
  const std::string said = lastLine(c.errText);
  const std::string tail = said.empty() ? std::string() : " (it wrote: " + said + ")";
  if (c.hung) {
    o.kind = Outcome::Kind::Hung;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%g", static_cast<double>(limit.count()) / 1000.0);
    o.why = std::string("did not finish loading within ") + secs + " s: it hangs while it loads" + tail;
    return o;
  }
  if (WIFSIGNALED(status)) {
    o.kind = Outcome::Kind::Crashed;
    o.why = std::string("crashed while loading: ") + CrashReport::signalText(WTERMSIG(status)) + tail;
    return o;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const QJsonObject j = QJsonDocument::fromJson(QByteArray::fromStdString(c.description)).object();
  if (code != 0 || j.isEmpty()) {
    o.kind = Outcome::Kind::Exited;
    o.why = "ended the process while loading (exit code " + std::to_string(code) + ")" + tail;
    return o;
  }
  PluginRecord& r = o.record;
  r.name = j.value("name").toString().toStdString();
  r.version = j.value("version").toString().toStdString();
  r.description = j.value("description").toString().toStdString();
  r.loaded = j.value("loaded").toBool();
  r.error = j.value("error").toString().toStdString();
  r.blocks = fromJson(j.value("blocks"));
  r.types = fromJson(j.value("types"));
  r.strategies = fromJson(j.value("strategies"));
  o.kind = r.loaded ? Outcome::Kind::Described : Outcome::Kind::Refused;
  return o;
}

}  // namespace

std::vector<Outcome> describe(const std::vector<std::string>& paths, const std::string& scanner,
                              std::chrono::milliseconds limit, int parallel) {
  std::vector<Outcome> out(paths.size());
  if (scanner.empty()) {
    for (auto& o : out) o.why = "no plug-in scanner";
    return out;
  }
  std::vector<Child> running;
  std::size_t next = 0;
  const std::size_t width = static_cast<std::size_t>(std::max(1, parallel));
  while (next < paths.size() || !running.empty()) {
    while (next < paths.size() && running.size() < width) {
      Child c;
      c.index = next;
      c.deadline = Clock::now() + limit;
      std::string why;
      if (spawn(scanner, paths[next], c, why)) running.push_back(std::move(c));
      else out[next].why = why;  // (NoScanner: the caller loads it itself)
      ++next;
    }
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const Child& c : running) {
      fds.push_back({c.out, POLLIN, 0});
      fds.push_back({c.err, POLLIN, 0});
    }
    auto soonest = running.front().deadline;
    for (const Child& c : running) soonest = std::min(soonest, c.deadline);
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(soonest - Clock::now()).count();
    ::poll(fds.data(), fds.size(), static_cast<int>(std::clamp<long long>(wait + 1, 0, 1000)));
    for (std::size_t k = 0; k < running.size(); ++k) {
      Child& c = running[k];
      for (int* fd : {&c.out, &c.err}) {
        const pollfd& p = fds[2 * k + (fd == &c.err ? 1 : 0)];
        if (*fd < 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
        char buf[4096];
        const ssize_t n = ::read(*fd, buf, sizeof buf);
        if (n > 0) {
          std::string& to = fd == &c.out ? c.description : c.errText;
          if (to.size() < (4u << 20)) to.append(buf, static_cast<std::size_t>(n));
          if (fd == &c.err && to.size() > 64 * 1024) to.erase(0, to.size() - 16 * 1024);  // (its last words)
        } else if (n == 0 || errno != EINTR) {
          ::close(*fd);
          *fd = -1;
        }
      }
      if ((c.out >= 0 || c.err >= 0) && Clock::now() >= c.deadline) {
        c.hung = true;
        ::kill(c.pid, SIGKILL);
        for (int* fd : {&c.out, &c.err})
          if (*fd >= 0) {
            ::close(*fd);
            *fd = -1;
          }
      }
    }
    for (auto it = running.begin(); it != running.end();) {
      // Done when both pipes are closed (the scanner ended, or was ended as hung).
      if (it->out >= 0 || it->err >= 0) {
        ++it;
        continue;
      }
      out[it->index] = finish(*it, limit);
      it = running.erase(it);
    }
  }
  return out;
}

}  // namespace inet::scan
