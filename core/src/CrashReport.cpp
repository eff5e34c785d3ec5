#include "logicnet/CrashReport.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>

#include "logicnet/Block.h"
#include "logicnet/Clock.h"
#include "logicnet/Memory.h"

namespace inet {

namespace {

constexpr int kSlots = 256;  // blocks running at once that a report names
std::array<std::atomic<const Block*>, kSlots> g_running{};
// When each slot's block started (steady clock, ns; 0: not known yet). Set after the block
// and cleared before it, so a stamp read with a block is that block's or 0.
std::array<std::atomic<std::int64_t>, kSlots> g_started{};
// The thread that runs each slot's block: the handler of a fault names the block of the
// thread that faulted (pthread_self() reads a register, safe in a handler).
std::array<std::atomic<pthread_t>, kSlots> g_thread{};
std::atomic<std::int64_t> g_limitMs{0};
std::atomic<bool> g_installed{false};
int g_fd = 2;
char g_prefix[64] = "inet";

void writeAll(const char* s, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(g_fd, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}
void writeText(const char* s) { writeAll(s, std::strlen(s)); }


void writeBlock(const char* what, const Block& b, const char* after) {
  writeText(g_prefix);
  writeText(what);
  writeAll(b.name().data(), b.name().size());
  writeText("' (");
  writeAll(b.type().data(), b.type().size());
  writeText(after);
}

extern "C" void onFatalSignal(int sig) {
  // The block of the thread that faulted, when a block's own thread did; the others running
  // then are named as such. A fault on another thread (one a block started) names them all.
  const pthread_t self = pthread_self();
  const char* what = CrashReport::signalText(sig) ? CrashReport::signalText(sig) : "a fatal signal";
  int own = -1;
  for (int i = 0; i < kSlots; ++i)
    if (g_running[i].load(std::memory_order_acquire) && pthread_equal(g_thread[i].load(std::memory_order_acquire), self)) {
      own = i;
      break;
    }
  bool any = false;
  for (int i = 0; i < kSlots; ++i) {
    const Block* b = g_running[i].load(std::memory_order_acquire);
    if (!b) continue;
    any = true;
    if (own >= 0 && i != own) {
      writeBlock(": block '", *b, ") was running too\n");
      continue;
    }
    writeBlock(": crashed in block '", *b, "): ");
    writeText(what);
    writeText("\n");
  }
  if (!any) {
    writeText(g_prefix);
    writeText(": crashed outside any block: ");
    writeText(what);
    writeText("\n");
  }
  // The handler was reset on entry (SA_RESETHAND): the signal, raised again or met again when
  // the faulting instruction runs once more, now ends the process as it would have.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// The main thread's stack for the handler, so that a stack overflow there is reported too.
alignas(16) char g_altStack[64 * 1024];

}  // namespace

CrashReport& CrashReport::install(int fd, const char* prefix) {
  static CrashReport* report = [&] {
    g_fd = fd;
    std::strncpy(g_prefix, prefix ? prefix : "inet", sizeof g_prefix - 1);
    stack_t ss{};
    ss.ss_sp = g_altStack;
    ss.ss_size = sizeof g_altStack;
    ::sigaltstack(&ss, nullptr);
    struct sigaction sa {};
    sa.sa_handler = onFatalSignal;
    sa.sa_flags = SA_RESETHAND | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
    g_installed.store(true);
    return new CrashReport();
  }();
  return *report;
}

void CrashReport::blockStarted(const Block& b) {
  for (std::size_t i = 0; i < g_running.size(); ++i) {
    auto& slot = g_running[i];
    const Block* none = nullptr;
    if (slot.load(std::memory_order_relaxed) == nullptr &&
        slot.compare_exchange_strong(none, &b, std::memory_order_acq_rel)) {
      g_thread[i].store(pthread_self(), std::memory_order_release);
      if (g_limitMs.load(std::memory_order_relaxed) > 0) g_started[i].store(steadyClockNs(), std::memory_order_release);
      return;
    }
  }
}

void CrashReport::blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds) {
  // Blocks reused, skipped or off never started.
  if (s == BlockStatus::Cached || s == BlockStatus::Skipped || s == BlockStatus::Off) return;
  for (std::size_t i = 0; i < g_running.size(); ++i)
    if (g_running[i].load(std::memory_order_relaxed) == &b) {  // only this block's thread clears its slot
      g_started[i].store(0, std::memory_order_release);
      g_running[i].store(nullptr, std::memory_order_release);
      return;
    }
}

void CrashReport::setTimeLimit(std::chrono::milliseconds limit) {
  g_limitMs.store(std::max<std::int64_t>(0, limit.count()));
  if (limit.count() <= 0) return;
  static std::once_flag watchdog;
  std::call_once(watchdog, [] { std::thread([] {
    for (;;) {
      const std::int64_t ms = g_limitMs.load();
      std::this_thread::sleep_for(std::chrono::milliseconds(ms <= 0 ? 100 : std::clamp<std::int64_t>(ms / 10, 1, 100)));
      if (ms <= 0) continue;
      const std::int64_t now = steadyClockNs();
      for (std::size_t i = 0; i < g_running.size(); ++i) {
        const Block* b = g_running[i].load(std::memory_order_acquire);
        const std::int64_t t = g_started[i].load(std::memory_order_acquire);
        if (!b || t == 0 || now - t <= ms * 1000000) continue;
        std::string limitText = ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
        writeBlock(": hung in block '", *b, "): ran past the time limit of ");
        writeText(limitText.c_str());
        writeText("\n");
        ::_exit(kTimeLimitExit);
      }
    }
  }).detach(); });
}

void CrashReport::memoryExhausted(const Block& b) {
  const std::size_t limit = memoryLimit();
  if (!g_installed.load() || limit == 0) return;
  const std::string text = std::to_string(limit >> 20) + " MiB\n";
  writeBlock(": out of memory in block '", b, "): exhausted the memory limit of ");
  writeText(text.c_str());
  ::_exit(kMemoryLimitExit);
}

std::chrono::milliseconds CrashReport::timeLimit() const { return std::chrono::milliseconds(g_limitMs.load()); }

const char* CrashReport::signalText(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV (invalid memory access)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic error, such as a division by zero)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGABRT: return "SIGABRT (aborted)";
    case SIGKILL: return "SIGKILL (killed)";
    case SIGTERM: return "SIGTERM (terminated)";
  }
  return nullptr;
}

int CrashReport::running() const {
  int n = 0;
  for (const auto& slot : g_running) n += slot.load() != nullptr;
  return n;
}

}  // namespace inet
