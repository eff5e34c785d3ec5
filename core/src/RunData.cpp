#include "RunData.h"

namespace inet {

bool isBad(BlockStatus s) {
  return s == BlockStatus::Failed || s == BlockStatus::Skipped || s == BlockStatus::Cancelled;
}

RunData::RunData(std::shared_ptr<const Plan> p)
    : plan(std::move(p)), nodes(std::make_unique<Node[]>(plan->nodes.size())), history(plan->rules.size()) {
  const std::size_t count = plan->nodes.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Plan::Node& pn = plan->nodes[i];
    Node& n = nodes[i];
    n.block = pn.block;
    n.succ = pn.succ.data();
    n.succCount = static_cast<int>(pn.succ.size());
    n.in.reserve(pn.in.size());
    n.inSrc.reserve(pn.in.size());
    for (const Plan::Source& s : pn.in) {
      n.in.push_back(slot(s));
      n.inSrc.push_back(s.node);
    }
  }
  inSet.assign(count, 0);
  need.assign(count, 0);
  list.reserve(count);
  roots.reserve(count);
  localRoots.reserve(count);
}

const Value* RunData::slot(const Plan::Source& s) const {
  if (!s.linked()) return nullptr;
  if (s.history >= 0) return &history[static_cast<std::size_t>(s.history)];
  return &plan->node(s.node).block->outputValues()[static_cast<std::size_t>(s.output)];
}

void RunData::beginPass(std::uint64_t pass, const RunOptions& options, std::atomic<bool>* cancel) {
  context.cancel = cancel;
  context.endOfStream.store(false);
  context.pass = pass;
  context.log = options.log;
  observer = options.observer;
  log = options.log;
  timing = options.timing;
  for (std::size_t i = 0; i < plan->nodes.size(); ++i) {
    nodes[i].total = std::chrono::nanoseconds{0};
    nodes[i].runs = 0;
  }
}

}  // namespace inet
