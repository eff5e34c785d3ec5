#include "Plan.h"

#include <algorithm>

#include "CoreBlocks.h"

namespace inet {

// compilePlan() runs these passes in order, each over the result of the ones before, as a
// compiler does: nodes, rules, links, order, off blocks, loop closures.
namespace {

std::size_t at(int n) { return static_cast<std::size_t>(n); }

void indexNodes(Net& net, Plan& p) {
  const std::vector<int> ids = net.blockIds();
  p.nodes.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    p.index[ids[i]] = static_cast<int>(i);
    Plan::Node& n = p.nodes[i];
    n.block = net.block(ids[i]);
    n.id = ids[i];
    n.stream = n.block->info().has(Stream);
    n.in.assign(n.block->inputs().size(), {});
  }
}

// Rules come before links: a link from a loop's "history" reads the rule's history.
void collectRules(const Net& net, Plan& p) {
  for (const FeedbackRule& r : net.feedbackRules()) {
    Plan::Rule pr;
    pr.rule = r;
    pr.node = p.find(r.block);
    for (const FeedbackParam& fp : r.params) {
      const int owner = fp.block ? fp.block : r.block;
      const Block* b = net.block(owner);
      pr.specs.push_back(b->findParam(fp.name));
      pr.paramIdx.push_back(b->paramIndex(fp.name));
      pr.paramNode.push_back(p.find(owner));
    }
    p.rules.push_back(std::move(pr));
  }
}

int ruleIndex(const Plan& p, int blockId) {
  for (std::size_t i = 0; i < p.rules.size(); ++i)
    if (p.rules[i].rule.block == blockId) return static_cast<int>(i);
  return -1;
}

void wireLinks(const Net& net, Plan& p) {
  for (const Link& l : net.links()) {
    const int from = p.find(l.fromBlock), to = p.find(l.toBlock);
    const Block* src = p.node(from).block;
    Plan::Source s;
    s.node = from;
    const int history = ruleIndex(p, l.fromBlock);
    if (l.fromPort == HistoryOutput && history >= 0 && src->outputIndex(l.fromPort) < 0) {
      s.history = history;
      p.rules[at(history)].historyConsumed = true;
    } else {
      s.output = src->outputIndex(l.fromPort);
    }
    if (l.feedback) {
      p.rules[at(ruleIndex(p, l.toBlock))].criterion = s;
      continue;
    }
    Plan::Node& tn = p.nodes[at(to)];
    tn.in[at(tn.block->inputIndex(l.toPort))] = s;
    Plan::Node& fn = p.nodes[at(from)];
    if (std::find(fn.succ.begin(), fn.succ.end(), to) == fn.succ.end()) {
      fn.succ.push_back(to);
      tn.preds.push_back(from);
    }
  }
}

// Validation guarantees an order: every cycle passes through a feedback link.
void orderTopologically(Plan& p) {
  std::vector<int> deg(p.nodes.size());
  for (std::size_t i = 0; i < p.nodes.size(); ++i) deg[i] = static_cast<int>(p.nodes[i].preds.size());
  std::vector<int> ready;
  for (std::size_t i = p.nodes.size(); i-- > 0;)
    if (deg[i] == 0) ready.push_back(static_cast<int>(i));
  while (!ready.empty()) {
    const int n = ready.back();
    ready.pop_back();
    p.topo.push_back(n);
    for (int s : p.node(n).succ)
      if (--deg[at(s)] == 0) ready.push_back(s);
  }
}

void markClosure(const Plan& p, std::vector<char>& off, std::vector<int> stack, bool forward) {
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (off[at(n)]) continue;
    off[at(n)] = 1;
    for (int q : forward ? p.node(n).succ : p.node(n).preds) stack.push_back(q);
  }
}

// Blocks that are off: designer-only ones outside the Designer and in sub-nets; in a sub-net
// everything before a Net/Input and after a Net/Output. A block whose required input comes from
// an off block is off; an optional input from an off block is simply unlinked. Off blocks are
// no one's predecessors.
void markOffBlocks(Plan& p, const RunOptions& opt) {
  std::vector<char> off(p.nodes.size(), 0);
  for (std::size_t i = 0; i < p.nodes.size(); ++i)
    if (p.nodes[i].block->info().has(DesignerOnly) && (!opt.designer || opt.subnet)) off[i] = 1;
  if (opt.subnet) {
    for (const Plan::Node& n : p.nodes) {
      if (n.block->type() == NetInputType) markClosure(p, off, n.preds, false);
      if (n.block->type() == NetOutputType) markClosure(p, off, n.succ, true);
    }
  }
  for (int n : p.topo) {
    Plan::Node& node = p.nodes[at(n)];
    for (std::size_t k = 0; k < node.in.size(); ++k) {
      const int s = node.in[k].node;
      if (s < 0 || !off[at(s)]) continue;
      if (node.block->inputs()[k].optional)
        node.in[k] = {};
      else
        off[at(n)] = 1;
    }
  }
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    Plan::Node& node = p.nodes[i];
    node.off = off[i];
    node.preds.erase(std::remove_if(node.preds.begin(), node.preds.end(), [&](int q) { return off[at(q)]; }),
                     node.preds.end());
    if (node.off) node.succ.clear();
    if (!node.off && node.stream) p.hasStream = true;
  }
}

// A loop re-runs its feedback block, the blocks whose parameters it drives, and everything
// downstream of them: the paper's extended post blocks.
void computeClosures(Plan& p) {
  for (Plan::Rule& r : p.rules) {
    std::vector<char> in(p.nodes.size(), 0);
    in[at(r.node)] = 1;
    for (int n : r.paramNode) in[at(n)] = 1;
    for (int n : p.topo) {
      if (!in[at(n)] || p.node(n).off) continue;
      for (int s : p.node(n).succ) in[at(s)] = 1;
    }
    for (int n : p.topo)
      if (in[at(n)] && !p.node(n).off) r.closure.push_back(n);
  }
}

}  // namespace

std::shared_ptr<const Plan> compilePlan(Net& net, const RunOptions& options) {
  auto p = std::make_shared<Plan>();
  p->version = net.structureVersion();
  p->shapes = Block::shapeEpoch();
  p->problems = net.validate();
  if (!p->problems.empty()) return p;
  indexNodes(net, *p);
  collectRules(net, *p);
  wireLinks(net, *p);
  orderTopologically(*p);
  markOffBlocks(*p, options);
  computeClosures(*p);
  return p;
}

}  // namespace inet
