#pragma once
// Scaling beyond the cores at hand. From each block's time in a one-thread pass, a net's work
// (the sum of its block times) and span (the longest path of block times along its links) bound
// its speed-up on p threads: a greedy scheduler needs at most work / p + span, and no scheduler
// less than max(work / p, span), so the speed-up is at most min(p, work / span). The benchmark
// measures the speed-up on 1..N threads of the machine and prints the bound for 2, 4 and 8, so
// that a larger machine's figure can be predicted here and checked there.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "Compare.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/Session.h"

namespace inet::bench {

struct WorkSpan {
  double work = 0;  ///< seconds: every block's time
  double span = 0;  ///< seconds: the longest chain of block times along the links
};

/// The work and span of `net` from the block times of `ex`'s last pass (feedback links, which
/// close loops inside a block's run, do not count as edges).
inline WorkSpan workSpan(const Net& net, const Executor& ex) {
  std::map<int, std::vector<int>> succ;
  std::map<int, int> pending;
  for (int id : net.blockIds()) pending[id] = 0;
  for (const Link& l : net.links()) {
    if (l.feedback) continue;
    succ[l.fromBlock].push_back(l.toBlock);
    ++pending[l.toBlock];
  }
  std::map<int, double> finish;  // longest path ending with the block
  std::vector<int> ready;
  for (const auto& [id, n] : pending)
    if (n == 0) ready.push_back(id);
  WorkSpan ws;
  std::map<int, double> start;
  while (!ready.empty()) {
    const int id = ready.back();
    ready.pop_back();
    const double t = std::chrono::duration<double>(ex.duration(id)).count();
    ws.work += t;
    finish[id] = start[id] + t;
    ws.span = std::max(ws.span, finish[id]);
    for (int s : succ[id]) {
      start[s] = std::max(start[s], finish[id]);
      if (--pending[s] == 0) ready.push_back(s);
    }
  }
  return ws;
}

/// The net of `make()` on state.range(0) threads against itself on one, interleaved; counters:
/// the speed-up, the net's work and span (ms) and the bound min(p, work / span) for p = this
/// run's threads, 2, 4 and 8.
/// `feed`, when given, sets the sessions' Net/Input values before the first pass.
inline void scaling(benchmark::State& state, const std::function<std::unique_ptr<Net>()>& make,
                    const std::function<void(Session&)>& feed = {}) {
  const int threads = static_cast<int>(state.range(0));
  RunOptions o;
  o.incremental = false;  // every pass recomputes every block
  o.threads = threads;
  RunOptions o1 = o;
  o1.threads = 1;
  Session many(make(), o), single(make(), o1);
  if (feed) {
    feed(many);
    feed(single);
  }
  Executor& exMany = many.executor();
  Executor& exOne = single.executor();
  const Net& one = single.net();
  if (exMany.run().status != RunStatus::Done || exOne.run().status != RunStatus::Done) {
    state.SkipWithError("the net failed");
    return;
  }
  WorkSpan ws;
  int passes = 0;
  double work = 0, span = 0;
  compare(
      state, [&] { exMany.run(); },
      [&] {
        exOne.run();
        ws = workSpan(one, exOne);
        work += ws.work;
        span += ws.span;
        ++passes;
      });
  if (passes == 0 || span <= 0) return;
  work /= passes;
  span /= passes;
  const double parallelism = work / span;
  state.counters["threads"] = threads;
  state.counters["speedup"] = state.counters["ratio_median"] > 0 ? 1.0 / state.counters["ratio_median"] : 0;
  state.counters["work_ms"] = work * 1e3;
  state.counters["span_ms"] = span * 1e3;
  state.counters["parallelism"] = parallelism;
  state.counters["bound_here"] = std::min<double>(threads, parallelism);
  for (int p : {2, 4, 8}) state.counters["bound_" + std::to_string(p)] = std::min<double>(p, parallelism);
}

/// 1, 2, ... up to the machine's cores (at least 1 and 2).
inline void threadCounts(benchmark::internal::Benchmark* b) {
  const int n = std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
  for (int t = 1; t <= n; ++t) b->Arg(t);
  b->ArgName("threads");
}

}  // namespace inet::bench
