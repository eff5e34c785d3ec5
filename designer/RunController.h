#pragma once
// Runs the net on the core executor off the GUI thread and reports block status back to it.

#include <QFutureWatcher>
#include <QObject>
#include <memory>

#include "logicnet/Events.h"
#include "logicnet/Executor.h"

namespace inet::designer {

/// Owns the executor of the edited net. run() returns at once; the GUI hears about every block
/// through blockStatus() (queued, so slots run on the GUI thread) and about the end through
/// finished(). The net must not be edited while isRunning().
class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  /// Uses `net` from now on (nullptr: none). Not while running.
  void setNet(Net* net);
  EventLog& log() { return log_; }
  bool isRunning() const;
  Executor* executor() { return executor_.get(); }
  const RunResult& lastResult() const { return last_; }

 public slots:
  /// Starts one pass (incremental: only dirty blocks run). Ignored while running.
  void run();
  void stop();

 signals:
  void started();
  void blockStatus(int blockId, int status, qint64 nanoseconds);
  void finished();
  void logEvent(int level, int blockId, QString block, QString text);

 private:
  class Observer;
  Net* net_ = nullptr;
  EventLog log_;
  std::unique_ptr<Observer> observer_;
  std::unique_ptr<Executor> executor_;
  QFutureWatcher<RunResult> watcher_;
  RunResult last_;
};

}  // namespace inet::designer
