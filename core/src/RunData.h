#pragma once
// Internal: the state of the runs of one plan. The plan says what is linked to what; this
// holds what happened: each block's status, times and last error, the loops' histories, and
// the scratch lists a pass works with (sized once, so a pass allocates nothing per block).

#include <atomic>
#include <cstdint>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "Plan.h"
#include "RunState.h"

namespace inet {

struct RunData {
  using Clock = std::chrono::steady_clock;

  // One cache line apiece at least: workers write their nodes' status concurrently.
  struct alignas(64) Node {
    // What the scheduler reads of the plan for every run, copied here so that running a block
    // touches its own node only (the plan never changes under a RunData).
    Block* block = nullptr;
    const int* succ = nullptr;     // the plan node's successors
    int succCount = 0;
    std::vector<const Value*> in;  // per input port: the slot it reads, or null
    std::vector<int> inSrc;        // per input port: plan index of the source, or -1
    std::atomic<int> pending{0};
    bool single = false;           // one predecessor in this pass: it alone makes the block ready
    BlockStatus status = BlockStatus::Idle;
    std::chrono::nanoseconds dur{0}, total{0};
    int runs = 0;
    bool timed = false;            // dur holds a measured duration
    bool timeEvery = true;         // time every run (the last measured one took kTimeEveryRun or more)
    std::uint8_t untimed = 0;      // runs since the last measured one (a short block is timed 1 run in kTimingSample)
    bool ok = false;               // outputs are those of a successful run
    std::string error;             // the message of its last failure
  };

  explicit RunData(std::shared_ptr<const Plan> plan);
  RunData(const RunData&) = delete;
  RunData& operator=(const RunData&) = delete;

  /// Resets the per-pass counters; `options` and `cancel` apply to this pass.
  void beginPass(std::uint64_t pass, const RunOptions& options, std::atomic<bool>* cancel);
  Node& node(int n) { return nodes[static_cast<std::size_t>(n)]; }
  const Node& node(int n) const { return nodes[static_cast<std::size_t>(n)]; }
  /// The value a plan source points at now (nullptr when unlinked).
  const Value* slot(const Plan::Source& s) const;

  std::shared_ptr<const Plan> plan;
  std::unique_ptr<Node[]> nodes;
  std::vector<Value> history;       // per rule: the matrix a "history" link reads
  RunState context;                 // what ProcessContext sees: cancel flag, pass, end of stream, log
  ExecutionObserver* observer = nullptr;
  EventLog* log = nullptr;
  bool timing = true;

  // Scratch of a pass.
  std::vector<char> inSet, need;
  std::vector<int> list, roots, localRoots;
};

bool isBad(BlockStatus s);

}  // namespace inet
