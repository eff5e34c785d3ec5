#pragma once
// Internal: Algorithm 2. After the first pass of a run, drives every feedback loop that ran:
// asks each loop's controller for the next values, re-runs the union of the closures of the
// loops that go on, and ends each loop with its chosen values in place.

#include <chrono>
#include <vector>

#include "RunData.h"

namespace inet {

class WorkerArena;

class FeedbackDriver {
 public:
  using Clock = std::chrono::steady_clock;

  /// Before the first pass: the loops whose feedback block runs (need[]) start from their
  /// declared initial values (bump-free), and consumers of a history see an empty one.
  static void prepare(RunData& run);

  FeedbackDriver(RunData& run, WorkerArena* arena, Clock::time_point start);
  /// Iterates until every loop that ran in the first pass has finished; the results in the
  /// order the loops finished.
  std::vector<FeedbackResult> iterate();

 private:
  struct Loop;
  void evaluate(Loop& loop);
  bool propose(Loop& loop);
  void publishHistory(int rule, const FeedbackResult& result);

  RunData& run_;
  WorkerArena* arena_;
  Clock::time_point start_;
};

}  // namespace inet
