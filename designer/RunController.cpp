#include "RunController.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>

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

RunController::RunController(QObject* parent) : QObject(parent), observer_(std::make_unique<Observer>(this)) {
  connect(&watcher_, &QFutureWatcher<RunResult>::finished, this, [this] {
    last_ = watcher_.result();
    if (last_.status != RunStatus::Cancelled) ++passes_;
    const bool again = continuous_ && last_.status == RunStatus::Done && !last_.endOfStream;
    if (!again) continuous_ = false;
    emit finished();
    if (again && continuous_) {
      // Through the event loop: the viewers repaint and input is handled between two passes.
      const qint64 wait = std::max<qint64>(0, passStarted_ + minPeriodMs_ - clock_.elapsed());
      QTimer::singleShot(static_cast<int>(wait), this, [this] { nextPass(); });
    } else if (!again && wasContinuous_) {
      wasContinuous_ = false;
      emit continuousEnded();
    }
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
  continuous_ = false;  // a continuous run ends with the net it ran (continuousEnded() follows)
  net_ = net;
  executor_.reset();
  if (net_) {
    RunOptions o;
    o.designer = true;
    o.observer = observer_.get();
    o.log = &log_;
    executor_ = std::make_unique<Executor>(*net_, o);
  }
}

bool RunController::isRunning() const { return watcher_.isRunning(); }

void RunController::setWatched(std::set<int> blockIds) {
  std::lock_guard lock(watchedMutex_);
  watched_ = std::move(blockIds);
}

std::set<int> RunController::watched() const {
  std::lock_guard lock(watchedMutex_);
  return watched_;
}

void RunController::run() {
  if (!executor_ || isRunning()) return;
  if (!continuous_) passes_ = 0;
  if (!clock_.isValid()) clock_.start();
  passStarted_ = clock_.elapsed();
  emit started();
  Executor* ex = executor_.get();
  watcher_.setFuture(QtConcurrent::run([ex] { return ex->run(); }));
}

void RunController::startContinuous() {
  if (!executor_ || isRunning()) return;
  passes_ = 0;
  continuous_ = true;
  wasContinuous_ = true;
  clock_.start();
  run();
}

void RunController::nextPass() {
  if (!continuous_) {  // stopped between two passes
    if (wasContinuous_) {
      wasContinuous_ = false;
      emit continuousEnded();
    }
    return;
  }
  if (!executor_) {
    continuous_ = wasContinuous_ = false;
    emit continuousEnded();
    return;
  }
  run();
}

double RunController::passesPerSecond() const {
  if (!clock_.isValid() || passes_ == 0) return 0;
  const double s = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  return s > 0 ? passes_ / s : 0;
}

void RunController::stop() {
  continuous_ = false;
  if (executor_) executor_->cancel();
}

}  // namespace inet::designer
