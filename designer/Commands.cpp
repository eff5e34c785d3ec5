#include "Commands.h"

#include <algorithm>

namespace inet::designer {

NetJournal::NetJournal(Net& net) : net_(net) {
  handle_ = net_.observe([this](const NetChange& c) { record(c); });
}

NetJournal::~NetJournal() {
  if (handle_) net_.unobserve(handle_);
}

std::vector<JournalStep> NetJournal::take() {
  if (handle_) net_.unobserve(handle_);
  handle_ = 0;
  return std::move(steps_);
}

void NetJournal::record(const NetChange& c) {
  using K = NetChange::Kind;
  JournalStep s;
  s.change = c;
  s.change.taken = nullptr;
  switch (c.kind) {
    case K::PortsChanged:
      // Follows from a parameter: undoing that parameter changes the ports back. Only values
      // the block lost with its old parameters (a sub-net reloaded) need putting back.
      if (c.dropped.empty()) return;
      break;
    case K::Replaced:
    case K::Destroyed:
      replaced_ = true;
      return;
    case K::BlockAdded:
      if (const Block* b = net_.block(c.block)) s.name = b->name();
      break;
    case K::BlockRemoved:
      if (c.taken && *c.taken) {
        s.name = (*c.taken)->name();
        s.block = std::move(*c.taken);  // kept, results and all, for an undo to put back
      }
      break;
    case K::BlockRenamed:
      if (const Block* b = net_.block(c.block)) s.name = b->name();
      break;
    case K::BlockMoved:
      std::tie(s.x, s.y) = net_.position(c.block);
      break;
    case K::ParamChanged:
      if (const Block* b = net_.block(c.block)) {
        if (!b->findParam(c.param)) return;
        s.after = b->paramValue(c.param);
        s.afterSet = b->isParamSet(c.param);
        if (s.after == c.before && s.afterSet == c.beforeSet) return;  // no change at all
      }
      break;
    case K::FeedbackChanged:
      if (const FeedbackRule* r = net_.feedback(c.block)) s.rule = *r;
      break;
    case K::ExposedChanged:
      s.exposed = net_.exposedParams();
      break;
    case K::LinkAdded:
    case K::LinkRemoved:
      break;
  }
  steps_.push_back(std::move(s));
}

namespace {

std::string blockName(const Net& net, int id) {
  const Block* b = net.block(id);
  return b ? b->name() : "#" + std::to_string(id);
}

void setParamState(Net& net, int block, const std::string& name, const ParamValue& v, bool set,
                   std::vector<std::string>& notes) {
  Block* b = net.block(block);
  if (!b) return;
  if (!b->findParam(name)) {
    notes.push_back(blockName(net, block) + "." + name + " = " + formatParam(v) + " (left out): the block has no such parameter now");
    return;
  }
  try {
    if (set)
      b->setParam(name, v);
    else
      b->resetParam(name);
  } catch (const std::exception& e) {
    notes.push_back(blockName(net, block) + "." + name + " = " + formatParam(v) + " (left out): " + e.what());
  }
}

void connect(Net& net, const Link& l, std::vector<std::string>& notes) {
  const std::string why = net.connect(l);
  if (!why.empty())
    notes.push_back("the link " + blockName(net, l.fromBlock) + "." + l.fromPort + " -> " + blockName(net, l.toBlock) + "." +
                    l.toPort + " (left out): " + why);
}

void setRule(Net& net, int block, const std::optional<FeedbackRule>& rule, std::vector<std::string>& notes) {
  if (!rule) {
    net.removeFeedback(block, /*keepLink=*/true);
    return;
  }
  const std::string why = net.setFeedback(*rule);
  if (!why.empty()) notes.push_back("the feedback rule of " + blockName(net, block) + " (left out): " + why);
}

void setExposed(Net& net, const std::vector<ExposedParam>& want, std::vector<std::string>& notes) {
  const std::vector<ExposedParam> now = net.exposedParams();
  for (const ExposedParam& e : now)
    if (std::find(want.begin(), want.end(), e) == want.end()) net.unexposeParam(e.block, e.param);
  for (const ExposedParam& e : want)
    if (std::find(now.begin(), now.end(), e) == now.end())
      if (const std::string why = net.exposeParam(e); !why.empty())
        notes.push_back("exposing " + blockName(net, e.block) + "." + e.param + " as " + e.as + " (left out): " + why);
}

}  // namespace

void undoStep(Net& net, JournalStep& s, std::vector<std::string>& notes) {
  using K = NetChange::Kind;
  const NetChange& c = s.change;
  switch (c.kind) {
    case K::BlockAdded:
      s.x = net.position(c.block).first;
      s.y = net.position(c.block).second;
      s.block = net.takeBlock(c.block);
      break;
    case K::BlockRemoved:
      if (s.block) {
        net.addBlock(std::move(s.block), s.name, c.block);
        net.setPosition(c.block, c.x, c.y);
        if (c.rule) setRule(net, c.block, c.rule, notes);
      }
      break;
    case K::BlockRenamed: net.renameBlock(c.block, c.oldName); break;
    case K::BlockMoved: net.setPosition(c.block, c.x, c.y); break;
    case K::ParamChanged: setParamState(net, c.block, c.param, c.before, c.beforeSet, notes); break;
    case K::PortsChanged:
      for (const auto& [name, v] : c.dropped) setParamState(net, c.block, name, v, true, notes);
      break;
    case K::LinkAdded: net.disconnect(c.link.toBlock, c.link.toPort); break;
    case K::LinkRemoved: connect(net, c.link, notes); break;
    case K::FeedbackChanged: setRule(net, c.block, c.rule, notes); break;
    case K::ExposedChanged: setExposed(net, c.exposed, notes); break;
    default: break;
  }
}

void redoStep(Net& net, JournalStep& s, std::vector<std::string>& notes) {
  using K = NetChange::Kind;
  const NetChange& c = s.change;
  switch (c.kind) {
    case K::BlockAdded:
      if (s.block) {
        net.addBlock(std::move(s.block), s.name, c.block);
        net.setPosition(c.block, s.x, s.y);
      }
      break;
    case K::BlockRemoved: s.block = net.takeBlock(c.block); break;
    case K::BlockRenamed: net.renameBlock(c.block, s.name); break;
    case K::BlockMoved: net.setPosition(c.block, s.x, s.y); break;
    case K::ParamChanged: setParamState(net, c.block, c.param, s.after, s.afterSet, notes); break;
    case K::LinkAdded: connect(net, c.link, notes); break;
    case K::LinkRemoved: net.disconnect(c.link.toBlock, c.link.toPort); break;
    case K::FeedbackChanged: setRule(net, c.block, s.rule, notes); break;
    case K::ExposedChanged: setExposed(net, s.exposed, notes); break;
    default: break;
  }
}

JournalCommand::JournalCommand(const QString& text, Net& net, std::vector<JournalStep> steps, int mergeId, Done done)
    : QUndoCommand(text), net_(net), steps_(std::move(steps)), mergeId_(mergeId), done_(std::move(done)) {}

void JournalCommand::undo() {
  std::vector<std::string> notes;
  for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) undoStep(net_, *it, notes);
  if (done_) done_(notes);
}

void JournalCommand::redo() {
  if (first_) {  // the edit is already done when the command is pushed
    first_ = false;
    return;
  }
  std::vector<std::string> notes;
  for (JournalStep& s : steps_) redoStep(net_, s, notes);
  if (done_) done_(notes);
}

bool JournalCommand::mergeWith(const QUndoCommand* other) {
  auto* o = dynamic_cast<const JournalCommand*>(other);
  if (!o || o->mergeId_ != mergeId_ || mergeId_ < 0 || &o->net_ != &net_) return false;
  // Successive edits with one merge key (a drag, the parameters of one block) are one step: a
  // change of a position or parameter this step changes already only moves where it ends; the
  // others follow. Edits that add or remove blocks stay steps of their own.
  using K = NetChange::Kind;
  for (const JournalStep& s : o->steps_)
    if (s.block || s.change.kind == K::BlockAdded || s.change.kind == K::BlockRemoved) return false;
  for (const JournalStep& s : o->steps_) {
    auto same = std::find_if(steps_.begin(), steps_.end(), [&](const JournalStep& m) {
      return m.change.kind == s.change.kind && m.change.block == s.change.block &&
             (s.change.kind == K::BlockMoved || (s.change.kind == K::ParamChanged && m.change.param == s.change.param));
    });
    if (same != steps_.end()) {
      same->x = s.x;
      same->y = s.y;
      same->after = s.after;
      same->afterSet = s.afterSet;
      continue;
    }
    JournalStep copy;
    copy.change = s.change;
    copy.after = s.after;
    copy.afterSet = s.afterSet;
    copy.name = s.name;
    copy.x = s.x;
    copy.y = s.y;
    copy.rule = s.rule;
    copy.exposed = s.exposed;
    steps_.push_back(std::move(copy));
  }
  return true;
}

}  // namespace inet::designer
