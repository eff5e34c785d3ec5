#pragma once
// Runs a net: Algorithm 1 (parallel waves of ready blocks) and Algorithm 2 (feedback).

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "logicnet/Events.h"
#include "logicnet/Net.h"

namespace inet {

enum class RunStatus {
  Done,       ///< every block ran (or was reused)
  Failed,     ///< at least one block failed; independent branches still ran
  Cancelled,  ///< cancel() was called
  Invalid,    ///< the net did not validate; nothing ran (see RunResult::problems)
};
const char* toString(RunStatus s);

enum class FeedbackOutcome { Converged, LimitReached, Cancelled, Failed };
const char* toString(FeedbackOutcome o);

/// One evaluated iteration of a feedback loop.
struct FeedbackStep {
  std::vector<double> params;
  double criterion = 0;
  bool valid = false;    ///< the evaluator produced a number
  bool ignored = false;  ///< the value is one the rule ignores
};

/// What a feedback loop did in the last pass.
struct FeedbackResult {
  int block = 0;
  std::string blockName;
  std::vector<std::string> paramNames;
  FeedbackOutcome outcome = FeedbackOutcome::Converged;
  std::vector<double> chosen;          ///< the values the parameters hold now
  std::optional<double> criterion;     ///< criterion at the chosen values
  std::vector<FeedbackStep> history;   ///< every evaluation, the first pass included
  int iterations = 0;                  ///< re-runs of the loop (first pass not counted)
  std::string message;                 ///< why it stopped, in words
};

struct RunResult {
  RunStatus status = RunStatus::Done;
  bool endOfStream = false;        ///< a Stream source has no more data
  std::vector<Problem> problems;   ///< validation problems (status Invalid)
  std::vector<Problem> failures;   ///< blocks that failed, with their messages
  std::vector<FeedbackResult> feedback;
  int blocksRun = 0;               ///< process() calls in this pass, feedback re-runs included
  std::chrono::nanoseconds duration{0};
};

struct RunOptions {
  int threads = 0;           ///< worker threads (at most one per core); 0 = one per core; -1 = the caller's (sub-nets)
  bool incremental = true;   ///< reuse the outputs of blocks that are not dirty
  bool designer = false;     ///< run designer-only blocks (the Designer sets this)
  bool subnet = false;       ///< run as a sub-net: ignore blocks before inputs / after outputs
  bool timing = true;         ///< measure each block's duration (two clock reads per block)
  /// 0: the worker threads run at the caller's priority. 1..19: each worker thread that joins
  /// the run's arena gets at least this niceness (lowerThisThreadPriority()), so that a thread
  /// that must answer at once (a GUI's) gets a core whenever it wants one. The threads keep it.
  int niceness = 0;
  ExecutionObserver* observer = nullptr;
  EventLog* log = nullptr;   ///< where blocks' messages and failures go
};

/// Executes a net. Build it once, then call run() for each pass (frame); the plan is
/// recompiled only when the net's structure changed. Only one run at a time per executor;
/// cancel() and isRunning() may be called from any thread.
///
///   Executor ex(net, {.threads = 2});
///   RunResult r = ex.run();
///   if (r.status == RunStatus::Failed) for (auto& f : r.failures) std::cerr << f.text;
class Executor {
 public:
  explicit Executor(Net& net, RunOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// One pass of Algorithm 2. Blocks until done. Thread-safe with respect to cancel().
  RunResult run();
  /// run() on a thread of its own.
  std::future<RunResult> runAsync();
  /// Stops the current run as soon as possible: no block starts after this; blocks that
  /// poll ProcessContext::cancelled() return early. The flag clears when the next run starts.
  void cancel();
  bool isRunning() const { return running_.load(); }
  /// Lets an outer executor or a signal handler share one cancel flag.
  void setCancelFlag(std::atomic<bool>* flag);

  const RunOptions& options() const { return options_; }
  void setObserver(ExecutionObserver* o) { options_.observer = o; }
  void setLog(EventLog* log) { options_.log = log; }
  /// Passes run so far (the ProcessContext::pass() of the next run).
  std::uint64_t passes() const { return pass_; }
  void resetPasses() { pass_ = 0; }

  /// Status and duration of a block in the last pass.
  BlockStatus status(int blockId) const;
  std::chrono::nanoseconds duration(int blockId) const;
  /// Sum of a block's execution times over the last pass (feedback re-runs included).
  std::chrono::nanoseconds totalDuration(int blockId) const;
  int runCount(int blockId) const;
  /// The history matrix of the feedback loop on a block (see HistoryOutput), or nullptr.
  const Value* history(int blockId) const;

  struct Plan;

 private:
  Net& net_;
  RunOptions options_;
  std::unique_ptr<Plan> plan_;
  std::atomic<bool> ownCancel_{false};
  std::atomic<bool>* cancel_;
  std::atomic<bool> running_{false};
  std::uint64_t pass_ = 0;
};

}  // namespace inet
