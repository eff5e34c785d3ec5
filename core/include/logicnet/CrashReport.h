#pragma once
// Which blocks were running when the process died of a signal.

#include <chrono>

#include "logicnet/Events.h"

namespace inet {
class Block;
}

namespace inet {

/// An ExecutionObserver that keeps the blocks running now and, once installed, handles the
/// fatal signals (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT): it writes one line per running
/// block to a file descriptor, then lets the signal take its default course (so the exit status
/// still says which):
///
///   inet-run: crashed in block 'boom' (Test/Crash): SIGSEGV (invalid memory access)
///
/// A parent process that runs nets in a child (an isolated engine) reads the line; a person
/// reads it in the terminal. Only async-signal-safe calls are made in the handler.
///
///   inet::RunOptions o;
///   o.observer = &inet::CrashReport::install(STDERR_FILENO, "inet-run");
class CrashReport : public ExecutionObserver {
 public:
  /// The process's report, with its signal handlers installed on the first call; its lines go
  /// to `fd` and start with `prefix` (at most 63 characters kept). Later calls return it as it is.
  static CrashReport& install(int fd = 2, const char* prefix = "inet");
  void blockStarted(const Block& b) override;
  void blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds d) override;
  /// Blocks running now (for tests).
  int running() const;
  /// "SIGSEGV (invalid memory access)" and the like for the fatal signals, SIGKILL and SIGTERM;
  /// nullptr for others. Safe in a signal handler.
  static const char* signalText(int sig);

  /// The exit status of a process ended by the time limit.
  static constexpr int kTimeLimitExit = 4;
  /// The exit status of a process whose block exhausted its memory limit.
  static constexpr int kMemoryLimitExit = 6;
  /// A block ran out of memory. In a process with a memory limit (limitMemory()) and an
  /// installed report, this writes
  ///
  ///   inet-run: out of memory in block 'big' (Test/Crash): exhausted the memory limit of 1024 MiB
  ///
  /// and ends the process with kMemoryLimitExit (the memory its allocator keeps would starve it
  /// from then on; its owner starts another). Elsewhere it does nothing: the block fails.
  static void memoryExhausted(const Block& b);
  /// Ends the process when a block has been running for longer than `limit` (zero: never, the
  /// default): a block that hangs, deaf to cancel, cannot be stopped any other way. It writes
  ///
  ///   inet-run: hung in block 'spin' (Test/Crash): ran past the time limit of 5 s
  ///
  /// and exits at once with kTimeLimitExit. A thread of the report's own looks every tenth of
  /// the limit (at most every 100 ms). A feedback loop's block is timed per run, not per loop.
  void setTimeLimit(std::chrono::milliseconds limit);
  std::chrono::milliseconds timeLimit() const;

 private:
  CrashReport() = default;
};

}  // namespace inet
