#pragma once
// Times the framework and a hand-written baseline in the same benchmark, interleaved
// iteration by iteration (alternating which goes first), and reports both and their ratio:
// of the means (ratio), and of the medians (ratio_median), which a few stalled iterations
// (another process, a thread pool waking up) do not move.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace inet::bench {

template <class Framework, class Baseline>
void compare(benchmark::State& state, Framework&& framework, Baseline&& baseline, double itemsPerRun = 1) {
  using Clock = std::chrono::steady_clock;
  double tf = 0, tb = 0;
  long n = 0;
  std::vector<double> fs, bs;
  for (auto _ : state) {
    double f = 0, b = 0;
    if (n % 2 == 0) {
      auto t0 = Clock::now();
      framework();
      auto t1 = Clock::now();
      baseline();
      auto t2 = Clock::now();
      f = std::chrono::duration<double>(t1 - t0).count();
      b = std::chrono::duration<double>(t2 - t1).count();
    } else {
      auto t0 = Clock::now();
      baseline();
      auto t1 = Clock::now();
      framework();
      auto t2 = Clock::now();
      b = std::chrono::duration<double>(t1 - t0).count();
      f = std::chrono::duration<double>(t2 - t1).count();
    }
    tf += f;
    tb += b;
    fs.push_back(f);
    bs.push_back(b);
    ++n;
    state.SetIterationTime(f);
  }
  if (n == 0) return;
  state.counters["framework_us"] = tf / static_cast<double>(n) * 1e6;
  state.counters["baseline_us"] = tb / static_cast<double>(n) * 1e6;
  state.counters["ratio"] = tb > 0 ? tf / tb : 0;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  double mf = median(fs), mb = median(bs);
  state.counters["framework_median_us"] = mf * 1e6;
  state.counters["baseline_median_us"] = mb * 1e6;
  state.counters["ratio_median"] = mb > 0 ? mf / mb : 0;
  if (itemsPerRun > 1) {
    state.counters["framework_ns_per_item"] = tf / static_cast<double>(n) / itemsPerRun * 1e9;
    state.counters["baseline_ns_per_item"] = tb / static_cast<double>(n) / itemsPerRun * 1e9;
  }
}

}  // namespace inet::bench
