#pragma once
// The embedding API for robot applications: load a net, set parameters, feed inputs, run,
// read outputs, cancel; and, once shared, all of it from several threads at once (a service
// that lets another program watch and tune the net while the application runs it).

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

/// Hears about a shared session (Session::share()). Calls come with the session locked: copy
/// what you need (values are cheap to copy), return at once and never call back into the
/// session.
class SessionListener {
 public:
  virtual ~SessionListener() = default;
  /// After each pass, on the thread that ran it, with the pass's results in `net`. `last`: the
  /// run ends with it, as far as the session knows (runChanged() follows at once; a run whose
  /// caller's observer ends it hears false here).
  virtual void passFinished(const Net& /*net*/, const Executor& /*ex*/, const RunResult& /*r*/, bool /*last*/) {}
  /// A run began (running) or ended (its last result in `last`, null when it threw).
  virtual void runChanged(const Net& /*net*/, const Executor& /*ex*/, bool /*running*/, const RunResult* /*last*/) {}
  /// The net was edited through the session (set(), replace()); `what` says how, in words.
  virtual void netChanged(const Net& /*net*/, const std::string& /*what*/) {}

  // While a pass runs (listeners that show its progress):
  /// A pass of a shared session begins: the executor's copy has taken the net's edits, no block
  /// runs yet; `pass` is its number (Executor::passes() before it). With the session locked.
  virtual void passStarted(const Net& /*net*/, std::uint64_t /*pass*/) {}
  /// A block of the pass began or ended (ExecutionObserver's calls, feedback re-runs and blocks
  /// of every run included), on the thread that runs it, while other blocks run: the session is
  /// not locked; read only `block` itself (the executor's copy of it: its outputs are the ones
  /// it has just made).
  virtual void blockStarted(const Block& /*block*/) {}
  virtual void blockFinished(const Block& /*block*/, BlockStatus /*status*/, std::chrono::nanoseconds /*duration*/) {}
};

/// A loaded net with its executor, addressed by block names.
///
///   inet::Session s("nets/gray-threshold.inet");   // loads the plug-ins once, then the net
///   s.set("threshold.value", "97");
///   s.setInput("image", inet::Value::make<cv::Mat>(inet::type::Image, frame));  // Net/Input "image"
///   if (s.run().status == inet::RunStatus::Done)
///     cv::Mat out = s.output("threshold.image").get<cv::Mat>();
///
/// Thread-safety: cancel() may be called from any thread; everything else from one thread,
/// until share() is called. From then on every member may be called from any thread: edits
/// made while a pass runs apply from the next pass (the executor runs a copy of the net).
class Session {
 public:
  /// Loads the default plug-ins (once per process) and the net; throws LoadError.
  explicit Session(const std::string& netFile, RunOptions options = {});
  /// Wraps a net built in memory.
  explicit Session(std::unique_ptr<Net> net, RunOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// The net and the executor themselves; once shared, use them only inside withNet().
  Net& net() { return *net_; }
  Executor& executor() { return *executor_; }

  /// Sets "block.param" from text; throws ParamError naming block, parameter and range.
  void set(std::string_view blockDotParam, std::string_view value);
  /// Feeds a value into the net's Net/Input block whose `name` parameter is `input`.
  void setInput(std::string_view input, Value value);
  /// One pass. Throws Error when the session is shared and a run goes on already.
  RunResult run();
  /// Pass after pass (Passes::count(n), untilEndOfStream(), untilCancelled()), telling
  /// `observer` about each: the place to feed the next frame or read the outputs.
  RunResult run(const Passes& passes, PassObserver* observer = nullptr);
  void cancel();
  /// The value at "block.port" after the last run (NAME.history: the history of the feedback
  /// loop on NAME); throws Error for an unknown name.
  Value output(std::string_view blockDotPort) const;

  // --- Sharing ------------------------------------------------------------------------

  /// Makes the session usable from several threads at once (a remote engine service does
  /// this). The executor is made again to run a copy of the net (RunOptions::detached), so
  /// the next pass computes every block again. Call while no run goes on; calling it again
  /// does nothing.
  void share();
  bool isShared() const;
  /// Runs `passes` on a thread of the session's own (shares the session first; the thread is
  /// made once and waits for the next run). Returns "" or why not ("the net is already
  /// running"). `edit`, when given, edits the net first, as edit() does, under the same lock
  /// that claims the run, so that the run takes exactly that net; an exception from it
  /// refuses the run (its message is the answer) and must leave the net as it was.
  std::string start(const Passes& passes, const std::function<std::string(Net&)>& edit = {});
  /// Ends the current run, whoever started it, and waits for a run started by start().
  void stop();
  bool isRunning() const;
  /// The net as .inet text.
  std::string text() const;
  /// Puts `net` in the place of the session's net (Net::assign: the net object stays, so a
  /// run going on takes it from its next pass, keeping the results of unchanged blocks).
  void replace(std::unique_ptr<Net> net);
  /// Calls `fn` with the net and the executor, locked against edits and the end of passes.
  void withNet(const std::function<void(const Net&, const Executor&)>& fn) const;
  /// Edits the net under the lock; `fn` returns what it changed, in words, for the listeners'
  /// netChanged() ("" when it changed nothing).
  void edit(const std::function<std::string(Net&)>& fn);
  void addListener(SessionListener* l);
  void removeListener(SessionListener* l);
  /// Where the executor's events go: RunOptions::log, else a log of the session's own.
  EventLog& log() { return *log_; }

 private:
  class Hooks;
  class BlockHooks;
  void init();
  RunResult runShared(const Passes& passes, PassObserver* observer, bool claimed);
  void notifyChanged(const std::string& what);

  std::unique_ptr<Net> net_;
  std::unique_ptr<Executor> executor_;
  RunOptions options_;
  std::unique_ptr<EventLog> ownLog_;
  EventLog* log_ = nullptr;

  mutable std::mutex mutex_;  // shared sessions: the net, the listeners, the run state
  std::atomic<bool> shared_{false};
  bool running_ = false;
  bool stopRequested_ = false;
  std::vector<SessionListener*> listeners_;
  // The listeners' copy the block hooks read (under blockMutex_, not mutex_: a pass runs unlocked).
  std::shared_mutex blockMutex_;
  std::vector<SessionListener*> blockListeners_;
  std::unique_ptr<BlockHooks> blockHooks_;
  std::condition_variable runChanged_;  // with mutex_: running_ or job_ changed, or quit_
  std::optional<Passes> job_;           // the run start() handed to the runner
  bool runnerBusy_ = false;             // from start() until the runner has ended that run
  bool ending_ = false;                 // the runner's run has reported its last pass
  bool quit_ = false;
  std::thread runner_;
  void runnerLoop();
};

/// Feeds `v` into a Net/Input block (the value it outputs from the next run on, until
/// replaced; an empty value clears it). Throws Error when `block` is not a Net/Input.
void injectInput(Block& netInput, Value v);

/// Splits "block.rest" at the first '.'; throws Error when there is none.
std::pair<std::string, std::string> splitBlockDot(std::string_view text);

}  // namespace inet
