#pragma once
// Which blocks were running when the process died of a signal.

#include <chrono>

#include "logicnet/Events.h"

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

  /// The exit status of a process ended by the time limit.
  static constexpr int kTimeLimitExit = 4;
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
