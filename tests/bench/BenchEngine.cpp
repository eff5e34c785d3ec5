// Engine overhead: the scheduler against a oneTBB flow graph of the same shape, and the cost
// of one feedback iteration.

#include <tbb/flow_graph.h>
#include <tbb/task_arena.h>

#include <memory>
#include <vector>

#include "Compare.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"

using namespace inet;

namespace {

struct Chain {
  Net net;
  int last = 0;
  explicit Chain(int n) {
    int prev = net.addBlock("Test/Nop", "src");
    for (int i = 1; i < n; ++i) {
      int b = net.addBlock("Test/Nop");
      net.connect({prev, "out", b, "in"});
      prev = b;
    }
    last = prev;
  }
};

void BM_Chain10000(benchmark::State& state) {
  const int n = 10000;
  Chain c(n);
  RunOptions o;
  o.incremental = false;
  o.threads = static_cast<int>(state.range(0));
  o.timing = state.range(1) != 0;
  Executor ex(c.net, o);
  ex.run();
  tbb::task_arena arena(o.threads);
  tbb::flow::graph g;
  std::vector<std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>>> nodes;
  arena.execute([&] {
    for (int i = 0; i < n; ++i) {
      nodes.push_back(std::make_unique<tbb::flow::continue_node<tbb::flow::continue_msg>>(
          g, [](const tbb::flow::continue_msg&) {}));
      if (i) tbb::flow::make_edge(*nodes[static_cast<std::size_t>(i - 1)], *nodes.back());
    }
  });
  bench::compare(
      state, [&] { ex.run(); },
      [&] {
        arena.execute([&] {
          nodes.front()->try_put(tbb::flow::continue_msg());
          g.wait_for_all();
        });
      },
      n);
}
BENCHMARK(BM_Chain10000)->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"threads", "timing"})->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_FanOut10000(benchmark::State& state) {
  const int n = 10000;
  Net net;
  int src = net.addBlock("Test/Nop", "src");
  int sink = net.addBlock("Test/Gather", "sink");
  net.block(sink)->setParam("count", std::int64_t{n});
  for (int i = 0; i < n; ++i) {
    int b = net.addBlock("Test/Nop");
    net.connect({src, "out", b, "in"});
    net.connect({b, "out", sink, ("in" + std::to_string(i)).c_str()});
  }
  RunOptions o;
  o.incremental = false;
  o.threads = static_cast<int>(state.range(0));
  o.timing = state.range(1) != 0;
  Executor ex(net, o);
  if (ex.run().status != RunStatus::Done) state.SkipWithError("the fan-out net did not run");
  tbb::task_arena arena(o.threads);
  tbb::flow::graph g;
  using Node = tbb::flow::continue_node<tbb::flow::continue_msg>;
  auto body = [](const tbb::flow::continue_msg&) {};
  std::unique_ptr<Node> first, last;
  std::vector<std::unique_ptr<Node>> mids;
  arena.execute([&] {
    first = std::make_unique<Node>(g, body);
    last = std::make_unique<Node>(g, body);
    for (int i = 0; i < n; ++i) {
      mids.push_back(std::make_unique<Node>(g, body));
      tbb::flow::make_edge(*first, *mids.back());
      tbb::flow::make_edge(*mids.back(), *last);
    }
  });
  bench::compare(
      state, [&] { ex.run(); },
      [&] {
        arena.execute([&] {
          first->try_put(tbb::flow::continue_msg());
          g.wait_for_all();
        });
      },
      n + 2);
}
BENCHMARK(BM_FanOut10000)->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"threads", "timing"})->UseManualTime()->Unit(benchmark::kMicrosecond);

// One pass = a first pass plus `iters` feedback iterations over 3 blocks (f -> a -> b -> f).
void BM_FeedbackIteration(benchmark::State& state) {
  const int iters = 10000;
  Net net;
  int f = net.addBlock("Test/Function", "f");
  int a = net.addBlock("Test/Add", "a");
  int b = net.addBlock("Test/Add", "b");
  net.connect({f, "y", a, "a"});
  net.connect({a, "sum", b, "a"});
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::None;
  r.params = {{"k", -1000, 1000, 1, -1000.0, 0}};
  r.maxIterations = iters;
  net.setFeedback(r);
  net.connect({b, "sum", f, FeedbackInput, true});
  RunOptions o;
  o.threads = 1;
  Executor ex(net, o);
  if (ex.run().feedback.size() != 1) state.SkipWithError("the loop did not run");
  volatile double sink = 0;
  bench::compare(
      state,
      [&] {
        net.block(f)->markDirty();
        ex.run();
      },
      [&] {  // the same arithmetic and sweep, written by hand
        double best = 1e300;
        for (int k = -1000, i = 0; i <= iters; ++i, ++k) {
          double y = (k - 0.0) * (k - 0.0);
          double s = y + 0.0 + 0.0;
          best = s < best ? s : best;
        }
        sink = best;
      },
      iters);
  state.counters["per_iteration_us"] =
      state.counters["framework_us"] / iters;  // 3 blocks re-run and one rule decision per iteration
  (void)sink;
}
BENCHMARK(BM_FeedbackIteration)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
