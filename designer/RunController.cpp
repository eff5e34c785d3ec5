#include "RunController.h"

#include <QtConcurrent/QtConcurrentRun>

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
  }

 private:
  RunController* c_;
};

RunController::RunController(QObject* parent) : QObject(parent), observer_(std::make_unique<Observer>(this)) {
  connect(&watcher_, &QFutureWatcher<RunResult>::finished, this, [this] {
    last_ = watcher_.result();
    emit finished();
  });
  log_.subscribe([this](const Event& e) {
    QMetaObject::invokeMethod(this, "logEvent", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(e.level)),
                              Q_ARG(int, e.blockId), Q_ARG(QString, QString::fromStdString(e.blockName)),
                              Q_ARG(QString, QString::fromStdString(e.text)));
  });
}

RunController::~RunController() {
  stop();
  watcher_.waitForFinished();
}

void RunController::setNet(Net* net) {
  if (isRunning()) return;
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

void RunController::run() {
  if (!executor_ || isRunning()) return;
  emit started();
  Executor* ex = executor_.get();
  watcher_.setFuture(QtConcurrent::run([ex] { return ex->run(); }));
}

void RunController::stop() {
  if (executor_) executor_->cancel();
}

}  // namespace inet::designer
