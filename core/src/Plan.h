#pragma once
// Internal: a compiled net. compilePlan() makes it from a net once per structure; nothing
// changes it afterwards. What changes while the net runs (statuses, counters, the loops'
// histories) is a run's own state, RunData.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

struct Plan {
  /// Where an input (or a loop's criterion) takes its value from: output `output` of plan
  /// node `node`, or the history of rule `history`.
  struct Source {
    int node = -1;
    int output = -1;
    int history = -1;
    bool linked() const { return node >= 0; }
  };
  struct Node {
    Block* block = nullptr;
    int id = 0;
    std::vector<int> succ, preds;  // plan indices along normal links, unique; off blocks have neither
    std::vector<Source> in;        // per input port
    bool off = false;              // does not run (designer-only, or outside a sub-net's ports)
    bool stream = false;           // a Stream source: runs in every pass
  };
  struct Rule {
    FeedbackRule rule;
    int node = -1;                  // the feedback block
    Source criterion;               // the evaluator's output the feedback link carries
    std::vector<int> closure;       // plan indices re-run per iteration, topological order
    std::vector<const ParamSpec*> specs;
    std::vector<int> paramIdx;
    std::vector<int> paramNode;     // plan index of the block owning each parameter
    bool historyConsumed = false;   // a link reads the loop's history
  };

  std::vector<Node> nodes;
  std::vector<int> topo;            // plan indices, topological order over normal links
  std::map<int, int> index;         // block id -> plan index
  std::vector<Rule> rules;
  std::vector<Problem> problems;    // validation problems: nothing runs
  bool hasStream = false;           // some block that runs is a Stream source
  std::uint64_t version = 0;        // Net::structureVersion() compiled
  std::uint64_t shapes = 0;         // Block::shapeEpoch() compiled

  const Node& node(int n) const { return nodes[static_cast<std::size_t>(n)]; }
  /// The plan index of a block, or -1.
  int find(int blockId) const {
    auto it = index.find(blockId);
    return it == index.end() ? -1 : it->second;
  }
  /// True when the plan is the compiled form of `net` as it is now.
  bool current(const Net& net) const { return version == net.structureVersion() && shapes == Block::shapeEpoch(); }
};

/// Compiles `net` for runs with `options` (designer-only blocks, sub-net mode). A net that
/// does not validate gives a plan with problems and no nodes.
std::shared_ptr<const Plan> compilePlan(Net& net, const RunOptions& options);

}  // namespace inet
