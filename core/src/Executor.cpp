#include "logicnet/Executor.h"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <thread>

#include "FeedbackDriver.h"
#include "NetMirror.h"
#include "Plan.h"
#include "RunData.h"
#include "Scheduler.h"

namespace inet {

const char* toString(RunStatus s) {
  switch (s) {
    case RunStatus::Done: return "done";
    case RunStatus::Failed: return "failed";
    case RunStatus::Cancelled: return "cancelled";
    case RunStatus::Invalid: return "invalid";
  }
  return "?";
}

const char* toString(FeedbackOutcome o) {
  switch (o) {
    case FeedbackOutcome::Converged: return "Converged";
    case FeedbackOutcome::LimitReached: return "LimitReached";
    case FeedbackOutcome::Cancelled: return "Cancelled";
    case FeedbackOutcome::Failed: return "Failed";
  }
  return "?";
}

using Clock = std::chrono::steady_clock;

namespace {

std::size_t at(int n) { return static_cast<std::size_t>(n); }

// The blocks this pass runs, in topological order: in an incremental run the dirty ones, the
// stream sources, those without a good result, and everything downstream of them; the others
// keep (Cached) or have (Off) no outputs.
void selectBlocks(RunData& d, bool incremental) {
  const Plan& p = *d.plan;
  d.list.clear();
  for (int n : p.topo) {
    const Plan::Node& pn = p.node(n);
    RunData::Node& node = d.node(n);
    if (pn.off) {
      node.status = BlockStatus::Off;
      d.need[at(n)] = 0;
      continue;
    }
    bool need = !incremental || pn.block->isDirty() || pn.stream || !node.ok;
    for (int q : pn.preds) need = need || d.need[at(q)];
    d.need[at(n)] = need;
    if (need)
      d.list.push_back(n);
    else
      node.status = BlockStatus::Cached;
  }
}

// A block that failed in some feedback iteration but not in the final state does not fail
// the run; the log has every failure.
void summarize(const RunData& d, bool cancelled, RunResult& result) {
  const Plan& p = *d.plan;
  for (int n : p.topo)
    if (d.node(n).status == BlockStatus::Failed) result.failures.push_back({p.node(n).id, d.node(n).error});
  for (std::size_t i = 0; i < p.nodes.size(); ++i) result.blocksRun += d.nodes[i].runs;
  result.endOfStream = d.context.endOfStream.load();
  if (cancelled)
    result.status = RunStatus::Cancelled;
  else if (!result.failures.empty())
    result.status = RunStatus::Failed;
  else
    result.status = RunStatus::Done;
  for (const auto& f : result.feedback)
    if (f.outcome == FeedbackOutcome::Failed && result.status != RunStatus::Cancelled) {
      result.status = RunStatus::Failed;
      result.failures.push_back({f.block, "feedback loop on '" + f.blockName + "' failed " + f.message});
    }
}

// Holds an executor's running flag for one run() call.
class RunningFlag {
 public:
  explicit RunningFlag(std::atomic<bool>& f) : flag_(f) {
    bool expected = false;
    owned_ = flag_.compare_exchange_strong(expected, true);
  }
  ~RunningFlag() {
    if (owned_) flag_.store(false);
  }
  bool owned() const { return owned_; }

 private:
  std::atomic<bool>& flag_;
  bool owned_ = false;
};

RunResult alreadyRunning() {
  RunResult r;
  r.status = RunStatus::Invalid;
  r.problems.push_back({-1, "the net is already running"});
  return r;
}

}  // namespace

Executor::Executor(Net& net, RunOptions options) : net_(net), options_(options), cancel_(&ownCancel_) {
  if (options_.detached) mirror_ = std::make_unique<NetMirror>(net_);
}
Executor::~Executor() = default;

void Executor::setCancelFlag(std::atomic<bool>* flag) { cancel_ = flag ? flag : &ownCancel_; }

void Executor::cancel() { cancel_->store(true); }

// Compiles the net when its structure changed, and makes the worker threads the options ask for.
void Executor::prepare() {
  Net& net = mirror_ ? mirror_->copy() : net_;
  if (!plan_ || !plan_->current(net)) {
    plan_ = compilePlan(net, options_);
    data_ = plan_->problems.empty() ? std::make_unique<RunData>(plan_) : nullptr;
    net.markAllDirty();
  }
  int threads = options_.threads;
  if (threads < 0) {
    arena_.reset();  // run in the caller's arena (a sub-net inside an outer run)
    return;
  }
  // More threads than the machine has are not created (oneTBB would refuse them anyway).
  if (threads == 0 || threads > tbb::info::default_concurrency()) threads = tbb::info::default_concurrency();
  // The caller's arena has the threads asked for: run there, beside whatever else the caller runs
  // with oneTBB (OpenCV's loops), so that no worker moves between arenas from pass to pass.
  if (options_.niceness == 0 && tbb::this_task_arena::max_concurrency() == threads) {
    arena_.reset();
    return;
  }
  if (!arena_ || arena_->threads() != threads || arena_->niceness() != options_.niceness)
    arena_ = std::make_shared<WorkerArena>(threads, options_.niceness);
}

RunResult Executor::runPass(Clock::time_point t0) {
  RunResult result;
  if (!updateProblems_.empty()) {
    result.status = RunStatus::Invalid;
    result.problems = updateProblems_;
    return result;
  }
  prepare();
  if (!plan_->problems.empty()) {
    result.status = RunStatus::Invalid;
    result.problems = plan_->problems;
    return result;
  }
  RunData& d = *data_;
  d.beginPass(pass_, options_, cancel_);
  selectBlocks(d, options_.incremental);
  FeedbackDriver::prepare(d);
  runBlocks(d, d.list, arena_.get());
  result.feedback = FeedbackDriver(d, arena_.get(), t0).iterate();
  summarize(d, cancel_->load(), result);
  ++pass_;
  result.duration = Clock::now() - t0;
  return result;
}

RunResult Executor::run() {
  RunningFlag running(running_);
  if (!running.owned()) return alreadyRunning();
  if (cancel_ == &ownCancel_) ownCancel_.store(false);
  return runPass(Clock::now());
}

RunResult Executor::run(const Passes& passes, PassObserver* observer) {
  RunningFlag running(running_);
  if (!running.owned()) return alreadyRunning();
  if (cancel_ == &ownCancel_) ownCancel_.store(false);
  RunResult last;
  std::uint64_t made = 0;
  Clock::time_point next = Clock::now();
  for (std::uint64_t k = 0; passes.limit == 0 || k < passes.limit; ++k) {
    // The period is waited for in slices, so that a cancel() is heard at once.
    while (k > 0 && Clock::now() < next && !cancel_->load())
      std::this_thread::sleep_for(std::min<Clock::duration>(next - Clock::now(), std::chrono::milliseconds(5)));
    if (k > 0 && cancel_->load()) {
      last.status = RunStatus::Cancelled;  // between two passes: the run as a whole was
      break;
    }
    if (observer && !observer->beforePass(k)) break;
    const Clock::time_point start = Clock::now();
    next = start + passes.minPeriod;
    last = runPass(start);
    ++made;
    const bool goOn = !observer || observer->afterPass(k, last);
    if (last.status == RunStatus::Invalid || last.status == RunStatus::Cancelled || last.endOfStream) break;
    if (last.status == RunStatus::Failed && passes.stopOnFailure) break;
    if (!goOn) break;
    if (passes.limit == 0 && !passes.unbounded && !plan_->hasStream) break;  // nothing new would come
  }
  last.passes = made;
  return last;
}

std::future<RunResult> Executor::runAsync() {
  return std::async(std::launch::async, [this] { return run(); });
}

bool Executor::hasStream() const { return plan_ && plan_->hasStream; }

std::vector<Problem> Executor::update() {
  if (!mirror_) return {};
  updateProblems_ = mirror_->take();
  return updateProblems_;
}

void Executor::publish() {
  if (mirror_ && data_) mirror_->give(*data_);
}

namespace {
const RunData::Node* findNode(const RunData* d, int id) {
  if (!d) return nullptr;
  const int n = d->plan->find(id);
  return n < 0 ? nullptr : &d->node(n);
}
}  // namespace

BlockStatus Executor::status(int id) const {
  auto* n = findNode(data_.get(), id);
  return n ? n->status : BlockStatus::Idle;
}
std::chrono::nanoseconds Executor::duration(int id) const {
  auto* n = findNode(data_.get(), id);
  return n ? n->dur : std::chrono::nanoseconds{0};
}
std::chrono::nanoseconds Executor::totalDuration(int id) const {
  auto* n = findNode(data_.get(), id);
  return n ? n->total : std::chrono::nanoseconds{0};
}
int Executor::runCount(int id) const {
  auto* n = findNode(data_.get(), id);
  return n ? n->runs : 0;
}

const Value* Executor::history(int blockId) const {
  if (!data_) return nullptr;
  for (std::size_t i = 0; i < plan_->rules.size(); ++i)
    if (plan_->rules[i].rule.block == blockId) return &data_->history[i];
  return nullptr;
}

}  // namespace inet
