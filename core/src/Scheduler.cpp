#include "Scheduler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <new>
#include <string>

#include "BlockAccess.h"
#include "TsanOrder.h"
#include "logicnet/CrashReport.h"
#include "logicnet/Memory.h"
#include "logicnet/Threads.h"

namespace inet {

using tsan::handOver;  // (TsanOrder.h)
using tsan::takeOver;

class WorkerArena::Nicer : public tbb::task_scheduler_observer {
 public:
  Nicer(tbb::task_arena& a, int niceness) : tbb::task_scheduler_observer(a), niceness_(niceness) { observe(true); }
  ~Nicer() override { observe(false); }
  void on_scheduler_entry(bool worker) override {
    if (worker) lowerThisThreadPriority(niceness_);
  }

 private:
  int niceness_;
};

WorkerArena::WorkerArena(int threads, int niceness) : threads_(threads), niceness_(niceness), arena_(threads) {
  if (niceness_ > 0) {
    arena_.initialize();
    nicer_ = std::make_unique<Nicer>(arena_, niceness_);
  }
}
WorkerArena::~WorkerArena() = default;

namespace {

using Clock = RunData::Clock;

std::size_t at(int n) { return static_cast<std::size_t>(n); }

std::string outOfMemoryText() {
  const std::size_t limit = memoryLimit();
  if (limit == 0) return "ran out of memory (an allocation failed)";
  return "ran out of memory: the process's memory limit of " + std::to_string(limit >> 20) + " MiB was reached";
}

// Timing: a block whose last measured run took kTimeEveryRun or more is timed at every run (a
// clock read costs some 30 ns, under 1 % of such a block). A shorter one is timed at one run in
// kTimingSample, and its last measured time stands for the runs in between (in its total too):
// a net of many tiny blocks then pays a clock read per kTimingSample runs of each, not per run.
constexpr std::chrono::nanoseconds kTimeEveryRun{5000};
constexpr int kTimingSample = 16;

// Runs one block. `clock` holds the time it starts when known (the previous block's end on this
// worker, so a chain of timed blocks reads the clock once per block; {} when that block was not
// timed) and receives the time it ended ({} when this one is not timed).
void execNode(RunData& r, int n, Clock::time_point& clock) {
  RunData::Node& node = r.node(n);
  Block& b = *node.block;
  if (r.context.cancel->load(std::memory_order_relaxed)) {
    node.status = BlockStatus::Cancelled;
    node.ok = false;
    return;
  }
  for (int s : node.inSrc) {
    if (s >= 0 && isBad(r.node(s).status)) {
      node.status = BlockStatus::Skipped;
      node.ok = false;
      BlockAccess::clearOutputs(b);
      return;
    }
  }
  const bool measure = r.timing && (node.timeEvery || !node.timed || node.untimed + 1 >= kTimingSample);
  if (measure && clock == Clock::time_point{}) clock = Clock::now();
  node.status = BlockStatus::Running;
  BlockAccess::clean(b);
  // Drop the previous outputs first, so their memory is free for the new ones.
  BlockAccess::clearOutputs(b);
  if (r.observer) r.observer->blockStarted(b);
  std::string error;
  bool skipped = false;
  try {
    ProcessContext ctx(b, node.in.data(), BlockAccess::outputs(b), &r.context);
    b.process(ctx);
    skipped = ctx.skipped();
  } catch (const std::bad_alloc&) {
    // A process that reports its crashes (inet-run, an engine process) ends here when it has a
    // memory limit: the memory it keeps would starve it from now on. Others fail the block.
    CrashReport::memoryExhausted(b);
    error = outOfMemoryText();
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "failed without a message";
  } catch (...) {
    error = "threw something that is not a std::exception";
  }
  if (measure) {
    const Clock::time_point end = Clock::now();
    node.dur = end - clock;
    node.timed = true;
    node.timeEvery = node.dur >= kTimeEveryRun;
    node.untimed = 0;
    clock = end;
  } else {
    clock = {};
    if (r.timing) ++node.untimed;
  }
  if (r.timing) node.total += node.dur;  // (a short block's last measured time stands for this run)
  ++node.runs;
  if (error.empty() && !skipped) {
    node.status = BlockStatus::Done;
    node.ok = true;
  } else {
    // Failed, or nothing to output this pass: no outputs, and run again next time.
    node.status = error.empty() ? BlockStatus::Skipped : BlockStatus::Failed;
    node.ok = false;
    b.markDirty();
    BlockAccess::clearOutputs(b);
    if (!error.empty()) {
      node.error = "block '" + b.name() + "' (" + b.type() + ") failed: " + error;
      if (r.log) r.log->add(LogLevel::Error, b.id(), b.name(), node.error);
    }
  }
  if (r.observer) r.observer->blockFinished(b, node.status, node.dur);
}

constexpr std::size_t kWideFanOut = 16;

// Counts one finished predecessor of `node`; true when it was the last. A block with a single
// predecessor in the pass is made ready by that one alone, with no atomic read-modify-write (a
// locked instruction): a chain never pays one. Others count down their pending predecessors.
inline bool lastPredecessor(RunData::Node& node) {
  return node.single || node.pending.fetch_sub(1, std::memory_order_acq_rel) == 1;
}

// A block whose last run took less than this is run on the worker that made it ready rather
// than handed to another: waking a worker and moving the data costs more than the block.
constexpr std::chrono::nanoseconds kCheapBlock{20000};
bool isCheap(const RunData& r, int n) {
  const RunData::Node& node = r.node(n);
  return r.timing && node.timed && node.dur < kCheapBlock;
}
void startChain(RunData& r, tbb::task_group& tg, int n);

// Runs `n`, then whichever successor it made ready, on this thread; further ready successors
// go to the task group. So a chain never leaves its worker and never wakes another.
void runChain(RunData& r, tbb::task_group& tg, int n, Clock::time_point& clock) {
  while (true) {
    execNode(r, n, clock);
    const RunData::Node& done = r.node(n);
    const int* const succ = done.succ;
    const std::size_t succCount = static_cast<std::size_t>(done.succCount);
    if (succCount > kWideFanOut) {
      // A wide fan-out: split the successors recursively, so idle workers steal halves of
      // the range instead of one tiny task at a time.
      handOver();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, succCount, 8), [&](const tbb::blocked_range<std::size_t>& range) {
        takeOver();
        Clock::time_point c{};  // (read by the first block that is timed)
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const int s = succ[i];
          if (r.inSet[at(s)] && lastPredecessor(r.node(s))) runChain(r, tg, s, c);
        }
        handOver();
      });
      takeOver();
      return;
    }
    int next = -1;
    for (std::size_t i = 0; i < succCount; ++i) {
      const int s = succ[i];
      if (!r.inSet[at(s)]) continue;
      if (lastPredecessor(r.node(s))) {
        if (next < 0) {
          next = s;
        } else if (isCheap(r, s)) {
          runChain(r, tg, s, clock);  // cheaper to run here than to wake a worker for it
        } else {
          handOver();
          tg.run([&r, &tg, s] {
            takeOver();
            startChain(r, tg, s);
            handOver();
          });
        }
      }
    }
    if (next < 0) return;
    n = next;
  }
}

void startChain(RunData& r, tbb::task_group& tg, int n) {
  Clock::time_point clock{};  // (read by the first block that is timed)
  runChain(r, tg, n, clock);
}

}  // namespace

void runBlocks(RunData& r, const std::vector<int>& list, WorkerArena* arena) {
  if (list.empty()) return;
  for (int n : list) r.inSet[at(n)] = 1;
  r.roots.clear();
  for (int n : list) {
    int c = 0;
    for (int pr : r.plan->node(n).preds) c += r.inSet[at(pr)];
    r.node(n).pending.store(c, std::memory_order_relaxed);
    r.node(n).single = c == 1;
    if (c == 0) r.roots.push_back(n);
  }
  auto body = [&] {
    tbb::task_group tg;
    // Decide once which roots run here: a spawned root may finish (and become "cheap")
    // before this loop ends, and must not run twice.
    r.localRoots.clear();
    for (std::size_t i = 1; i < r.roots.size(); ++i) {
      const int root = r.roots[i];
      if (isCheap(r, root)) {
        r.localRoots.push_back(root);
        continue;
      }
      handOver();
      tg.run([&r, &tg, root] {
        takeOver();
        startChain(r, tg, root);
        handOver();
      });
    }
    for (int root : r.localRoots) startChain(r, tg, root);
    startChain(r, tg, r.roots.front());
    tg.wait();
    takeOver();
  };
  handOver();
  if (arena)
    arena->arena().execute(body);
  else
    body();
  takeOver();
  for (int n : list) r.inSet[at(n)] = 0;
}

}  // namespace inet
