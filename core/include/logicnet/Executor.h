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
  std::uint64_t passes = 1;        ///< passes made by the run() call this result ends
};

struct RunOptions {
  int threads = 0;           ///< worker threads (at most one per core); 0 = one per core; -1 = the caller's (sub-nets)
  bool incremental = true;   ///< reuse the outputs of blocks that are not dirty
  bool designer = false;     ///< run designer-only blocks (the Designer sets this)
  bool subnet = false;       ///< run as a sub-net: ignore blocks before inputs / after outputs
  bool timing = true;  ///< measure block durations (blocks under 5 µs: one run in 16, the last time stands for the rest)
  /// 0: the worker threads run at the caller's priority. 1..19: each worker thread that joins
  /// the run's arena gets at least this niceness (lowerThisThreadPriority()), so that a thread
  /// that must answer at once (a GUI's) gets a core whenever it wants one. The threads keep it.
  int niceness = 0;
  /// The executor runs a copy of the net of its own, never the net itself, so the net may be
  /// edited while a pass runs (a GUI, a remote client). The copy takes the net's changes in
  /// Executor::update() and hands its results back in Executor::publish(): call both on the
  /// thread that edits the net, while no pass runs. Off: the executor runs the net itself, and
  /// the net must not be edited during a run.
  bool detached = false;
  ExecutionObserver* observer = nullptr;
  EventLog* log = nullptr;   ///< where blocks' messages and failures go
};

struct Plan;
struct RunData;
class WorkerArena;
class NetMirror;

/// How many passes Executor::run(Passes) makes. Every kind also ends on cancel(), on a pass
/// whose net is invalid, and after the pass in which a stream source ended.
///
///   ex.run(Passes::count(100));          // 100 frames, or fewer if the video ends
///   ex.run(Passes::untilEndOfStream());  // the whole video; one pass for a net without a stream
///   ex.run(Passes::untilCancelled());    // until cancel() (a GUI's "run continuously")
struct Passes {
  std::uint64_t limit = 1;      ///< at most this many passes; 0 = no limit
  bool stopOnFailure = false;   ///< end after a pass that failed (else go on with the next frame)
  /// The shortest time from the start of one pass to the start of the next (0: at once).
  std::chrono::milliseconds minPeriod{0};
  bool unbounded = false;       ///< with limit 0: also for a net without a stream source

  static Passes once() { return {}; }
  static Passes count(std::uint64_t n) { return {.limit = n}; }
  /// Until a stream source ends; a net without a stream source runs once.
  static Passes untilEndOfStream() { return {.limit = 0}; }
  /// Until cancel() (or a stream's end).
  static Passes untilCancelled() { return {.limit = 0, .unbounded = true}; }
};

/// Hears about each pass of Executor::run(Passes), on the thread that runs them.
class PassObserver {
 public:
  virtual ~PassObserver() = default;
  /// Before pass `pass` (counted from 0 in this call), while no block runs: the place to
  /// change the net between two passes. Return false to make no more passes.
  virtual bool beforePass(std::uint64_t /*pass*/) { return true; }
  /// After each pass with its result. Return false to make no more passes.
  virtual bool afterPass(std::uint64_t /*pass*/, const RunResult& /*result*/) { return true; }
};

/// Executes a net. Compiling the net gives an immutable plan (recompiled only when the net's
/// structure changed); each run has its own state. run() makes one pass, run(Passes) as many
/// as asked. Only one run at a time per executor; cancel() and isRunning() may be called from
/// any thread.
///
///   Executor ex(net, {.threads = 2});
///   RunResult r = ex.run();
///   if (r.status == RunStatus::Failed) for (auto& f : r.failures) std::cerr << f.text;
///   ex.run(Passes::untilEndOfStream());
class Executor {
 public:
  explicit Executor(Net& net, RunOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// One pass of Algorithm 2. Blocks until done. Thread-safe with respect to cancel().
  RunResult run();
  /// Pass after pass as `passes` says, telling `observer` (may be null) about each. Returns
  /// the result of the last pass; its `passes` says how many were made.
  RunResult run(const Passes& passes, PassObserver* observer = nullptr);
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
  /// True when the compiled net has a stream source that runs (after the first run).
  bool hasStream() const;

  /// Detached executors (RunOptions::detached): the copy they run takes every change of the
  /// net since the last update(): edits of parameters apply from the next pass, structural
  /// edits (blocks, links, rules) too, and blocks kept keep their state. Returns the net's
  /// problems when it does not validate (the next run is then Invalid with them). Call on the
  /// thread that edits the net, while no pass runs (not during run(Passes): between two passes,
  /// PassObserver::beforePass() is such a time). Does nothing for other executors.
  ///
  ///   Executor ex(net, {.detached = true});
  ///   ex.update();                    // GUI thread
  ///   auto f = ex.runAsync();         // the GUI goes on editing `net` meanwhile
  ///   f.get(); ex.publish();          // GUI thread: outputs and chosen values into `net`
  std::vector<Problem> update();
  /// Detached executors: hands the results of the last pass to the net: the outputs of the
  /// blocks that ran and the values feedback loops chose (unless the parameter was edited
  /// meanwhile). Same thread rules as update(). Does nothing for other executors.
  void publish();

  /// Status and duration of a block in the last pass.
  BlockStatus status(int blockId) const;
  std::chrono::nanoseconds duration(int blockId) const;
  /// Sum of a block's execution times over the last pass (feedback re-runs included).
  std::chrono::nanoseconds totalDuration(int blockId) const;
  int runCount(int blockId) const;
  /// The history matrix of the feedback loop on a block (see HistoryOutput), or nullptr.
  const Value* history(int blockId) const;

 private:
  RunResult runPass(std::chrono::steady_clock::time_point start);
  void prepare();

  Net& net_;
  RunOptions options_;
  std::unique_ptr<NetMirror> mirror_;  // detached: the copy that runs
  std::vector<Problem> updateProblems_;
  std::shared_ptr<const Plan> plan_;
  std::unique_ptr<RunData> data_;
  std::shared_ptr<WorkerArena> arena_;
  std::atomic<bool> ownCancel_{false};
  std::atomic<bool>* cancel_;
  std::atomic<bool> running_{false};
  std::uint64_t pass_ = 0;
};

}  // namespace inet
