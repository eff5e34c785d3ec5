#include "RemoteEngine.h"

#include <QStringList>
#include <algorithm>

#include "SubNetNavigator.h"
#include "logicnet/NetFile.h"
#include "logicnet/Param.h"

namespace inet::designer {

using namespace std::chrono_literals;

RemoteEngine::RemoteEngine(const QString& address, const QString& token, bool isolated, int sharedMemoryFd, QObject* parent)
    : QObject(parent), address_(address), isolated_(isolated) {
  remote::ClientOptions o;
  o.token = token.toStdString();
  o.sharedMemoryFd = sharedMemoryFd;
  o.timeout = 3s;  // a call to a lost engine gives up soon (detaching waits for the one going on)
  o.quiet = isolated;  // the Designer's own engine: its log says what the Designer did, not the engine
  client_ = std::make_unique<remote::Client>(address.toStdString(), o);
  net_ = client_->net();  // throws when the engine is not there or refuses the token
  host_ = QString::fromStdString(net_.host);
  worker_ = std::thread([this] {
    std::unique_lock lock(m_);
    for (;;) {
      cv_.wait(lock, [this] { return quit_ || !calls_.empty(); });
      if (quit_) return;
      auto [call, what] = std::move(calls_.front());
      calls_.pop_front();
      lock.unlock();
      try {
        call();
      } catch (const remote::RemoteError& e) {
        const QString why = QString::fromStdString(e.what());
        if (e.kind() == remote::RemoteError::Kind::Unavailable)
          QMetaObject::invokeMethod(this, [this, why] { lost(why); }, Qt::QueuedConnection);
        else
          QMetaObject::invokeMethod(this, [this, what, why] { emit refused(what, why); }, Qt::QueuedConnection);
      } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        QMetaObject::invokeMethod(this, [this, what, why] { emit refused(what, why); }, Qt::QueuedConnection);
      }
      lock.lock();
    }
  });
  replaceTimer_.setSingleShot(true);
  replaceTimer_.setInterval(200);
  connect(&replaceTimer_, &QTimer::timeout, this, [this] {
    if (!local_) return;
    if (!connected_) {
      editedWhileLost_ = true;
      return;
    }
    sendNet(tr("the edited net"));
  });
  setsTimer_.setSingleShot(true);
  setsTimer_.setInterval(0);
  connect(&setsTimer_, &QTimer::timeout, this, &RemoteEngine::flushSets);
  retryTimer_.setInterval(1000);
  connect(&retryTimer_, &QTimer::timeout, this, &RemoteEngine::retry);
  openWatch();
}

RemoteEngine::~RemoteEngine() {
  if (local_) local_->unobserve(observer_);
  {
    std::lock_guard lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  worker_.join();
  watch_.reset();  // (made and replaced on the worker's thread)
}

void RemoteEngine::post(std::function<void()> call, QString what) {
  flushSets();
  {
    std::lock_guard lock(m_);
    calls_.emplace_back(std::move(call), std::move(what));
  }
  cv_.notify_one();
}

void RemoteEngine::setNet(Net* net) {
  if (local_) local_->unobserve(observer_);
  local_ = net;
  if (local_) observer_ = local_->observe([this](const NetChange& c) { netChanged(c); });
  if (local_ && isolated_) {
    // Another net (a sub-net level entered or left, another file): nothing of the engine's
    // results is its, however alike the blocks are, as a new executor here has none.
    replaceTimer_.stop();
    sendNet(tr("the net"), true);
  }
}

void RemoteEngine::flushSets() {
  setsTimer_.stop();
  if (pendingSets_.empty()) return;
  auto sets = std::move(pendingSets_);
  pendingSets_.clear();
  QStringList names;
  for (const auto& a : sets) names << QString::fromStdString(a.first);
  post([this, sets] { client_->set(sets); }, names.join(", "));
}

void RemoteEngine::sendNet(const QString& what, bool allDirty) {
  if (!local_) return;
  const std::string text = saveNetToString(*local_);
  // The net's own file first (a sub-net shown alone), else the document's.
  std::string file = isolated_ ? local_->fileName() : std::string();
  if (isolated_ && file.empty()) file = fileName_.toStdString();
  // The blocks this copy will compute again (a sub-net whose file was saved): so will the engine.
  std::vector<int> dirty;
  if (isolated_)
    for (int id : local_->blockIds())
      if (allDirty || local_->block(id)->isDirty()) dirty.push_back(id);
  post([this, text, file, quiet = isolated_, dirty] { client_->replaceNet(text, "designer.inet", file, quiet, dirty); }, what);

}

void RemoteEngine::applyParams(const std::vector<remote::RemotePass::ParamChange>& changes) {
  if (!local_ || changes.empty()) return;
  applying_ = true;
  for (const auto& c : changes) {
    Block* b = local_->blockByName(c.block);
    if (!b || !b->findParam(c.param)) continue;
    try {
      if (formatParam(b->paramValue(c.param)) != c.value) b->setParamText(c.param, c.value);
    } catch (const std::exception&) {
      // A value this Designer's block refuses (another version of the plug-in): kept as it is.
    }
  }
  applying_ = false;
}

void RemoteEngine::netChanged(const NetChange& c) {
  if (c.kind == NetChange::Kind::Destroyed) {
    local_ = nullptr;
    return;
  }
  if (applying_) return;  // the engine's own change, coming back
  if (!connected_) {
    editedWhileLost_ = true;
    return;
  }
  if (c.kind == NetChange::Kind::ParamChanged && !replaceTimer_.isActive()) {
    const Block* b = local_->block(c.block);
    if (!b || !b->findParam(c.param)) return;
    const std::string name = b->name() + "." + c.param, text = formatParam(b->paramValue(c.param));
    auto same = std::find_if(pendingSets_.begin(), pendingSets_.end(), [&](const auto& a) { return a.first == name; });
    if (same != pendingSets_.end()) same->second = text;
    else pendingSets_.emplace_back(name, text);
    setsTimer_.start();
    return;
  }
  replaceTimer_.start();  // blocks, links, rules, layout: the whole net, once the edits settle
}

void RemoteEngine::setWatchedPorts(std::vector<std::string> ports) {
  std::sort(ports.begin(), ports.end());
  ports.erase(std::unique(ports.begin(), ports.end()), ports.end());
  if (ports.size() > 64) ports.resize(64);  // what one stream may watch
  if (ports == ports_) return;
  ports_ = std::move(ports);
  if (connected_ && !isolated_) openWatch();  // (the Designer's own engine sends every value)
}

void RemoteEngine::openWatch() {
  const std::uint64_t gen = ++generation_;
  remote::WatchOptions o;
  o.events = true;
  o.passes = true;
  o.ports = ports_;
  o.progress = true;  // a long pass shows which blocks run (and, mirrored, each result as it comes)
  if (isolated_) {
    // The Designer's own engine: every value of every pass, as it is, as a run in this process
    // would leave it.
    o.mirror = true;
    o.encoding = remote::ImageEncoding::Raw;
    o.maxRate = 0;
  } else {
    o.encoding = remote::ImageEncoding::Png;
    o.maxRate = 25;
  }
  remote::WatchHandler h;
  // The stream's thread decodes; the GUI thread gets the news, in order.
  h.value = [this, gen](const remote::RemoteValue& v) {
    Value value = v.toValue();
    QMetaObject::invokeMethod(
        this,
        [this, gen, port = v.port, value] {
          if (gen != generation_ || !local_) return;
          const auto dot = port.find('.');
          Block* b = local_->blockByName(port.substr(0, dot));
          if (!b) return;
          if (port.compare(dot + 1, std::string::npos, HistoryOutput) == 0 && b->outputIndex(HistoryOutput) < 0) {
            emit historyArrived(b->id(), value);
            return;
          }
          if (!local_->showResult(b->id(), port.substr(dot + 1), value)) return;
          emit valueArrived(b->id(), value);
        },
        Qt::QueuedConnection);
  };
  h.pass = [this, gen](const remote::RemotePass& p) {
    QMetaObject::invokeMethod(
        this,
        [this, gen, p] {
          if (gen != generation_) return;
          applyParams(p.paramsChanged);
          emit passReport(p);
        },
        Qt::QueuedConnection);
  };
  h.progress = [this, gen](const remote::RemoteProgress& p) {
    QMetaObject::invokeMethod(
        this,
        [this, gen, p] {
          if (gen != generation_ || !local_) return;
          for (const auto& b : p.blocks)
            if (local_->block(b.id))
              emit blockProgress(b.id, static_cast<int>(b.status), static_cast<qint64>(b.duration.count()));
        },
        Qt::QueuedConnection);
  };
  h.event = [this, gen](const Event& e) {
    QMetaObject::invokeMethod(
        this, [this, gen, e] { if (gen == generation_) emit eventArrived(e); }, Qt::QueuedConnection);
  };
  h.ended = [this, gen](const std::string& why) {
    if (why.empty()) return;  // ended by this side
    QMetaObject::invokeMethod(
        this, [this, gen, w = QString::fromStdString(why)] { if (gen == generation_) lost(w); }, Qt::QueuedConnection);
  };
  // In order with the calls: a net sent before names the ports watched now.
  post(
      [this, o, h] {
        watch_.reset();
        watch_ = client_->watch(o, h);
      },
      tr("the watch of the results"));
}

void RemoteEngine::lost(const QString& why) {
  if (!connected_) return;
  connected_ = false;
  if (isolated_) return;  // its owner sees the process end and starts another
  emit connectionChanged(false, why);
  retryTimer_.start();
}

void RemoteEngine::retry() {
  if (retrying_ || connected_) return;
  retrying_ = true;
  post(
      [this] {
        bool ok = false;
        try {
          ok = client_->waitForEngine(800ms) && !client_->net().text.empty();
        } catch (const std::exception&) {
        }
        QMetaObject::invokeMethod(
            this,
            [this, ok] {
              retrying_ = false;
              if (!ok || connected_) return;
              connected_ = true;
              retryTimer_.stop();
              // The Designer's copy is what the configurator worked on meanwhile: the engine gets it.
              if (editedWhileLost_ && local_) {
                editedWhileLost_ = false;
                sendNet(tr("the net edited while the engine was away"));
              }
              openWatch();
              emit connectionChanged(true, {});
            },
            Qt::QueuedConnection);
      },
      tr("reconnect"));
}

void RemoteEngine::showSubNetValues(const std::string& block, const Net* into) {
  const std::string file = into ? into->fileName() : std::string();
  post(
      [this, block, into, file] {
        std::vector<std::pair<std::string, Value>> got;
        for (const remote::RemoteValue& v : client_->values({block + "/*.*"}))
          if (!v.empty) got.emplace_back(v.port.substr(block.size() + 1), v.toValue());
        QMetaObject::invokeMethod(
            this,
            [this, into, file, got = std::move(got)] {
              // (Left again meanwhile: another net, or another level's.)
              if (!local_ || local_ != into || local_->fileName() != file) return;
              int n = 0;
              for (const auto& [port, value] : got) {
                const auto dot = port.find('.');
                if (Block* b = local_->blockByName(port.substr(0, dot)))
                  n += local_->showResult(b->id(), port.substr(dot + 1), value);
              }
              emit subNetValuesArrived(n);
            },
            Qt::QueuedConnection);
      },
      tr("the values inside %1").arg(QString::fromStdString(block)));
}

void RemoteEngine::run() {
  flushEdits();
  // A sub-net block of the copy marked to run again with no edit the engine heard of (its file
  // was saved at its own level): the engine is told.
  if (isolated_ && local_ && !replaceTimer_.isActive())
    for (int id : local_->blockIds())
      if (local_->block(id)->isDirty() && runsSubNet(local_->block(id)->type())) {
        sendNet(tr("the net"));
        break;
      }
  // The edits made just before (Live) go with the run, in one call.
  setsTimer_.stop();
  auto sets = std::move(pendingSets_);
  pendingSets_.clear();
  const QString what = sets.empty() ? tr("run") : tr("run with %1").arg(QString::fromStdString(sets.front().first));
  post([this, sets] { client_->run({.mode = remote::Client::RunMode::Once, .set = sets}); }, what);
}

void RemoteEngine::flushEdits() {
  if (!replaceTimer_.isActive()) return;  // edits not sent yet belong to the run that starts
  replaceTimer_.stop();
  emit replaceTimer_.timeout({});
}

void RemoteEngine::startContinuous(int minPeriodMs) {
  flushEdits();
  post([this, minPeriodMs] { client_->run(remote::Client::RunMode::Continuously, 0, std::chrono::milliseconds(minPeriodMs)); },
       tr("run continuously"));
}

void RemoteEngine::stop() {
  post([this] { client_->stop(); }, tr("stop"));
}

}  // namespace inet::designer
