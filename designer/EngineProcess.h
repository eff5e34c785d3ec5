#pragma once
// The Designer's own engine process (Run > Run in a separate process): nets run in
// an inet-run child attached through the engine service on a private Unix socket, so that a
// block that crashes, hangs past the time limit or exhausts the memory limit takes that process
// down, never the Designer. When it goes, the block that did it is told and a new engine is
// started at once.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "logicnet/ChildEngine.h"

namespace inet {
class Net;
}

namespace inet::designer {

class RemoteEngine;

class EngineProcess : public QObject {
  Q_OBJECT
 public:
  struct Limits {
    int memoryLimitMiB = 0;      ///< 0: three quarters of the machine's memory
    int blockTimeLimitSeconds = 60;  ///< 0: none
  };
  /// The limits the settings hold (Run > Engine limits...).
  static Limits savedLimits();
  static void saveLimits(const Limits& l);
  /// The memory limit that 0 stands for: three quarters of the machine's memory, at least 1 GiB.
  static int defaultMemoryLimitMiB();

  explicit EngineProcess(QObject* parent = nullptr);
  ~EngineProcess() override;

  /// Starts the engine process on a thread of its own (when none runs or starts): ready() or
  /// failed() follow. The first run then finds it serving.
  void startInBackground();
  /// A start began by startInBackground() is going on.
  bool isStarting() const { return starting_; }
  /// The engine, started for `net` (saved in `fileName`) when none runs (waiting for one that
  /// starts in the background): the client attached to it. Throws inet::Error when the engine
  /// does not start.
  RemoteEngine* engine(Net* net, const QString& fileName);
  /// The engine attached now (nullptr: none runs).
  RemoteEngine* current() const { return remote_.get(); }
  /// Ends the engine process (the next engine() starts one).
  void stop();
  /// The limits from now on (the engine running is started again with them).
  void setLimits(const Limits& l);
  const Limits& limits() const { return limits_; }
  int pid() const;
  /// Milliseconds the last start took.
  qint64 lastStartMs() const { return lastStartMs_.load(); }

 signals:
  /// The engine process ended under the Designer, on the GUI thread. The RemoteEngine of it is
  /// still current() (for the run controller to leave it); call restart() next.
  void ended(const inet::remote::EngineExit& exit);
  /// A start in the background is done: current() is the engine (ready), or it failed (why).
  void ready();
  void failed(const QString& why);

 public:
  /// After ended(): a new engine for the same net, or nullptr with `why` when it does not start.
  RemoteEngine* restart(QString* why);

 private:
  RemoteEngine* startFor(Net* net, const QString& fileName);
  std::unique_ptr<remote::ChildEngine> makeChild();
  /// The client of a child that serves.
  RemoteEngine* attachClient(const QString& fileName);
  bool starting_ = false;
  QFutureWatcher<QString>* startWatcher_ = nullptr;
  Limits limits_;
  std::unique_ptr<remote::ChildEngine> child_;
  std::unique_ptr<RemoteEngine> remote_;
  Net* net_ = nullptr;
  QString fileName_;
  std::atomic<qint64> lastStartMs_{0};  // (written by a start in the background)
  quint64 generation_ = 0;  // of the child: an exit of an older one is not told
};

}  // namespace inet::designer

Q_DECLARE_METATYPE(inet::remote::EngineExit)
