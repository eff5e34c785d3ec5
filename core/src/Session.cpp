#include "logicnet/Session.h"

#include "CoreBlocks.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"

namespace inet {

namespace {
// The session's lock, taken only once the session is shared (an unshared one is single-threaded).
std::unique_lock<std::mutex> lockIfShared(std::mutex& m, bool shared) {
  return shared ? std::unique_lock(m) : std::unique_lock(m, std::defer_lock);
}
}  // namespace

std::pair<std::string, std::string> splitBlockDot(std::string_view text) {
  auto dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == text.size())
    throw Error("'" + std::string(text) + "' must be BLOCK.NAME (a block's name, a dot, a port or parameter)");
  return {std::string(text.substr(0, dot)), std::string(text.substr(dot + 1))};
}

void injectInput(Block& netInput, Value v) {
  auto* in = dynamic_cast<NetInputBlock*>(&netInput);
  if (!in) throw Error("block '" + netInput.name() + "' is a " + netInput.type() + ", not a " + NetInputType);
  in->inject(std::move(v));
}

Session::Session(const std::string& netFile, RunOptions options) : options_(options) {
  PluginManager::loadGlobalOnce();
  net_ = loadNet(netFile, BlockRegistry::global());
  init();
}

Session::Session(std::unique_ptr<Net> net, RunOptions options) : net_(std::move(net)), options_(options) { init(); }

void Session::init() {
  if (!net_) throw Error("Session: no net");
  if (!options_.log) {
    ownLog_ = std::make_unique<EventLog>();
    options_.log = ownLog_.get();
  }
  log_ = options_.log;
  executor_ = std::make_unique<Executor>(*net_, options_);
}

Session::~Session() {
  stop();
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  runChanged_.notify_all();
  if (runner_.joinable()) runner_.join();
}

void Session::set(std::string_view blockDotParam, std::string_view value) {
  if (!isShared()) {
    net_->setParamText(blockDotParam, value);
    return;
  }
  std::lock_guard lock(mutex_);
  net_->setParamText(blockDotParam, value);
  notifyChanged(std::string(blockDotParam) + " = " + std::string(value));
}

void Session::setInput(std::string_view input, Value value) {
  auto lock = lockIfShared(mutex_, isShared());
  std::string names;
  for (int id : net_->blockIds())
    if (auto* in = dynamic_cast<NetInputBlock*>(net_->block(id))) {
      if (in->portName() == input) {
        in->inject(std::move(value));
        return;
      }
      names += (names.empty() ? "" : ", ") + in->portName();
    }
  throw Error("the net has no input named '" + std::string(input) + "'" +
              (names.empty() ? std::string(" (it has no Net/Input blocks)") : " (its inputs: " + names + ")"));
}

RunResult Session::run() { return isShared() ? runShared(Passes::once(), nullptr, false) : executor_->run(); }

RunResult Session::run(const Passes& passes, PassObserver* observer) {
  return isShared() ? runShared(passes, observer, false) : executor_->run(passes, observer);
}

void Session::cancel() { executor_->cancel(); }

Value Session::output(std::string_view blockDotPort) const {
  auto [name, port] = splitBlockDot(blockDotPort);
  auto lock = lockIfShared(mutex_, isShared());
  Block* b = net_->blockByName(name);
  if (!b) throw Error("no block named '" + name + "' in the net");
  if (port == HistoryOutput && net_->feedback(b->id()) && b->outputIndex(port) < 0) {
    if (const Value* h = executor_->history(b->id())) return *h;
  }
  return b->output(port);
}

// --- Sharing ------------------------------------------------------------------------------

// Brings the executor's copy up to date before each pass and hands the results back after
// it, under the session's lock, around the caller's own observer.
class Session::Hooks : public PassObserver {
 public:
  Hooks(Session& s, const Passes& passes, PassObserver* inner, bool onRunner)
      : s_(s), passes_(passes), inner_(inner), onRunner_(onRunner) {}
  bool beforePass(std::uint64_t pass) override {
    // The caller's observer first: what it feeds in (setInput) belongs to this pass.
    if (inner_ && !inner_->beforePass(pass)) return false;
    std::lock_guard lock(s_.mutex_);
    if (s_.stopRequested_) return false;
    s_.executor_->update();  // problems make the pass Invalid, which ends the run
    for (SessionListener* l : s_.listeners_) l->passStarted(*s_.net_, s_.executor_->passes());
    return true;
  }
  bool afterPass(std::uint64_t pass, const RunResult& r) override {
    {
      std::lock_guard lock(s_.mutex_);
      s_.executor_->publish();
      // (The executor's own reasons to end the run, as Executor::run() has them.)
      const bool last = s_.stopRequested_ || r.status == RunStatus::Invalid || r.status == RunStatus::Cancelled ||
                        r.endOfStream || (r.status == RunStatus::Failed && passes_.stopOnFailure) ||
                        (passes_.limit > 0 && pass + 1 >= passes_.limit) ||
                        (passes_.limit == 0 && !passes_.unbounded && !s_.executor_->hasStream());
      // Once told that the run ends, a client may start the next: the runner takes it next.
      if (last && onRunner_) s_.ending_ = true;
      for (SessionListener* l : s_.listeners_) l->passFinished(*s_.net_, *s_.executor_, r, last);
      if (s_.stopRequested_) return false;
    }
    return !inner_ || inner_->afterPass(pass, r);
  }

 private:
  Session& s_;
  Passes passes_;
  PassObserver* inner_;
  bool onRunner_;
};

// The executor's observer of a shared session: the caller's own (RunOptions::observer), then
// the listeners.
class Session::BlockHooks : public ExecutionObserver {
 public:
  BlockHooks(Session& s, ExecutionObserver* inner) : s_(s), inner_(inner) {}
  void blockStarted(const Block& b) override {
    if (inner_) inner_->blockStarted(b);
    std::shared_lock lock(s_.blockMutex_);
    for (SessionListener* l : s_.blockListeners_) l->blockStarted(b);
  }
  void blockFinished(const Block& b, BlockStatus st, std::chrono::nanoseconds d) override {
    if (inner_) inner_->blockFinished(b, st, d);
    std::shared_lock lock(s_.blockMutex_);
    for (SessionListener* l : s_.blockListeners_) l->blockFinished(b, st, d);
  }
  void feedbackIteration(const Block& b, int iteration, const std::vector<double>& params, double criterion) override {
    if (inner_) inner_->feedbackIteration(b, iteration, params, criterion);
  }

 private:
  Session& s_;
  ExecutionObserver* inner_;
};

bool Session::isShared() const { return shared_.load(std::memory_order_acquire); }

void Session::share() {
  std::lock_guard lock(mutex_);
  if (shared_) return;
  if (executor_->isRunning()) throw Error("a session can be shared only while it does not run");
  options_.detached = true;
  blockHooks_ = std::make_unique<BlockHooks>(*this, options_.observer);
  options_.observer = blockHooks_.get();
  executor_ = std::make_unique<Executor>(*net_, options_);
  shared_.store(true, std::memory_order_release);
}

RunResult Session::runShared(const Passes& passes, PassObserver* observer, bool claimed) {
  {
    std::lock_guard lock(mutex_);
    if (!claimed) {
      if (running_) throw Error("the net is already running (started by another client of the session)");
      running_ = true;
      stopRequested_ = false;
    }
    ending_ = false;
    for (SessionListener* l : listeners_) l->runChanged(*net_, *executor_, true, nullptr);
  }
  Hooks hooks(*this, passes, observer, claimed);
  RunResult r;
  try {
    r = executor_->run(passes, &hooks);
  } catch (...) {
    std::lock_guard lock(mutex_);
    running_ = job_.has_value();  // (a run started after this one's last pass: still claimed)
    ending_ = false;
    for (SessionListener* l : listeners_) l->runChanged(*net_, *executor_, false, nullptr);
    runChanged_.notify_all();
    throw;
  }
  std::lock_guard lock(mutex_);
  running_ = job_.has_value();
  ending_ = false;
  for (SessionListener* l : listeners_) l->runChanged(*net_, *executor_, false, &r);
  runChanged_.notify_all();
  return r;
}

std::string Session::start(const Passes& passes, const std::function<std::string(Net&)>& edit) {
  share();
  std::lock_guard lock(mutex_);
  // (A run whose last pass has been reported is ending: the next one is taken after it.)
  if (running_ && (!ending_ || job_)) return "the net is already running";
  if (quit_) return "the session is ending";
  if (edit) {
    std::string what;
    try {
      what = edit(*net_);
    } catch (const std::exception& e) {
      return e.what();
    }
    if (!what.empty()) notifyChanged(what);
  }
  running_ = true;  // claimed here, so that no other run slips in before the runner takes it
  stopRequested_ = false;
  ending_ = false;
  job_ = passes;
  runnerBusy_ = true;
  if (!runner_.joinable()) runner_ = std::thread([this] { runnerLoop(); });
  runChanged_.notify_all();
  return {};
}

void Session::runnerLoop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    runChanged_.wait(lock, [this] { return quit_ || job_; });
    if (!job_) return;  // (a run handed over before the end still runs: stop() cancels it)
    const Passes passes = *job_;
    job_.reset();
    lock.unlock();
    try {
      runShared(passes, nullptr, true);
    } catch (const std::exception& e) {
      log_->add(LogLevel::Error, -1, "", std::string("the run ended: ") + e.what());
    }
    lock.lock();
    runnerBusy_ = job_.has_value();
    runChanged_.notify_all();
  }
}

void Session::stop() {
  std::unique_lock lock(mutex_);
  if (running_) stopRequested_ = true;
  const bool onRunner = std::this_thread::get_id() == runner_.get_id();  // (a listener of the run)
  lock.unlock();
  executor_->cancel();
  if (onRunner) return;
  lock.lock();
  runChanged_.wait(lock, [this] { return !runnerBusy_; });
}

bool Session::isRunning() const {
  if (!isShared()) return executor_->isRunning();
  std::lock_guard lock(mutex_);
  return running_;
}

std::string Session::text() const {
  auto lock = lockIfShared(mutex_, isShared());
  return saveNetToString(*net_);
}

void Session::replace(std::unique_ptr<Net> net) {
  if (!net) throw Error("Session::replace: no net");
  auto lock = lockIfShared(mutex_, isShared());
  if (!lock.owns_lock() && executor_->isRunning())
    throw Error("the net cannot be replaced while it runs (share the session first)");
  net_->assign(std::move(*net));
  notifyChanged("the net was replaced");
}

void Session::withNet(const std::function<void(const Net&, const Executor&)>& fn) const {
  auto lock = lockIfShared(mutex_, isShared());
  fn(*net_, *executor_);
}

void Session::edit(const std::function<std::string(Net&)>& fn) {
  auto lock = lockIfShared(mutex_, isShared());
  const std::string what = fn(*net_);
  if (!what.empty()) notifyChanged(what);
}

void Session::addListener(SessionListener* l) {
  std::lock_guard lock(mutex_);
  listeners_.push_back(l);
  std::lock_guard blocks(blockMutex_);
  blockListeners_ = listeners_;
}

void Session::removeListener(SessionListener* l) {
  std::lock_guard lock(mutex_);
  std::erase(listeners_, l);
  std::lock_guard blocks(blockMutex_);
  blockListeners_ = listeners_;
}

void Session::notifyChanged(const std::string& what) {
  for (SessionListener* l : listeners_) l->netChanged(*net_, what);
}

}  // namespace inet
