#include "EngineProcess.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMetaObject>
#include <QSettings>
#include <QtConcurrent>
#include <unistd.h>

#include "RemoteEngine.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"

namespace inet::designer {

EngineProcess::Limits EngineProcess::savedLimits() {
  QSettings s("ImageNets", "Designer");
  Limits l;
  l.memoryLimitMiB = std::max(0, s.value("engineMemoryLimitMiB", 0).toInt());
  l.blockTimeLimitSeconds = std::max(0, s.value("engineBlockTimeLimitSeconds", 60).toInt());
  return l;
}

void EngineProcess::saveLimits(const Limits& l) {
  QSettings s("ImageNets", "Designer");
  s.setValue("engineMemoryLimitMiB", l.memoryLimitMiB);
  s.setValue("engineBlockTimeLimitSeconds", l.blockTimeLimitSeconds);
}

int EngineProcess::defaultMemoryLimitMiB() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  const long long mib = pages > 0 && page > 0 ? static_cast<long long>(pages) * page / (1024 * 1024) : 4096;
  return static_cast<int>(std::max<long long>(1024, mib * 3 / 4));
}

EngineProcess::EngineProcess(QObject* parent) : QObject(parent), limits_(savedLimits()) {
  qRegisterMetaType<inet::remote::EngineExit>();
}

EngineProcess::~EngineProcess() { stop(); }

int EngineProcess::pid() const { return child_ ? child_->pid() : 0; }

void EngineProcess::stop() {
  if (starting_) {
    startWatcher_->waitForFinished();
    starting_ = false;
  }
  remote_.reset();  // the client first: the engine's service then ends at once
  if (child_) child_->stop();
  child_.reset();
}

void EngineProcess::setLimits(const Limits& l) {
  limits_ = l;
  if (!child_) return;
  // The running engine has the old limits: the next run starts one with the new ones.
  stop();
}

std::unique_ptr<remote::ChildEngine> EngineProcess::makeChild() {
  remote::ChildEngineOptions o;
  o.memoryLimitMiB = static_cast<std::size_t>(limits_.memoryLimitMiB > 0 ? limits_.memoryLimitMiB : defaultMemoryLimitMiB());
  o.blockTimeLimit = std::chrono::seconds(limits_.blockTimeLimitSeconds);
  auto child = std::make_unique<remote::ChildEngine>(o);
  const quint64 gen = ++generation_;
  child->setExitHandler([this, gen](const remote::EngineExit& x) {
    QMetaObject::invokeMethod(
        this, [this, gen, x] { if (gen == generation_) emit ended(x); }, Qt::QueuedConnection);
  });
  return child;
}

RemoteEngine* EngineProcess::attachClient(const QString& fileName) {
  remote_ = std::make_unique<RemoteEngine>(QString::fromStdString(child_->address()), QString(), true,
                                           child_->sharedMemoryFd());
  remote_->setFileName(fileName);  // (the run controller attached to it gives it the net)
  return remote_.get();
}

void EngineProcess::startInBackground() {
  if (starting_ || (child_ && child_->isRunning())) return;
  stop();
  child_ = makeChild();
  starting_ = true;
  if (!startWatcher_) {
    startWatcher_ = new QFutureWatcher<QString>(this);
    connect(startWatcher_, &QFutureWatcher<QString>::finished, this, [this] {
      if (!starting_) return;  // engine() took it already
      starting_ = false;
      const QString why = startWatcher_->result();
      if (!why.isEmpty() || !child_) {
        child_.reset();
        emit failed(why.isEmpty() ? tr("stopped while it started") : why);
        return;
      }
      try {
        attachClient(fileName_);
      } catch (const std::exception& e) {
        stop();
        emit failed(QString::fromStdString(e.what()));
        return;
      }
      emit ready();
    });
  }
  remote::ChildEngine* child = child_.get();
  QElapsedTimer* clock = new QElapsedTimer;
  clock->start();
  startWatcher_->setFuture(QtConcurrent::run([this, child, clock] {
    QString why;
    try {
      child->start();
    } catch (const std::exception& e) {
      why = QString::fromStdString(e.what());
    }
    lastStartMs_ = clock->elapsed();
    delete clock;
    return why;
  }));
}

RemoteEngine* EngineProcess::engine(Net* net, const QString& fileName) {
  if (starting_) {  // a start in the background: waited for, and taken here
    startWatcher_->waitForFinished();
    starting_ = false;
    const QString why = startWatcher_->result();
    if (!why.isEmpty() || !child_ || !child_->isRunning()) {
      child_.reset();
      throw Error(why.isEmpty() ? "the engine process ended as it started" : why.toStdString());
    }
    net_ = net;
    fileName_ = fileName;
    attachClient(fileName);
    return remote_.get();
  }
  if (remote_ && child_ && child_->isRunning()) {
    net_ = net;  // (the run controller gives it the net it shows)
    fileName_ = fileName;
    remote_->setFileName(fileName);
    return remote_.get();
  }
  return startFor(net, fileName);
}

RemoteEngine* EngineProcess::startFor(Net* net, const QString& fileName) {
  QElapsedTimer clock;
  clock.start();
  stop();
  net_ = net;
  fileName_ = fileName;
  child_ = makeChild();
  child_->start();  // throws with the engine's words
  attachClient(fileName);
  lastStartMs_ = clock.elapsed();
  return remote_.get();
}

RemoteEngine* EngineProcess::restart(QString* why) {
  // The run controller may still hold the old client: it goes once the event loop has run.
  if (remote_) remote_.release()->deleteLater();
  if (child_) child_->stop();
  try {
    return startFor(net_, fileName_);
  } catch (const std::exception& e) {
    if (why) *why = QString::fromStdString(e.what());
    stop();
    return nullptr;
  }
}

}  // namespace inet::designer
