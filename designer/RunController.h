#pragma once
// Runs the net on the core executor off the GUI thread and reports block status back to it.

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <atomic>
#include <memory>
#include <mutex>
#include <map>
#include <set>
#include <vector>

#include "logicnet/Events.h"
#include "logicnet/Executor.h"

namespace inet::remote {
struct RemotePass;
}

namespace inet::designer {

class RemoteEngine;

/// Owns the executor of the edited net. The executor is detached: it runs a copy of the net, so
/// the net may be edited at any time; a pass takes the net as it was when the pass started, and
/// its results reach the net's blocks on the GUI thread before finished(). run() returns at
/// once; the GUI hears about every block through blockStatus() (queued, so slots run on the GUI
/// thread) and about the end of each pass through finished(). A continuous run is the core's
/// pass loop (Executor::run(Passes)) on a thread of its own: after each pass it waits until the
/// GUI thread has handled finished() and the edits made meanwhile were taken (isRunning() is
/// false then).
class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  /// Uses `net` from now on (nullptr: none). Not while running.
  void setNet(Net* net);
  /// Runs go to an engine elsewhere from now on (File > Attach to engine): its passes, statuses,
  /// values and events come back as this class's signals, as a local run's do, and the net set
  /// is its local copy. nullptr: back to this process. The controller does not own `engine`.
  void attach(RemoteEngine* engine);
  RemoteEngine* remote() const { return remote_; }
  EventLog& log() { return log_; }
  bool isRunning() const;
  Executor* executor() { return executor_.get(); }
  const RunResult& lastResult() const { return last_; }

  /// Running continuously: pass after pass, the next one started once the last one has finished
  /// and finished() was handled, until stop(), a pass that does not end Done, or the end of a
  /// stream.
  bool isContinuous() const { return continuous_; }
  /// Passes finished (not cancelled) since startContinuous() (or since the last single run()).
  int passes() const { return passes_; }
  /// Passes per second since startContinuous() (0 before the first pass has finished).
  double passesPerSecond() const;
  /// The shortest time between the starts of two continuous passes, in milliseconds (0: none,
  /// the next pass starts as soon as the last one ended). For nets without a stream source.
  void setMinimumPeriod(int ms) { minPeriodMs_ = ms; }
  int minimumPeriod() const { return minPeriodMs_; }
  /// The blocks whose results the views want as they come: when one of them finishes (feedback
  /// re-runs included), blockResult() brings its outputs to the GUI thread while the run goes on.
  /// May be called at any time, also during a run. Attached to an engine: the blocks whose
  /// values the engine sends (with the net's result, the last block with an image output).
  void setWatched(std::set<int> blockIds);
  std::set<int> watched() const;
  /// The history of the feedback loop on `blockId` after the last pass (nullptr: none). From
  /// the executor, or attached, as the engine sent it for a watched block.
  const Value* history(int blockId) const;
  /// Attached to an engine process of this Designer's own that ended under it (a crash, a
  /// block past the time limit): the run shown ends failed in `blockId` (0: none known), with
  /// `why` in the log. The engine's owner attaches the next engine.
  void engineLost(int blockId, const QString& why);

 public slots:
  /// Starts one pass (incremental: only dirty blocks run). Ignored while running.
  void run();
  /// A single pass going on is cancelled and started again once it has ended (Live mode: an
  /// edit made during the pass); otherwise run().
  void restart();
  /// Starts running continuously (see isContinuous()). Ignored while running.
  void startContinuous();
  /// Ends a continuous run (the pass going on is cancelled) or cancels the single pass.
  void stop();

 signals:
  void started();
  void blockStatus(int blockId, int status, qint64 nanoseconds);
  /// A watched block has finished: its outputs as the run left them (copies of the values,
  /// which share their payloads), safe to read on the GUI thread while the run goes on.
  void blockResult(int blockId, const std::vector<inet::Value>& outputs);
  void finished();
  /// A continuous run ended (after the finished() of its last pass).
  void continuousEnded();
  void logEvent(int level, int blockId, QString block, QString text);
  /// Attached: values came from the engine outside a run of this Designer (the current values
  /// when a port is first watched, the passes the engine's own application runs).
  void resultsArrived();

 private:
  class Observer;
  class PassHandshake;
  Net* net_ = nullptr;
  EventLog log_;
  std::unique_ptr<Observer> observer_;
  std::unique_ptr<Executor> executor_;
  QFutureWatcher<RunResult> watcher_;
  RunResult last_;
  bool continuous_ = false;
  bool wasContinuous_ = false;  // continuousEnded() is still to come
  int passes_ = 0;
  int minPeriodMs_ = 0;
  mutable std::mutex watchedMutex_;
  std::set<int> watched_;   // read by the run's threads (Observer), under watchedMutex_
  QElapsedTimer clock_;     // since startContinuous()
  std::atomic<bool> stopRequested_{false};  // read by the continuous run's thread
  bool betweenPasses_ = false;
  bool restartPending_ = false;  // restart(): run again when the cancelled pass has ended  // a continuous run waits for the GUI thread to handle its pass
  /// On the GUI thread after each pass of a continuous run: true when the next one may start.
  bool passEnded(const RunResult& r);
  void remotePass(const remote::RemotePass& p);
  /// The engine's run shown ends here (the engine left or lost): a finished() or continuousEnded().
  void endRemoteRun();
  void updateRemotePorts();
  RemoteEngine* remote_ = nullptr;
  bool remoteRunning_ = false;
  std::uint64_t remoteShown_ = UINT64_MAX;  // the engine's last pass shown
  std::map<int, Value> remoteHistories_;     // attached: the feedback histories the engine sent
  // A continuous run on the Designer's own engine: pass by pass, each one asked for once the
  // last one was shown.
  bool lockstep_ = false, lockstepInFlight_ = false;
  QElapsedTimer passStart_;
  /// The engine's run shown ends with `r`: finished(), or for a continuous run continuousEnded()
  /// (after a finished() for `r` itself with `showPass`).
  void closeRemoteRun(const RunResult& r, bool showPass = false);
};

}  // namespace inet::designer
