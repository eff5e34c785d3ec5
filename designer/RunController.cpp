#include "RunController.h"

#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <future>

namespace inet::designer {

class RunController::Observer : public ExecutionObserver {
 public:
  explicit Observer(RunController* c) : c_(c) {}
  void blockStarted(const Block& b) override {
    QMetaObject::invokeMethod(c_, "blockStatus", Qt::QueuedConnection, Q_ARG(int, b.id()),
                              Q_ARG(int, static_cast<int>(BlockStatus::Running)), Q_ARG(qint64, 0));
  }
  void blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds d) override {
    QMetaObject::invokeMethod(c_, "blockStatus", Qt::QueuedConnection, Q_ARG(int, b.id()),
                              Q_ARG(int, static_cast<int>(s)), Q_ARG(qint64, static_cast<qint64>(d.count())));
    if (s != BlockStatus::Done) return;
    {
      std::lock_guard lock(c_->watchedMutex_);
      if (!c_->watched_.count(b.id())) return;
    }
    // On the block's own thread, right after its process(): nothing writes its outputs now, so
    // the copies are consistent; they keep the payloads alive until the GUI has shown them.
    std::vector<Value> outputs = b.outputValues();
    RunController* c = c_;
    QMetaObject::invokeMethod(
        c_, [c, id = b.id(), outputs = std::move(outputs)] { emit c->blockResult(id, outputs); }, Qt::QueuedConnection);
  }

 private:
  RunController* c_;
};

// The GUI thread's turn between two passes of a continuous run: each pass's end is handed to
// it, and the next pass waits until it has been handled (or the run is stopped meanwhile).
class RunController::PassHandshake : public PassObserver {
 public:
  PassHandshake(RunController* c, std::atomic<bool>* stop) : c_(c), stop_(stop) {}
  bool afterPass(std::uint64_t, const RunResult& r) override {
    auto handled = std::make_shared<std::promise<bool>>();
    std::future<bool> again = handled->get_future();
    QMetaObject::invokeMethod(
        c_, [c = c_, r, handled] { handled->set_value(c->passEnded(r)); }, Qt::QueuedConnection);
    // A stop() while the GUI thread is busy ends the wait: the pass's end is still shown.
    while (again.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready)
      if (stop_->load()) return false;
    return again.get();
  }

 private:
  RunController* c_;
  std::atomic<bool>* stop_;
};

RunController::RunController(QObject* parent) : QObject(parent), observer_(std::make_unique<Observer>(this)) {
  connect(&watcher_, &QFutureWatcher<RunResult>::finished, this, [this] {
    if (wasContinuous_) {  // each pass was handled by passEnded() already
      betweenPasses_ = false;
      continuous_ = wasContinuous_ = false;
      emit continuousEnded();
      return;
    }
    if (restartPending_) {  // cancelled for an edit: the next pass shows its results
      restartPending_ = false;
      run();
      return;
    }
    last_ = watcher_.result();
    if (last_.status != RunStatus::Cancelled) ++passes_;
    if (executor_) executor_->publish();
    emit finished();
  });
  log_.subscribe([this](const Event& e) {
    QMetaObject::invokeMethod(this, "logEvent", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(e.level)),
                              Q_ARG(int, e.blockId), Q_ARG(QString, QString::fromStdString(e.blockName)),
                              Q_ARG(QString, QString::fromStdString(e.text)));
  });
}

RunController::~RunController() {
  wasContinuous_ = false;
  stop();
  watcher_.waitForFinished();
}

void RunController::setNet(Net* net) {
  if (isRunning()) return;
  if (watcher_.isRunning()) {  // a continuous run between two passes: it ends with its net
    stop();
    watcher_.waitForFinished();
  }
  continuous_ = false;  // a continuous run ends with the net it ran (continuousEnded() follows)
  net_ = net;
  executor_.reset();
  if (net_) {
    RunOptions o;
    o.designer = true;
    o.detached = true;
    o.observer = observer_.get();
    o.log = &log_;
    executor_ = std::make_unique<Executor>(*net_, o);
  }
}

bool RunController::isRunning() const { return watcher_.isRunning() && !betweenPasses_; }

void RunController::setWatched(std::set<int> blockIds) {
  std::lock_guard lock(watchedMutex_);
  watched_ = std::move(blockIds);
}

std::set<int> RunController::watched() const {
  std::lock_guard lock(watchedMutex_);
  return watched_;
}

void RunController::run() {
  if (!executor_ || watcher_.isRunning()) return;
  passes_ = 0;
  if (!clock_.isValid()) clock_.start();
  executor_->update();  // the net as it is now; problems make the pass Invalid, with them
  emit started();
  Executor* ex = executor_.get();
  watcher_.setFuture(QtConcurrent::run([ex] { return ex->run(); }));
}

void RunController::startContinuous() {
  if (!executor_ || watcher_.isRunning()) return;
  passes_ = 0;
  continuous_ = true;
  wasContinuous_ = true;
  stopRequested_.store(false);
  clock_.start();
  executor_->update();
  emit started();
  Executor* ex = executor_.get();
  Passes passes = Passes::untilCancelled();
  passes.minPeriod = std::chrono::milliseconds(minPeriodMs_);
  watcher_.setFuture(QtConcurrent::run([this, ex, passes] {
    PassHandshake handshake(this, &stopRequested_);
    return ex->run(passes, &handshake);
  }));
}

void RunController::restart() {
  if (!watcher_.isRunning()) {
    run();
  } else if (!wasContinuous_) {
    restartPending_ = true;
    if (executor_) executor_->cancel();
  }
}

bool RunController::passEnded(const RunResult& r) {
  betweenPasses_ = true;
  if (executor_) executor_->publish();
  last_ = r;
  if (r.status != RunStatus::Cancelled) ++passes_;
  bool again = continuous_ && r.status == RunStatus::Done && !r.endOfStream;
  if (!again) continuous_ = false;
  emit finished();
  again = again && continuous_;  // finished()'s handlers may have stopped the run
  if (again && executor_) executor_->update();  // the edits made during the pass: the next one has them
  betweenPasses_ = false;
  if (again) emit started();  // the worker starts the next pass once this returns
  return again;
}

double RunController::passesPerSecond() const {
  if (!clock_.isValid() || passes_ == 0) return 0;
  const double s = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  return s > 0 ? passes_ / s : 0;
}

void RunController::stop() {
  continuous_ = false;
  restartPending_ = false;
  stopRequested_.store(true);
  if (executor_) executor_->cancel();
}

}  // namespace inet::designer
