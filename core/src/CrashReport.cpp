#include "logicnet/CrashReport.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

#include "logicnet/Block.h"

namespace inet {

namespace {

constexpr int kSlots = 256;  // blocks running at once that a report names
std::array<std::atomic<const Block*>, kSlots> g_running{};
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

const char* signalText(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV (invalid memory access)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic error, such as a division by zero)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGABRT: return "SIGABRT (aborted)";
  }
  return "a fatal signal";
}

extern "C" void onFatalSignal(int sig) {
  bool any = false;
  for (const auto& slot : g_running) {
    const Block* b = slot.load(std::memory_order_acquire);
    if (!b) continue;
    any = true;
    writeText(g_prefix);
    writeText(": crashed in block '");
    writeAll(b->name().data(), b->name().size());
    writeText("' (");
    writeAll(b->type().data(), b->type().size());
    writeText("): ");
    writeText(signalText(sig));
    writeText("\n");
  }
  if (!any) {
    writeText(g_prefix);
    writeText(": crashed outside any block: ");
    writeText(signalText(sig));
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
    return new CrashReport();
  }();
  return *report;
}

void CrashReport::blockStarted(const Block& b) {
  for (auto& slot : g_running) {
    const Block* none = nullptr;
    if (slot.load(std::memory_order_relaxed) == nullptr &&
        slot.compare_exchange_strong(none, &b, std::memory_order_acq_rel))
      return;
  }
}

void CrashReport::blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds) {
  // Blocks reused, skipped or off never started.
  if (s == BlockStatus::Cached || s == BlockStatus::Skipped || s == BlockStatus::Off) return;
  for (auto& slot : g_running)
    if (slot.load(std::memory_order_relaxed) == &b) {  // only this block's thread clears its slot
      slot.store(nullptr, std::memory_order_release);
      return;
    }
}

int CrashReport::running() const {
  int n = 0;
  for (const auto& slot : g_running) n += slot.load() != nullptr;
  return n;
}

}  // namespace inet
