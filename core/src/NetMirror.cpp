#include "NetMirror.h"

#include "BlockAccess.h"
#include "CoreBlocks.h"
#include "RunData.h"

namespace inet {

namespace {

std::unique_ptr<Block> cloneOf(const Block& b) {
  const BlockRegistry* r = registryOf(b);
  std::unique_ptr<Block> c = r ? r->create(b.type()) : nullptr;
  if (!c) throw Error("block '" + b.name() + "' (" + b.type() + ") cannot run: its type is in no block registry");
  c->setBaseDir(BlockAccess::baseDir(b));
  return c;
}

// A name no block of either net has, for a block of the copy whose final name may still be taken.
std::string freeName(const Net& a, const Net& b, int id) {
  std::string n = "mirror" + std::to_string(id);
  while (a.blockByName(n) || b.blockByName(n)) n += "x";
  return n;
}

}  // namespace

NetMirror::NetMirror(Net& source) : source_(source), copy_(std::make_unique<Net>(source.registry())) {}
NetMirror::~NetMirror() = default;

std::vector<Problem> NetMirror::take() {
  // The source is validated again only when its structure or some block's ports changed.
  const bool structural = structure_ != source_.structureVersion() || shapes_ != Block::shapeEpoch();
  if (structural) {
    std::vector<Problem> problems = source_.validate();
    if (!problems.empty()) {
      structure_ = 0;  // look again next time
      return problems;
    }
  }
  bool changed = false;
  try {
    changed = takeBlocks();
  } catch (const std::exception& e) {
    structure_ = 0;
    return {{-1, e.what()}};
  }
  // A new structure version with the same links, rules and exposed parameters (an undo that
  // restored the net as it was) leaves the copy as it is: no recompilation, nothing to rerun.
  if (changed || (structure_ != source_.structureVersion() && !sameStructure())) takeStructure();
  structure_ = source_.structureVersion();
  shapes_ = Block::shapeEpoch();
  return {};
}

bool NetMirror::takeBlocks() {
  bool changed = false;
  for (int id : copy_->blockIds())
    if (!source_.block(id)) {
      copy_->removeBlock(id);
      synced_.erase(id);
      changed = true;
    }
  // Names move in two steps, so that two blocks may swap theirs.
  std::vector<int> renamed;
  for (int id : source_.blockIds()) {
    const Block& from = *source_.block(id);
    Block* to = copy_->block(id);
    auto it = synced_.find(id);
    const bool replace = !to || it == synced_.end() || to->type() != from.type() || it->second.shape != from.shapeVersion();
    if (replace) {
      if (to) copy_->removeBlock(id);
      std::unique_ptr<Block> c = cloneOf(from);
      Block* made = c.get();
      copy_->addBlock(std::move(c), freeName(*copy_, source_, id), id);
      Synced& s = synced_[id];
      s = {};
      takeParams(from, *made, s, true);
      s.shape = from.shapeVersion();
      renamed.push_back(id);
      changed = true;
      to = made;
    } else {
      takeParams(from, *to, it->second, false);
      if (to->name() != from.name()) {
        copy_->renameBlock(id, freeName(*copy_, source_, id));
        renamed.push_back(id);
      }
    }
    if (from.isDirty()) {
      to->markDirty();
      BlockAccess::clean(*source_.block(id));  // the copy has it now
    }
    if (auto* in = dynamic_cast<const NetInputBlock*>(&from)) static_cast<NetInputBlock*>(to)->inject(in->injected());
  }
  for (int id : renamed) copy_->renameBlock(id, source_.block(id)->name());
  return changed;
}

// Parameter values in the order of the source's parameters: setting one may change the
// others (a sub-net's file brings the parameters it exposes).
void NetMirror::takeParams(const Block& from, Block& to, Synced& synced, bool fresh) {
  const std::vector<ParamSpec>& specs = from.params();
  if (!fresh && synced.taken.size() == specs.size()) {
    bool same = true;
    for (std::size_t i = 0; i < specs.size() && same; ++i)
      same = BlockAccess::value(from, static_cast<int>(i)) == synced.taken[i];
    if (same) return;
  }
  synced.taken.clear();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ParamValue& v = BlockAccess::value(from, static_cast<int>(i));
    synced.taken.push_back(v);
    const int k = to.paramIndex(specs[i].name);
    if (k < 0) continue;
    if (!fresh && BlockAccess::value(to, k) == v) continue;
    if (fresh && !from.isParamSet(specs[i].name)) continue;  // the default, as made
    BlockAccess::setParam(to, k, v);
  }
}

bool NetMirror::sameStructure() const {
  return copy_->links() == source_.links() && copy_->feedbackRules() == source_.feedbackRules() &&
         copy_->exposedParams() == source_.exposedParams();
}

void NetMirror::takeStructure() {
  Net& c = *copy_;
  for (const ExposedParam& e : std::vector<ExposedParam>(c.exposedParams())) c.unexposeParam(e.block, e.param);
  for (const Link& l : std::vector<Link>(c.links())) c.disconnect(l.toBlock, l.toPort);
  for (const FeedbackRule& r : std::vector<FeedbackRule>(c.feedbackRules())) c.removeFeedback(r.block);
  auto refused = [](const std::string& what, const std::string& why) {
    if (!why.empty()) throw Error("the net changed while it was copied for a run: " + what + ": " + why);
  };
  for (const FeedbackRule& r : source_.feedbackRules()) refused("feedback rule", c.setFeedback(r));
  for (const Link& l : source_.links()) refused("link", c.connect(l));
  for (const ExposedParam& e : source_.exposedParams()) refused("exposed parameter", c.exposeParam(e));
  c.setFileName(source_.fileName());
}

void NetMirror::give(const RunData& run) {
  // Every output that differs from the net's goes over (a pointer comparison each), so a pass
  // whose results were not given is caught up with by the next give().
  const Plan& p = *run.plan;
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const Block& from = *p.nodes[i].block;
    Block* to = source_.block(p.nodes[i].id);
    if (!to || to->type() != from.type() || to->outputValues().size() != from.outputValues().size()) continue;
    Value* out = BlockAccess::outputs(*to);
    bool changed = run.nodes[i].runs > 0;
    for (std::size_t k = 0; k < from.outputValues().size(); ++k)
      if (out[k].identity() != from.outputValues()[k].identity() || out[k].type() != from.outputValues()[k].type()) {
        out[k] = from.outputValues()[k];
        changed = true;
      }
    if (!changed) continue;
    // What a sub-net's blocks computed inside, for a look into the sub-net after the run.
    const auto* ranSub = dynamic_cast<const RunsSubNet*>(&from);
    auto* mySub = dynamic_cast<RunsSubNet*>(to);
    if (ranSub && mySub && ranSub->inner() && mySub->inner()) mySub->inner()->adoptOutputs(*ranSub->inner());
  }
  // The values feedback loops chose, unless the parameter was edited since the pass began.
  for (const Plan::Rule& r : p.rules)
    for (std::size_t k = 0; k < r.paramNode.size(); ++k) {
      const Plan::Node& owner = p.node(r.paramNode[k]);
      Block* to = source_.block(owner.id);
      auto it = synced_.find(owner.id);
      if (!to || it == synced_.end() || to->type() != owner.block->type()) continue;
      const int idx = to->paramIndex(r.rule.params[k].name);
      const auto ti = static_cast<std::size_t>(idx);
      if (idx < 0 || ti >= it->second.taken.size() || BlockAccess::value(*to, idx) != it->second.taken[ti]) continue;
      const ParamValue& chosen = BlockAccess::value(*owner.block, r.paramIdx[k]);
      BlockAccess::setQuietly(*to, idx, chosen);
      it->second.taken[ti] = chosen;
    }
}

}  // namespace inet
