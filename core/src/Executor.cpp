#include "logicnet/Executor.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <tbb/task_scheduler_observer.h>

#include <algorithm>
#include <map>
#include <opencv2/core.hpp>

#include "BlockAccess.h"
#include "CoreBlocks.h"
#include "FeedbackController.h"
#include "RunState.h"
#include "logicnet/Threads.h"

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

// oneTBB is not built with ThreadSanitizer, so TSan cannot see the ordering its task queues
// give. These annotations state it: everything before a spawn (or a wait) happens before the
// spawned task (or what follows the wait). They compile to nothing in other builds.
#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
namespace {
char g_tsanOrder;
inline void handOver() { __tsan_release(&g_tsanOrder); }
inline void takeOver() { __tsan_acquire(&g_tsanOrder); }
}  // namespace
#else
namespace {
inline void handOver() {}
inline void takeOver() {}
}  // namespace
#endif

struct Executor::Plan {
  // One cache line apiece at least: workers write their nodes' status concurrently.
  struct alignas(64) Node {
    Block* block = nullptr;
    int id = 0;
    std::vector<int> succ, preds;      // along normal links, unique
    std::vector<const Value*> in;      // per input port: the source slot, or null
    std::vector<int> inSrc;            // per input port: plan index of the source, or -1
    bool off = false, stream = false, hasHistoryConsumers = false;
    std::atomic<int> pending{0};
    BlockStatus status = BlockStatus::Idle;
    std::chrono::nanoseconds dur{0}, total{0};
    int runs = 0;
    bool timed = false;                // dur holds a measured duration
    bool ok = false;                   // outputs are those of a successful run
    std::string error;                 // the message of its last failure
  };
  struct Rule {
    FeedbackRule rule;
    int node = -1;
    int srcNode = -1;
    const Value* criterion = nullptr;
    std::vector<int> closure;          // plan indices, topological order
    std::vector<const ParamSpec*> specs;
    std::vector<int> paramIdx;
    std::vector<int> paramNode;        // plan index of the block owning each parameter
    Value history;
    bool historyConsumed = false;
  };

  std::unique_ptr<Node[]> nodes;
  std::size_t count = 0;
  std::vector<int> topo;
  std::map<int, int> index;
  std::vector<Rule> rules;
  std::vector<Problem> problems;
  std::uint64_t version = 0;
  std::uint64_t shapes = 0;
  bool timing = true;

  /// The worker threads of a run, and what makes them nicer when they join (RunOptions::niceness).
  struct Arena {
    class Nicer : public tbb::task_scheduler_observer {
     public:
      Nicer(tbb::task_arena& a, int niceness) : tbb::task_scheduler_observer(a), niceness_(niceness) { observe(true); }
      ~Nicer() override { observe(false); }
      void on_scheduler_entry(bool worker) override {
        if (worker) lowerThisThreadPriority(niceness_);
      }

     private:
      int niceness_;
    };
    const int threads, niceness;
    tbb::task_arena arena;
    std::unique_ptr<Nicer> nicer;  // declared after the arena: it stops observing first
    Arena(int t, int n) : threads(t), niceness(n), arena(t) {
      if (niceness > 0) {
        arena.initialize();
        nicer = std::make_unique<Nicer>(arena, niceness);
      }
    }
  };
  std::shared_ptr<Arena> arena;
  RunState state;
  std::vector<char> inSet, need;
  std::vector<int> list, roots, localRoots;
  ExecutionObserver* observer = nullptr;
  EventLog* log = nullptr;
};

namespace {

bool isBad(BlockStatus s) {
  return s == BlockStatus::Failed || s == BlockStatus::Skipped || s == BlockStatus::Cancelled;
}

// Why a feedback loop's pass gave no criterion, or "" when it gave one: the feedback block or
// the evaluator did not run, because of the first block of the loop that failed (its message).
// Two status reads per iteration; the loop's blocks are looked at only when one of them is bad.
std::string loopFailure(const Executor::Plan& p, const Executor::Plan::Rule& r) {
  const bool blockBad = isBad(p.nodes[static_cast<std::size_t>(r.node)].status);
  const bool evaluatorBad = r.srcNode >= 0 && isBad(p.nodes[static_cast<std::size_t>(r.srcNode)].status);
  if (!blockBad && !evaluatorBad) return {};
  for (int n : r.closure) {
    const auto& node = p.nodes[static_cast<std::size_t>(n)];
    if (node.status == BlockStatus::Failed) return node.error;
  }
  if (blockBad) return "the feedback block did not run";
  return "the evaluator '" + p.nodes[static_cast<std::size_t>(r.srcNode)].block->name() + "' did not run";
}

// Runs one block. `clock` holds the time it starts (the previous block's end on this worker,
// so a chain reads the clock once per block) and receives the time it ended.
void execNode(Executor::Plan& p, int n, Clock::time_point& clock) {
  auto& node = p.nodes[static_cast<std::size_t>(n)];
  Block& b = *node.block;
  if (p.state.cancel->load(std::memory_order_relaxed)) {
    node.status = BlockStatus::Cancelled;
    node.ok = false;
    return;
  }
  for (std::size_t k = 0; k < node.inSrc.size(); ++k) {
    int s = node.inSrc[k];
    if (s >= 0 && isBad(p.nodes[static_cast<std::size_t>(s)].status)) {
      node.status = BlockStatus::Skipped;
      node.ok = false;
      BlockAccess::clearOutputs(b);
      return;
    }
  }
  node.status = BlockStatus::Running;
  BlockAccess::clean(b);
  // Drop the previous outputs first, so their memory is free for the new ones.
  BlockAccess::clearOutputs(b);
  if (p.observer) p.observer->blockStarted(b);
  std::string error;
  try {
    ProcessContext ctx(b, node.in.data(), BlockAccess::outputs(b), &p.state);
    b.process(ctx);
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "failed without a message";
  } catch (...) {
    error = "threw something that is not a std::exception";
  }
  if (p.timing) {
    Clock::time_point end = Clock::now();
    node.dur = end - clock;
    node.total += node.dur;
    node.timed = true;
    clock = end;
  }
  ++node.runs;
  if (error.empty()) {
    node.status = BlockStatus::Done;
    node.ok = true;
  } else {
    node.status = BlockStatus::Failed;
    node.ok = false;
    b.markDirty();
    BlockAccess::clearOutputs(b);
    node.error = "block '" + b.name() + "' (" + b.type() + ") failed: " + error;
    if (p.log) p.log->add(LogLevel::Error, b.id(), b.name(), node.error);
  }
  if (p.observer) p.observer->blockFinished(b, node.status, node.dur);
}

constexpr std::size_t kWideFanOut = 16;

// A block whose last run took less than this is run on the worker that made it ready rather
// than handed to another: waking a worker and moving the data costs more than the block.
constexpr std::chrono::nanoseconds kCheapBlock{20000};
bool isCheap(const Executor::Plan& p, int n) {
  const auto& node = p.nodes[static_cast<std::size_t>(n)];
  return p.timing && node.timed && node.dur < kCheapBlock;
}
void startChain(Executor::Plan& p, tbb::task_group& tg, int n);

// Runs `n`, then whichever successor it made ready, on this thread; further ready successors
// go to the task group. So a chain never leaves its worker and never wakes another.
void runChain(Executor::Plan& p, tbb::task_group& tg, int n, Clock::time_point& clock) {
  while (true) {
    execNode(p, n, clock);
    const auto& succ = p.nodes[static_cast<std::size_t>(n)].succ;
    if (succ.size() > kWideFanOut) {
      // A wide fan-out: split the successors recursively, so idle workers steal halves of
      // the range instead of one tiny task at a time.
      handOver();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, succ.size(), 8), [&](const tbb::blocked_range<std::size_t>& r) {
        takeOver();
        Clock::time_point c{};
        if (p.timing) c = Clock::now();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          int s = succ[i];
          if (p.inSet[static_cast<std::size_t>(s)] &&
              p.nodes[static_cast<std::size_t>(s)].pending.fetch_sub(1, std::memory_order_acq_rel) == 1)
            runChain(p, tg, s, c);
        }
        handOver();
      });
      takeOver();
      return;
    }
    int next = -1;
    for (int s : succ) {
      if (!p.inSet[static_cast<std::size_t>(s)]) continue;
      if (p.nodes[static_cast<std::size_t>(s)].pending.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        if (next < 0) {
          next = s;
        } else if (isCheap(p, s)) {
          runChain(p, tg, s, clock);  // cheaper to run here than to wake a worker for it
        } else {
          handOver();
          tg.run([&p, &tg, s] {
            takeOver();
            startChain(p, tg, s);
            handOver();
          });
        }
      }
    }
    if (next < 0) return;
    n = next;
  }
}

void startChain(Executor::Plan& p, tbb::task_group& tg, int n) {
  Clock::time_point clock{};
  if (p.timing) clock = Clock::now();
  runChain(p, tg, n, clock);
}

// Executes the nodes in `list` (topological order) in parallel, honouring the links among them.
void execList(Executor::Plan& p, const std::vector<int>& list) {
  if (list.empty()) return;
  for (int n : list) p.inSet[static_cast<std::size_t>(n)] = 1;
  p.roots.clear();
  for (int n : list) {
    auto& node = p.nodes[static_cast<std::size_t>(n)];
    int c = 0;
    for (int pr : node.preds) c += p.inSet[static_cast<std::size_t>(pr)];
    node.pending.store(c, std::memory_order_relaxed);
    if (c == 0) p.roots.push_back(n);
  }
  auto body = [&] {
    tbb::task_group tg;
    // Decide once which roots run here: a spawned root may finish (and become "cheap")
    // before this loop ends, and must not run twice.
    p.localRoots.clear();
    for (std::size_t i = 1; i < p.roots.size(); ++i) {
      int r = p.roots[i];
      if (isCheap(p, r)) {
        p.localRoots.push_back(r);
        continue;
      }
      handOver();
      tg.run([&p, &tg, r] {
        takeOver();
        startChain(p, tg, r);
        handOver();
      });
    }
    for (int r : p.localRoots) startChain(p, tg, r);
    startChain(p, tg, p.roots.front());
    tg.wait();
    takeOver();
  };
  handOver();
  if (p.arena)
    p.arena->arena.execute(body);
  else
    body();
  takeOver();
  for (int n : list) p.inSet[static_cast<std::size_t>(n)] = 0;
}

}  // namespace

Executor::Executor(Net& net, RunOptions options) : net_(net), options_(options), cancel_(&ownCancel_) {}
Executor::~Executor() = default;

void Executor::setCancelFlag(std::atomic<bool>* flag) { cancel_ = flag ? flag : &ownCancel_; }

void Executor::cancel() { cancel_->store(true); }

static std::unique_ptr<Executor::Plan> compile(Net& net, const RunOptions& opt) {
  auto p = std::make_unique<Executor::Plan>();
  p->version = net.structureVersion();
  p->shapes = Block::shapeEpoch();
  p->problems = net.validate();
  if (!p->problems.empty()) return p;

  std::vector<int> ids = net.blockIds();
  p->count = ids.size();
  p->nodes = std::make_unique<Executor::Plan::Node[]>(p->count);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    p->index[ids[i]] = static_cast<int>(i);
    auto& n = p->nodes[i];
    n.block = net.block(ids[i]);
    n.id = ids[i];
    n.stream = n.block->info().has(Stream);
    n.in.assign(n.block->inputs().size(), nullptr);
    n.inSrc.assign(n.block->inputs().size(), -1);
  }
  auto idx = [&](int id) { return static_cast<std::size_t>(p->index.at(id)); };

  // rules first: links from "history" point into the rule's slot
  for (const auto& r : net.feedbackRules()) {
    Executor::Plan::Rule pr;
    pr.rule = r;
    pr.node = static_cast<int>(idx(r.block));
    for (const auto& fp : r.params) {
      const int owner = fp.block ? fp.block : r.block;
      Block* b = net.block(owner);
      pr.specs.push_back(b->findParam(fp.name));
      pr.paramIdx.push_back(b->paramIndex(fp.name));
      pr.paramNode.push_back(static_cast<int>(idx(owner)));
    }
    p->rules.push_back(std::move(pr));
  }
  auto ruleOf = [&](int id) -> Executor::Plan::Rule* {
    for (auto& r : p->rules)
      if (r.rule.block == id) return &r;
    return nullptr;
  };

  for (const Link& l : net.links()) {
    auto from = idx(l.fromBlock), to = idx(l.toBlock);
    Block* src = p->nodes[from].block;
    const Value* slot = nullptr;
    if (l.fromPort == HistoryOutput && ruleOf(l.fromBlock) && src->outputIndex(l.fromPort) < 0) {
      Executor::Plan::Rule* r = ruleOf(l.fromBlock);
      slot = &r->history;
      r->historyConsumed = true;
    } else {
      slot = &src->outputValues()[static_cast<std::size_t>(src->outputIndex(l.fromPort))];
    }
    if (l.feedback) {
      Executor::Plan::Rule* r = ruleOf(l.toBlock);
      r->criterion = slot;
      r->srcNode = static_cast<int>(from);
      continue;
    }
    auto& tn = p->nodes[to];
    int port = tn.block->inputIndex(l.toPort);
    tn.in[static_cast<std::size_t>(port)] = slot;
    tn.inSrc[static_cast<std::size_t>(port)] = static_cast<int>(from);
    auto& fn = p->nodes[from];
    if (std::find(fn.succ.begin(), fn.succ.end(), static_cast<int>(to)) == fn.succ.end()) {
      fn.succ.push_back(static_cast<int>(to));
      tn.preds.push_back(static_cast<int>(from));
    }
  }

  // topological order (validation guarantees there is one)
  {
    std::vector<int> deg(p->count);
    for (std::size_t i = 0; i < p->count; ++i) deg[i] = static_cast<int>(p->nodes[i].preds.size());
    std::vector<int> ready;
    for (std::size_t i = p->count; i-- > 0;)
      if (deg[i] == 0) ready.push_back(static_cast<int>(i));
    while (!ready.empty()) {
      int n = ready.back();
      ready.pop_back();
      p->topo.push_back(n);
      for (int s : p->nodes[static_cast<std::size_t>(n)].succ)
        if (--deg[static_cast<std::size_t>(s)] == 0) ready.push_back(s);
    }
  }

  // Blocks that are off: designer-only ones outside the Designer and in sub-nets; in a
  // sub-net everything before a Net/Input and after a Net/Output.
  std::vector<char> off(p->count, 0);
  for (std::size_t i = 0; i < p->count; ++i)
    if (p->nodes[i].block->info().has(DesignerOnly) && (!opt.designer || opt.subnet)) off[i] = 1;
  if (opt.subnet) {
    for (std::size_t i = 0; i < p->count; ++i) {
      const std::string& t = p->nodes[i].block->type();
      if (t == NetInputType) {
        std::vector<int> stack(p->nodes[i].preds.begin(), p->nodes[i].preds.end());
        while (!stack.empty()) {
          int n = stack.back();
          stack.pop_back();
          if (off[static_cast<std::size_t>(n)]) continue;
          off[static_cast<std::size_t>(n)] = 1;
          for (int q : p->nodes[static_cast<std::size_t>(n)].preds) stack.push_back(q);
        }
      } else if (t == NetOutputType) {
        std::vector<int> stack(p->nodes[i].succ.begin(), p->nodes[i].succ.end());
        while (!stack.empty()) {
          int n = stack.back();
          stack.pop_back();
          if (off[static_cast<std::size_t>(n)]) continue;
          off[static_cast<std::size_t>(n)] = 1;
          for (int q : p->nodes[static_cast<std::size_t>(n)].succ) stack.push_back(q);
        }
      }
    }
  }
  // A block whose required input comes from an off block is off; an optional input from an
  // off block is simply unlinked.
  for (int n : p->topo) {
    auto& node = p->nodes[static_cast<std::size_t>(n)];
    for (std::size_t k = 0; k < node.inSrc.size(); ++k) {
      int s = node.inSrc[k];
      if (s >= 0 && off[static_cast<std::size_t>(s)]) {
        if (node.block->inputs()[k].optional) {
          node.in[k] = nullptr;
          node.inSrc[k] = -1;
        } else {
          off[static_cast<std::size_t>(n)] = 1;
        }
      }
    }
  }
  for (std::size_t i = 0; i < p->count; ++i) p->nodes[i].off = off[i];
  // Off blocks are no one's predecessors.
  for (std::size_t i = 0; i < p->count; ++i) {
    auto& node = p->nodes[i];
    node.preds.erase(std::remove_if(node.preds.begin(), node.preds.end(),
                                    [&](int q) { return off[static_cast<std::size_t>(q)]; }),
                     node.preds.end());
    if (off[i]) node.succ.clear();
  }

  for (auto& r : p->rules) {
    std::vector<char> in(p->count, 0);
    in[static_cast<std::size_t>(r.node)] = 1;
    for (int n : r.paramNode) in[static_cast<std::size_t>(n)] = 1;
    for (int n : p->topo) {
      if (!in[static_cast<std::size_t>(n)] || off[static_cast<std::size_t>(n)]) continue;
      for (int s : p->nodes[static_cast<std::size_t>(n)].succ) in[static_cast<std::size_t>(s)] = 1;
    }
    for (int n : p->topo)
      if (in[static_cast<std::size_t>(n)] && !off[static_cast<std::size_t>(n)]) r.closure.push_back(n);
  }

  p->inSet.assign(p->count, 0);
  p->need.assign(p->count, 0);
  p->list.reserve(p->count);
  p->roots.reserve(p->count);
  p->localRoots.reserve(p->count);
  return p;
}

RunResult Executor::run() {
  bool expected = false;
  if (!running_.compare_exchange_strong(expected, true)) {
    RunResult r;
    r.status = RunStatus::Invalid;
    r.problems.push_back({-1, "the net is already running"});
    return r;
  }
  struct Clear {
    std::atomic<bool>& f;
    ~Clear() { f.store(false); }
  } clear{running_};

  auto t0 = Clock::now();
  RunResult result;
  if (cancel_ == &ownCancel_) ownCancel_.store(false);

  if (!plan_ || plan_->version != net_.structureVersion() || plan_->shapes != Block::shapeEpoch()) {
    // A recompiled plan keeps the arena: a new oneTBB arena gets its worker threads only some
    // 0.1 s after another arena was used, so the first passes after each edit of the net would
    // otherwise run on one thread.
    std::shared_ptr<Plan::Arena> arena = plan_ ? std::move(plan_->arena) : nullptr;
    plan_ = compile(net_, options_);
    plan_->arena = std::move(arena);
    net_.markAllDirty();
  }
  Plan& p = *plan_;
  if (!p.problems.empty()) {
    result.status = RunStatus::Invalid;
    result.problems = p.problems;
    return result;
  }
  int threads = options_.threads;
  if (threads >= 0) {
    // More threads than the machine has are not created (oneTBB would refuse them anyway).
    if (threads == 0 || threads > tbb::info::default_concurrency()) threads = tbb::info::default_concurrency();
    if (!p.arena || p.arena->threads != threads || p.arena->niceness != options_.niceness)
      p.arena = std::make_shared<Plan::Arena>(threads, options_.niceness);
  } else {
    p.arena.reset();  // run in the caller's arena (a sub-net inside an outer run)
  }
  p.state.cancel = cancel_;
  p.state.endOfStream.store(false);
  p.state.pass = pass_;
  p.state.log = options_.log;
  p.observer = options_.observer;
  p.log = options_.log;
  p.timing = options_.timing;
  for (std::size_t i = 0; i < p.count; ++i) p.nodes[i].total = std::chrono::nanoseconds{0}, p.nodes[i].runs = 0;

  // Rules whose block runs this pass start from their declared initial values (bump-free).
  p.list.clear();
  for (int n : p.topo) {
    auto& node = p.nodes[static_cast<std::size_t>(n)];
    auto un = static_cast<std::size_t>(n);
    if (node.off) {
      node.status = BlockStatus::Off;
      p.need[un] = 0;
      continue;
    }
    bool need = !options_.incremental || node.block->isDirty() || node.stream || !node.ok;
    for (int q : node.preds) need = need || p.need[static_cast<std::size_t>(q)];
    p.need[un] = need;
    if (need)
      p.list.push_back(n);
    else
      node.status = BlockStatus::Cached;
  }
  for (auto& r : p.rules) {
    if (!p.need[static_cast<std::size_t>(r.node)]) continue;
    if (r.historyConsumed)  // consumers of the history see an empty one in the first pass
      r.history = Value::make<cv::Mat>(type::Matrix, cv::Mat(0, static_cast<int>(r.rule.params.size()) + 1, CV_64F));
    for (std::size_t k = 0; k < r.rule.params.size(); ++k)
      if (r.rule.params[k].initial)
        BlockAccess::setParam(*p.nodes[static_cast<std::size_t>(r.paramNode[k])].block, r.paramIdx[k],
                              r.specs[k]->fromNumber(*r.rule.params[k].initial));
  }
  execList(p, p.list);

  // ---- Algorithm 2: feedback ----
  struct Active {
    Plan::Rule* rule;
    std::unique_ptr<FeedbackController> ctl;
    bool evaluating = false;
  };
  std::vector<Active> active;
  for (auto& r : p.rules) {
    bool ran = std::any_of(r.closure.begin(), r.closure.end(), [&](int n) { return p.need[static_cast<std::size_t>(n)]; });
    if (!ran) continue;
    Block& b = *p.nodes[static_cast<std::size_t>(r.node)].block;
    std::vector<double> cur;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < r.specs.size(); ++k) {
      Block& owner = *p.nodes[static_cast<std::size_t>(r.paramNode[k])].block;
      cur.push_back(paramAsNumber(BlockAccess::value(owner, r.paramIdx[k])).value_or(0.0));
      names.push_back(&owner == &b ? r.rule.params[k].name : owner.name() + "." + r.rule.params[k].name);
    }
    Active a{&r, std::make_unique<FeedbackController>(r.rule, r.specs, cur, t0), true};
    a.ctl->result().block = r.rule.block;
    a.ctl->result().blockName = b.name();
    a.ctl->result().paramNames = std::move(names);
    active.push_back(std::move(a));
  }
  auto publishHistory = [](Plan::Rule& r, const FeedbackController& ctl) {
    const auto& h = ctl.result().history;
    cv::Mat m(static_cast<int>(h.size()), static_cast<int>(r.rule.params.size()) + 1, CV_64F);
    for (std::size_t i = 0; i < h.size(); ++i) {
      for (std::size_t k = 0; k < h[i].params.size(); ++k) m.at<double>(static_cast<int>(i), static_cast<int>(k)) = h[i].params[k];
      m.at<double>(static_cast<int>(i), static_cast<int>(h[i].params.size())) = h[i].valid ? h[i].criterion : std::nan("");
    }
    r.history = Value::make<cv::Mat>(type::Matrix, m);
  };
  auto criterionOf = [&](Plan::Rule& r) -> std::optional<double> {
    if (!r.criterion) return std::nullopt;
    double d = 0;
    if (r.criterion->toDouble(d)) return d;
    return std::nullopt;
  };
  std::vector<int>& iterList = p.list;
  while (!active.empty()) {
    bool anyEval = false;
    for (auto& a : active) {
      if (a.ctl->finished()) continue;
      if (a.evaluating) {
        Plan::Rule& r = *a.rule;
        if (cancel_->load()) {
          a.ctl->abort(FeedbackOutcome::Cancelled, "the run was cancelled");
        } else if (const std::string why = loopFailure(p, r); !why.empty()) {
          a.ctl->observe(std::nullopt);
          std::string when = a.ctl->iterations() == 0 ? std::string("in the first pass")
                                                      : "in iteration " + std::to_string(a.ctl->iterations());
          a.ctl->abort(FeedbackOutcome::Failed, when + ": " + why);
        } else {
          std::optional<double> c = criterionOf(r);
          a.ctl->observe(c);
          if (r.historyConsumed) publishHistory(r, *a.ctl);  // the loop's own plots see it grow
          if (p.observer)
            p.observer->feedbackIteration(*p.nodes[static_cast<std::size_t>(r.node)].block, a.ctl->iterations(),
                                          a.ctl->result().history.back().params, c.value_or(0.0));
        }
      }
      a.evaluating = false;
      if (a.ctl->finished()) continue;
      FeedbackController::Step step = a.ctl->next();
      Plan::Rule& r = *a.rule;
      for (std::size_t k = 0; k < step.values.size(); ++k)
        BlockAccess::setParam(*p.nodes[static_cast<std::size_t>(r.paramNode[k])].block, r.paramIdx[k],
                              r.specs[k]->fromNumber(step.values[k]));
      for (std::string& w : a.ctl->takeWarnings())
        if (p.log) p.log->add(LogLevel::Warning, r.rule.block, p.nodes[static_cast<std::size_t>(r.node)].block->name(), std::move(w));
      if (step.evaluate) {
        a.evaluating = true;
        anyEval = true;
      }
    }
    // Finished loops publish their history; those whose chosen values are not the last
    // evaluated (or whose history is consumed) run their blocks once more.
    std::vector<Plan::Rule*> commit;
    for (auto& a : active) {
      if (!a.ctl->finished() || !a.rule) continue;
      Plan::Rule& r = *a.rule;
      publishHistory(r, *a.ctl);
      FeedbackOutcome oc = a.ctl->result().outcome;
      if ((a.ctl->needsCommit() || r.historyConsumed) && oc != FeedbackOutcome::Cancelled) commit.push_back(&r);
      result.feedback.push_back(a.ctl->result());
      a.rule = nullptr;  // reported
    }
    if (!anyEval && commit.empty()) break;
    // Union of the closures to re-run, in topological order.
    const std::vector<int>* run = nullptr;
    std::vector<Plan::Rule*> todo = commit;
    for (auto& a : active)
      if (a.evaluating) todo.push_back(a.rule);
    if (todo.size() == 1) {
      run = &todo.front()->closure;
    } else {
      for (auto* r : todo)
        for (int n : r->closure) p.need[static_cast<std::size_t>(n)] = 2;
      iterList.clear();
      for (int n : p.topo)
        if (p.need[static_cast<std::size_t>(n)] == 2) iterList.push_back(n), p.need[static_cast<std::size_t>(n)] = 1;
      run = &iterList;
    }
    execList(p, *run);
    active.erase(std::remove_if(active.begin(), active.end(), [](const Active& a) { return a.rule == nullptr; }),
                 active.end());
  }

  // A block that failed in some feedback iteration but not in the final state does not fail
  // the run; the log has every failure.
  for (int n : p.topo)
    if (p.nodes[static_cast<std::size_t>(n)].status == BlockStatus::Failed)
      result.failures.push_back({p.nodes[static_cast<std::size_t>(n)].id, p.nodes[static_cast<std::size_t>(n)].error});
  for (std::size_t i = 0; i < p.count; ++i) result.blocksRun += p.nodes[i].runs;
  result.endOfStream = p.state.endOfStream.load();
  if (cancel_->load())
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
  ++pass_;
  result.duration = Clock::now() - t0;
  return result;
}

std::future<RunResult> Executor::runAsync() {
  return std::async(std::launch::async, [this] { return run(); });
}

namespace {
const Executor::Plan::Node* findNode(const Executor::Plan* p, int id) {
  if (!p || !p->nodes) return nullptr;
  auto it = p->index.find(id);
  return it == p->index.end() ? nullptr : &p->nodes[static_cast<std::size_t>(it->second)];
}
}  // namespace

BlockStatus Executor::status(int id) const {
  auto* n = findNode(plan_.get(), id);
  return n ? n->status : BlockStatus::Idle;
}
std::chrono::nanoseconds Executor::duration(int id) const {
  auto* n = findNode(plan_.get(), id);
  return n ? n->dur : std::chrono::nanoseconds{0};
}
std::chrono::nanoseconds Executor::totalDuration(int id) const {
  auto* n = findNode(plan_.get(), id);
  return n ? n->total : std::chrono::nanoseconds{0};
}
int Executor::runCount(int id) const {
  auto* n = findNode(plan_.get(), id);
  return n ? n->runs : 0;
}

const Value* Executor::history(int blockId) const {
  if (!plan_) return nullptr;
  for (const auto& r : plan_->rules)
    if (r.rule.block == blockId) return &r.history;
  return nullptr;
}

}  // namespace inet
