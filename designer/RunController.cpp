#include "RunController.h"

#include <QTimer>

#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <future>

#include "RemoteEngine.h"
#include "logicnet/CrashReport.h"
#include "logicnet/RemoteClient.h"

namespace inet::designer {

class RunController::Observer : public ExecutionObserver {
 public:
  explicit Observer(RunController* c) : c_(c) {}
  void blockStarted(const Block& b) override {
    crash_.blockStarted(b);  // a block that takes the Designer down is named on stderr
    QMetaObject::invokeMethod(c_, "blockStatus", Qt::QueuedConnection, Q_ARG(int, b.id()),
                              Q_ARG(int, static_cast<int>(BlockStatus::Running)), Q_ARG(qint64, 0));
  }
  void blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds d) override {
    crash_.blockFinished(b, s, d);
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
  CrashReport& crash_ = CrashReport::install(2, "imagenet-designer");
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
  if (remote_) {  // the engine's run goes on without this Designer
    disconnect(remote_, nullptr, this, nullptr);
    remote_ = nullptr;
  }
  wasContinuous_ = false;
  stop();
  watcher_.waitForFinished();
}

void RunController::setNet(Net* net) {
  if (remote_) {  // the local copy of the engine's net
    net_ = net;
    executor_.reset();
    remote_->setNet(net);
    updateRemotePorts();
    return;
  }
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

bool RunController::isRunning() const {
  if (remote_) return remoteRunning_ && !betweenPasses_;
  return watcher_.isRunning() && !betweenPasses_;
}

void RunController::setWatched(std::set<int> blockIds) {
  {
    std::lock_guard lock(watchedMutex_);
    watched_ = std::move(blockIds);
  }
  if (remote_) updateRemotePorts();
}

void RunController::endRemoteRun() {
  if (!remoteRunning_) return;
  RunResult r = last_;
  r.status = RunStatus::Cancelled;
  closeRemoteRun(r);
}

void RunController::closeRemoteRun(const RunResult& r, bool showPass) {
  remoteRunning_ = false;
  lockstep_ = lockstepInFlight_ = false;
  last_ = r;
  if (!wasContinuous_) {
    emit finished();
    return;
  }
  continuous_ = wasContinuous_ = false;
  if (showPass) emit finished();
  emit continuousEnded();
}

void RunController::attach(RemoteEngine* engine) {
  if (remote_ == engine) return;
  if (!remote_ && watcher_.isRunning()) {
    stop();
    watcher_.waitForFinished();
  }
  endRemoteRun();  // a run followed on the engine left (it goes on there)
  if (remote_) disconnect(remote_, nullptr, this, nullptr);
  remote_ = engine;
  remoteRunning_ = false;
  continuous_ = wasContinuous_ = false;
  lockstep_ = lockstepInFlight_ = false;
  remoteShown_ = UINT64_MAX;
  remoteHistories_.clear();
  executor_.reset();
  if (!remote_) {
    // The outputs are the engine's (some only as the views it sent): everything runs here again.
    if (net_)
      for (int id : net_->blockIds()) net_->block(id)->markDirty();
    setNet(net_);  // a local executor again
    return;
  }
  connect(remote_, &RemoteEngine::passReport, this, &RunController::remotePass);
  connect(remote_, &RemoteEngine::valueArrived, this, [this](int blockId, const Value&) {
    if (!net_ || !net_->block(blockId)) return;
    if (remoteRunning_) {
      if (watched().count(blockId)) emit blockResult(blockId, net_->block(blockId)->outputValues());
    } else {
      emit resultsArrived();
    }
  });
  connect(remote_, &RemoteEngine::blockProgress, this, &RunController::blockStatus);
  connect(remote_, &RemoteEngine::subNetValuesArrived, this, [this](int n) {
    if (n > 0) emit resultsArrived();
  });
  connect(remote_, &RemoteEngine::historyArrived, this, [this](int blockId, const Value& h) {
    remoteHistories_[blockId] = h;
    if (!remoteRunning_) emit resultsArrived();
  });
  connect(remote_, &RemoteEngine::eventArrived, this, [this](const Event& e) {
    emit logEvent(static_cast<int>(e.level), e.blockId, QString::fromStdString(e.blockName), QString::fromStdString(e.text));
  });
  connect(remote_, &RemoteEngine::refused, this, [this](const QString& what, const QString& why) {
    emit logEvent(static_cast<int>(LogLevel::Warning), -1, {}, tr("The engine refused %1: %2").arg(what, why));
    if (!remoteRunning_ || (what != RemoteEngine::tr("run") && what != RemoteEngine::tr("run continuously"))) return;
    // The run did not start (the engine runs already, say).
    RunResult r;
    r.status = RunStatus::Invalid;
    r.problems.push_back({-1, why.toStdString()});
    closeRemoteRun(r);
  });
  connect(remote_, &RemoteEngine::connectionChanged, this, [this](bool connected, const QString&) {
    if (!connected) endRemoteRun();  // it cannot be followed any more (the engine may go on with it)
  });
  remote_->setNet(net_);
  updateRemotePorts();
}

void RunController::updateRemotePorts() {
  if (!remote_ || !net_) return;
  std::set<int> ids = watched();
  // The net's result, which a run shows when nothing was chosen: the last block with an image.
  const std::vector<int> all = net_->blockIds();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    const Block* b = net_->block(*it);
    if (!b->outputs().empty() && b->outputs()[0].type == type::Image) {
      ids.insert(*it);
      break;
    }
  }
  std::vector<std::string> ports;
  for (int id : ids)
    if (const Block* b = net_->block(id)) {
      for (const auto& o : b->outputs()) ports.push_back(b->name() + "." + o.name);
      if (net_->feedback(id) && b->outputIndex(HistoryOutput) < 0) ports.push_back(b->name() + "." + HistoryOutput);
    }
  remote_->setWatchedPorts(std::move(ports));
}

const Value* RunController::history(int blockId) const {
  if (executor_) return executor_->history(blockId);
  auto it = remoteHistories_.find(blockId);
  return it == remoteHistories_.end() ? nullptr : &it->second;
}

void RunController::engineLost(int blockId, const QString& why) {
  const Block* b = net_ ? net_->block(blockId) : nullptr;
  if (b) emit blockStatus(blockId, static_cast<int>(BlockStatus::Failed), 0);
  emit logEvent(static_cast<int>(LogLevel::Error), b ? blockId : -1, b ? QString::fromStdString(b->name()) : QString(), why);
  if (!remoteRunning_) return;
  RunResult r;
  r.status = RunStatus::Failed;
  r.failures.push_back({b ? blockId : -1, why.toStdString()});
  closeRemoteRun(r, true);  // (the failed pass is shown, then the continuous run's end)
}

namespace {
RunStatus statusOf(const std::string& s) {
  for (auto r : {RunStatus::Failed, RunStatus::Cancelled, RunStatus::Invalid})
    if (s == toString(r)) return r;
  return RunStatus::Done;
}
FeedbackOutcome outcomeOf(const std::string& s) {
  for (auto o : {FeedbackOutcome::LimitReached, FeedbackOutcome::Cancelled, FeedbackOutcome::Failed})
    if (s == toString(o)) return o;
  return FeedbackOutcome::Converged;
}
}  // namespace


void RunController::remotePass(const remote::RemotePass& p) {
  if (!net_) return;
  if (lockstep_ && p.running) return;  // the report that ends the pass's run says the same
  for (const auto& b : p.blocks) {
    if (!net_->block(b.id)) continue;
    // What the engine ran or reused is current: its values are this block's results now.
    if (b.status == BlockStatus::Done || b.status == BlockStatus::Cached) net_->markCurrent(b.id);
    emit blockStatus(b.id, static_cast<int>(b.status), static_cast<qint64>(b.duration.count()));
  }
  RunResult r;
  r.status = statusOf(p.status);
  r.endOfStream = p.endOfStream;
  r.duration = p.duration;
  r.blocksRun = p.blocksRun;
  // "name: text" back to the block it names.
  auto problem = [this](const std::string& line) {
    const auto colon = line.find(": ");
    const Block* b = colon == std::string::npos ? nullptr : net_->blockByName(line.substr(0, colon));
    return Problem{b ? b->id() : -1, b ? line.substr(colon + 2) : line};
  };
  for (const auto& s : p.problems) r.problems.push_back(problem(s));
  for (const auto& s : p.failures) r.failures.push_back(problem(s));
  for (const auto& f : p.feedback) {
    FeedbackResult fr;
    const Block* b = net_->blockByName(f.block);
    fr.block = b ? b->id() : 0;
    fr.blockName = f.block;
    fr.paramNames = f.params;
    fr.outcome = outcomeOf(f.outcome);
    fr.chosen = f.chosen;
    fr.criterion = f.criterion;
    fr.iterations = f.iterations;
    fr.message = f.message;
    r.feedback.push_back(std::move(fr));
  }
  const bool fresh = p.pass != remoteShown_;
  if (p.running) {
    // A pass within a run: shown as it comes for a continuous run, or for passes the engine's
    // own application runs; a single run of this Designer is shown at its end.
    if (remoteRunning_ && !continuous_) return;
    last_ = r;
    remoteShown_ = p.pass;
    ++passes_;
    if (remoteRunning_) {
      betweenPasses_ = true;
      emit finished();
      betweenPasses_ = false;
    } else {
      emit resultsArrived();
    }
    return;
  }
  if (lockstep_) {
    lockstepInFlight_ = false;
    last_ = r;
    remoteShown_ = p.pass;
    if (r.status != RunStatus::Cancelled) ++passes_;
    betweenPasses_ = true;
    emit finished();
    betweenPasses_ = false;
    if (!continuous_ || r.status != RunStatus::Done || r.endOfStream) {
      closeRemoteRun(last_);
      return;
    }
    // The next pass, at most every minimumPeriod() from the start of the last one.
    const qint64 wait = std::max<qint64>(0, minPeriodMs_ - passStart_.elapsed());
    QTimer::singleShot(static_cast<int>(wait), this, [this] {
      if (!lockstep_ || !continuous_ || !remote_) return;
      lockstepInFlight_ = true;
      passStart_.start();
      emit started();  // as each pass of a continuous run here does
      remote_->run();
    });
    return;
  }
  // The report that ends a run.
  const bool ours = remoteRunning_;
  remoteRunning_ = false;
  last_ = r;
  remoteShown_ = p.pass;
  if (!ours) {
    emit resultsArrived();
    return;
  }
  if (wasContinuous_) {
    continuous_ = wasContinuous_ = false;
    if (fresh) {
      ++passes_;
      emit finished();
    }
    emit continuousEnded();
    return;
  }
  if (r.status != RunStatus::Cancelled) ++passes_;
  emit finished();
}

std::set<int> RunController::watched() const {
  std::lock_guard lock(watchedMutex_);
  return watched_;
}

void RunController::run() {
  if (remote_) {
    if (remoteRunning_) return;
    passes_ = 0;
    remoteRunning_ = true;
    emit started();
    remote_->run();
    return;
  }
  if (!executor_ || watcher_.isRunning()) return;
  passes_ = 0;
  if (!clock_.isValid()) clock_.start();
  executor_->update();  // the net as it is now; problems make the pass Invalid, with them
  emit started();
  Executor* ex = executor_.get();
  watcher_.setFuture(QtConcurrent::run([ex] { return ex->run(); }));
}

void RunController::startContinuous() {
  if (remote_) {
    if (remoteRunning_) return;
    passes_ = 0;
    continuous_ = wasContinuous_ = true;
    remoteRunning_ = true;
    clock_.start();
    emit started();
    if (remote_->isIsolated()) {
      // The Designer's own engine runs pass by pass, as a run in this process does: each pass
      // is shown, and the edits made meanwhile taken, before the next one starts.
      lockstep_ = lockstepInFlight_ = true;
      passStart_.start();
      remote_->run();
    } else {
      remote_->startContinuous(minPeriodMs_);
    }
    return;
  }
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
  if (remote_) {  // the engine takes an edit from its next pass
    if (!remoteRunning_) run();
    return;
  }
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
  if (remote_) {
    if (lockstep_ && !lockstepInFlight_) {  // between two passes: the run ends here
      closeRemoteRun(last_);
      return;
    }
    if (remoteRunning_) remote_->stop();
    continuous_ = false;
    return;
  }
  continuous_ = false;
  restartPending_ = false;
  stopRequested_.store(true);
  if (executor_) executor_->cancel();
}

}  // namespace inet::designer
