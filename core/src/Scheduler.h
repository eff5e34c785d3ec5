#pragma once
// Internal: Algorithm 1 on a thread pool. Runs a list of plan nodes in parallel, each as soon
// as its predecessors in the list have finished; the worker that finishes a block runs the
// next ready one itself, so a chain never wakes another thread.

#include <memory>
#include <vector>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

#include "RunData.h"

namespace inet {

/// The worker threads of an executor, and what makes them nicer when they join
/// (RunOptions::niceness). Kept across recompiled plans: a new oneTBB arena gets its worker
/// threads only some 0.1 s after another arena was used.
class WorkerArena {
 public:
  WorkerArena(int threads, int niceness);
  ~WorkerArena();
  int threads() const { return threads_; }
  int niceness() const { return niceness_; }
  tbb::task_arena& arena() { return arena_; }

 private:
  class Nicer;
  const int threads_, niceness_;
  tbb::task_arena arena_;
  std::unique_ptr<Nicer> nicer_;  // declared after the arena: it stops observing first
};

/// Executes the nodes in `list` (topological order) honouring the links among them, in
/// `arena` (nullptr: the caller's arena, as a sub-net inside an outer run does).
void runBlocks(RunData& run, const std::vector<int>& list, WorkerArena* arena);

}  // namespace inet
