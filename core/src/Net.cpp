#include "logicnet/Net.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/NetFile.h"
#include "BlockAccess.h"

namespace inet {

const char* toString(Objective o) {
  switch (o) {
    case Objective::None: return "none";
    case Objective::Goal: return "goal";
    case Objective::Minimize: return "minimize";
    case Objective::Maximize: return "maximize";
  }
  return "?";
}

std::optional<Objective> objectiveFromString(std::string_view s) {
  for (auto o : {Objective::None, Objective::Goal, Objective::Minimize, Objective::Maximize})
    if (s == toString(o)) return o;
  return std::nullopt;
}

bool isValidBlockName(std::string_view name) {
  if (name.empty() || name.size() > 128) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[0])) && name[0] != '_') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

Net::Net(const BlockRegistry& registry) : registry_(&registry) {}
Net::~Net() { notify({NetChange::Kind::Destroyed, 0, {}, {}}); }

std::string Net::uniqueName(std::string_view base) const {
  std::string b;
  for (char c : base) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')
      b += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (b.empty() || !isValidBlockName(b)) b = "block" + b;
  if (!blockByName(b)) return b;
  int& next = nextSuffix_[b];
  for (int i = std::max(next, 2);; ++i) {
    std::string n = b + std::to_string(i);
    if (!blockByName(n)) {
      next = i + 1;
      return n;
    }
  }
}

int Net::addBlock(std::string_view type, std::string name, int id) {
  std::unique_ptr<Block> b = registry_->create(type);
  if (!b) throw Error("unknown block type '" + std::string(type) + "' (no loaded plug-in provides it)");
  return addBlock(std::move(b), std::move(name), id);
}

int Net::addBlock(std::unique_ptr<Block> block, std::string name, int id) {
  if (id == 0) id = nodes_.empty() ? 1 : nodes_.rbegin()->first + 1;
  if (id < 0) throw Error("block id " + std::to_string(id) + " must be positive");
  if (nodes_.count(id)) throw Error("block id " + std::to_string(id) + " is used twice");
  if (name.empty()) name = uniqueName(block->info().name());
  if (!isValidBlockName(name))
    throw Error("block name '" + name + "' is not valid: use letters, digits, '_' and '-', starting with a letter");
  if (blockByName(name)) throw Error("block name '" + name + "' is used twice");
  block->id_ = id;
  block->name_ = std::move(name);
  block->net_ = this;
  names_[block->name_] = id;
  nodes_[id].block = std::move(block);
  ++version_;
  notify({NetChange::Kind::BlockAdded, id, {}, {}});
  return id;
}

void Net::removeBlock(int id) { takeBlock(id); }

std::unique_ptr<Block> Net::takeBlock(int id) {
  auto it = nodes_.find(id);
  if (it == nodes_.end()) return nullptr;
  std::unique_ptr<Block> gone = std::move(it->second.block);
  const double gx = it->second.x, gy = it->second.y;
  names_.erase(gone->name());
  nodes_.erase(it);
  gone->net_ = nullptr;  // it is no net's block any more (an undo may put it back)
  std::vector<Link> links;
  for (const Link& l : links_) {
    if (l.fromBlock != id && l.toBlock != id) continue;
    links.push_back(l);
    if (l.toBlock != id)  // a block fed by the removed one: its input changed
      if (Block* b = block(l.toBlock)) b->markDirty();
  }
  links_.erase(std::remove_if(links_.begin(), links_.end(),
                              [&](const Link& l) { return l.fromBlock == id || l.toBlock == id; }),
               links_.end());
  std::optional<FeedbackRule> own;
  if (const FeedbackRule* r = feedback(id)) own = *r;
  rules_.erase(std::remove_if(rules_.begin(), rules_.end(), [&](auto& r) { return r.block == id; }), rules_.end());
  // Rules of other blocks stop driving the removed block's parameters; a rule left with none
  // goes, with the feedback link into its block.
  std::vector<FeedbackRule> touched;  // as they were
  for (auto& r : rules_) {
    if (std::none_of(r.params.begin(), r.params.end(), [&](const FeedbackParam& p) { return p.block == id; })) continue;
    touched.push_back(r);
    std::erase_if(r.params, [&](const FeedbackParam& p) { return p.block == id; });
  }
  std::vector<Link> feedbackLinks;
  for (const FeedbackRule& t : touched) {
    if (!feedback(t.block)->params.empty()) continue;
    rules_.erase(std::remove_if(rules_.begin(), rules_.end(), [&](auto& r) { return r.block == t.block; }), rules_.end());
    for (const Link& l : links_)
      if (l.toBlock == t.block && l.feedback) feedbackLinks.push_back(l);
    std::erase_if(links_, [&](const Link& l) { return l.toBlock == t.block && l.feedback; });
  }
  reindexLinks();
  const std::vector<ExposedParam> exposedBefore = exposed_;
  std::erase_if(exposed_, [&](const ExposedParam& e) { return e.block == id; });
  ++version_;
  // In the order an undo takes back in reverse: the block first, then what referred to it.
  for (const Link& l : feedbackLinks) notify({NetChange::Kind::LinkRemoved, l.toBlock, {}, l});
  for (const FeedbackRule& t : touched) {
    NetChange c{NetChange::Kind::FeedbackChanged, t.block, {}, {}};
    c.rule = t;
    notify(c);
  }
  for (const Link& l : links) notify({NetChange::Kind::LinkRemoved, l.toBlock, {}, l});
  if (exposed_.size() != exposedBefore.size()) {
    NetChange c{NetChange::Kind::ExposedChanged, id, {}, {}};
    c.exposed = exposedBefore;
    notify(c);
  }
  NetChange c{NetChange::Kind::BlockRemoved, id, {}, {}};
  c.x = gx;
  c.y = gy;
  c.rule = std::move(own);
  c.taken = &gone;
  notify(c);
  return gone;
}

void Net::renameBlock(int id, std::string name) {
  Block* b = block(id);
  if (!b) throw Error("no block with id " + std::to_string(id));
  if (b->name() == name) return;
  if (!isValidBlockName(name)) throw Error("block name '" + name + "' is not valid");
  if (blockByName(name)) throw Error("block name '" + name + "' is used twice");
  NetChange c{NetChange::Kind::BlockRenamed, id, {}, {}};
  c.oldName = b->name_;
  names_.erase(b->name_);
  names_[name] = id;
  b->name_ = std::move(name);
  notify(c);
}

Block* Net::block(int id) const {
  auto it = nodes_.find(id);
  return it == nodes_.end() ? nullptr : it->second.block.get();
}

Block* Net::blockByName(std::string_view name) const {
  auto it = names_.find(std::string(name));
  return it == names_.end() ? nullptr : block(it->second);
}

std::vector<int> Net::blockIds() const {
  std::vector<int> v;
  v.reserve(nodes_.size());
  for (const auto& [id, n] : nodes_) v.push_back(id);
  return v;
}

namespace {
const PortSpec& feedbackInputSpec() {
  static const PortSpec p{FeedbackInput, type::Double,
                          "The criterion of the feedback loop (the evaluator's result)", true};
  return p;
}
const PortSpec& historyOutputSpec() {
  static const PortSpec p{HistoryOutput, type::Table,
                          "The loop's history: one row per iteration, parameter values then the criterion"};
  return p;
}
}  // namespace

const PortSpec* Net::inputSpec(int id, std::string_view port) const {
  Block* b = block(id);
  if (!b) return nullptr;
  if (port == FeedbackInput && feedback(id)) return &feedbackInputSpec();
  int i = b->inputIndex(port);
  return i < 0 ? nullptr : &b->inputs()[static_cast<std::size_t>(i)];
}

const PortSpec* Net::outputSpec(int id, std::string_view port) const {
  Block* b = block(id);
  if (!b) return nullptr;
  if (port == HistoryOutput && feedback(id)) return &historyOutputSpec();
  int i = b->outputIndex(port);
  return i < 0 ? nullptr : &b->outputs()[static_cast<std::size_t>(i)];
}

std::string Net::checkLink(const Link& l) const {
  Block* from = block(l.fromBlock);
  Block* to = block(l.toBlock);
  if (!from) return "no block with id " + std::to_string(l.fromBlock);
  if (!to) return "no block with id " + std::to_string(l.toBlock);
  // A block whose ports come from its configuration (a sub-net that cannot be loaded) says why.
  auto why = [](const Block& b) {
    std::vector<std::string> problems;
    b.validate(problems);
    return problems.empty() ? std::string() : " (" + problems.front() + ")";
  };
  const PortSpec* out = outputSpec(l.fromBlock, l.fromPort);
  if (!out) return "block '" + from->name() + "' (" + from->type() + ") has no output '" + l.fromPort + "'" + why(*from);
  const PortSpec* in = inputSpec(l.toBlock, l.toPort);
  if (!in) {
    if (l.toPort == FeedbackInput)
      return "block '" + to->name() + "' has no feedback rule, so it has no 'feedback' input";
    return "block '" + to->name() + "' (" + to->type() + ") has no input '" + l.toPort + "'" + why(*to);
  }
  bool isFeedbackPort = l.toPort == FeedbackInput && feedback(l.toBlock);
  if (l.feedback != isFeedbackPort)
    return l.feedback ? "a feedback link must end at the 'feedback' input of a block with a feedback rule"
                      : "a link into the 'feedback' input of '" + to->name() + "' must be marked as feedback";
  if (!TypeRegistry::instance().accepts(in->type, out->type))
    return "'" + from->name() + "." + l.fromPort + "' is " + out->type + ", but '" + to->name() + "." + l.toPort +
           "' accepts " + in->type;
  if (l.fromBlock == l.toBlock && !l.feedback) return "block '" + from->name() + "' cannot feed itself";
  return {};
}

const Link* Net::linkInto(int toBlock, std::string_view toPort) const {
  auto it = into_.find({toBlock, std::string(toPort)});
  return it == into_.end() ? nullptr : &links_[it->second];
}

void Net::reindexLinks() {
  into_.clear();
  for (std::size_t i = 0; i < links_.size(); ++i) into_[{links_[i].toBlock, links_[i].toPort}] = i;
}

std::string Net::connect(const Link& link) {
  if (std::string why = checkLink(link); !why.empty()) return why;
  if (const Link* old = linkInto(link.toBlock, link.toPort)) {
    Block* src = block(old->fromBlock);
    return "input '" + block(link.toBlock)->name() + "." + link.toPort + "' is already linked from '" +
           (src ? src->name() : "?") + "." + old->fromPort + "'";
  }
  links_.push_back(link);
  into_[{link.toBlock, link.toPort}] = links_.size() - 1;
  block(link.toBlock)->markDirty();  // its input changed: its outputs are not those of the net now
  ++version_;
  notify({NetChange::Kind::LinkAdded, link.toBlock, {}, link});
  return {};
}

std::string Net::replaceLink(const Link& link) {
  if (std::string why = checkLink(link); !why.empty()) return why;
  disconnect(link.toBlock, link.toPort);
  links_.push_back(link);
  into_[{link.toBlock, link.toPort}] = links_.size() - 1;
  block(link.toBlock)->markDirty();
  ++version_;
  notify({NetChange::Kind::LinkAdded, link.toBlock, {}, link});
  return {};
}

bool Net::disconnect(int toBlock, std::string_view toPort) {
  auto it = std::find_if(links_.begin(), links_.end(),
                         [&](const Link& l) { return l.toBlock == toBlock && l.toPort == toPort; });
  if (it == links_.end()) return false;
  const Link gone = *it;
  links_.erase(it);
  reindexLinks();
  if (Block* b = block(toBlock)) b->markDirty();
  ++version_;
  notify({NetChange::Kind::LinkRemoved, toBlock, {}, gone});
  return true;
}

std::string Net::setFeedback(const FeedbackRule& rule) {
  Block* b = block(rule.block);
  if (!b) return "feedback rule for unknown block id " + std::to_string(rule.block);
  if (rule.params.empty()) return "feedback rule on '" + b->name() + "' names no parameter";
  for (const auto& p : rule.params) {
    Block* owner = block(p.block ? p.block : rule.block);
    if (!owner)
      return "feedback rule on '" + b->name() + "': parameter '" + p.name + "' belongs to unknown block id " +
             std::to_string(p.block);
    const std::string pname = owner == b ? p.name : owner->name() + "." + p.name;
    const ParamSpec* spec = owner->findParam(p.name);
    if (!spec) return "feedback rule on '" + b->name() + "': " + owner->type() + " '" + owner->name() +
                      "' has no parameter '" + p.name + "'";
    if (!spec->isNumeric() && spec->kind != ParamKind::Bool)
      return "feedback rule on '" + b->name() + "': parameter '" + pname + "' is " + toString(spec->kind) +
             ", feedback needs a numeric parameter";
  }
  if (rule.maxIterations <= 0)
    return "feedback rule on '" + b->name() + "' has no iteration bound: set max-iterations to at least 1";
  if (!FeedbackStrategyRegistry::global().find(rule.strategy))
    return "feedback rule on '" + b->name() + "': " + FeedbackStrategyRegistry::global().unknown(rule.strategy);
  // A new rule for the block replaces its old one; the feedback link into the block stays.
  NetChange change{NetChange::Kind::FeedbackChanged, rule.block, {}, {}};
  if (const FeedbackRule* old = feedback(rule.block)) change.rule = *old;
  rules_.erase(std::remove_if(rules_.begin(), rules_.end(), [&](auto& r) { return r.block == rule.block; }),
               rules_.end());
  rules_.push_back(rule);
  std::sort(rules_.begin(), rules_.end(), [](auto& a, auto& c) { return a.block < c.block; });
  ++version_;
  notify(change);
  return {};
}

void Net::removeFeedback(int id, bool keepLink) {
  const FeedbackRule* old = feedback(id);
  if (!old) return;
  NetChange change{NetChange::Kind::FeedbackChanged, id, {}, {}};
  change.rule = *old;
  rules_.erase(std::remove_if(rules_.begin(), rules_.end(), [&](auto& r) { return r.block == id; }), rules_.end());
  std::vector<Link> gone;
  if (!keepLink) {
    for (const Link& l : links_)
      if (l.toBlock == id && l.feedback) gone.push_back(l);
    std::erase_if(links_, [&](const Link& l) { return l.toBlock == id && l.feedback; });
    reindexLinks();
  }
  ++version_;
  for (const Link& l : gone) notify({NetChange::Kind::LinkRemoved, id, {}, l});
  notify(change);
}

const FeedbackRule* Net::feedback(int id) const {
  for (const auto& r : rules_)
    if (r.block == id) return &r;
  return nullptr;
}

std::string Net::exposeParam(const ExposedParam& e) {
  Block* b = block(e.block);
  if (!b) return "exposed parameter of unknown block id " + std::to_string(e.block);
  if (!b->findParam(e.param)) return "cannot expose '" + b->name() + "." + e.param + "': no such parameter";
  if (!isValidBlockName(e.as)) return "exposed name '" + e.as + "' is not valid";
  for (const auto& x : exposed_)
    if (x.as == e.as) return "exposed name '" + e.as + "' is used twice";
  NetChange change{NetChange::Kind::ExposedChanged, e.block, e.param, {}};
  change.exposed = exposed_;
  exposed_.push_back(e);
  ++version_;
  notify(change);
  return {};
}

int Net::adoptOutputs(const Net& other) {
  int n = 0;
  for (auto& [id, node] : nodes_) {
    Block* b = node.block.get();
    const Block* o = other.block(id);
    if (!o || o->type() != b->type() || o->outputValues().size() != b->outputValues().size()) continue;
    Value* out = BlockAccess::outputs(*b);
    bool any = false;
    for (std::size_t i = 0; i < o->outputValues().size(); ++i) {
      out[i] = o->outputValues()[i];
      any = any || !out[i].empty();
    }
    b->markDirty();
    n += any;
  }
  return n;
}

bool Net::showResult(int blockId, std::string_view port, Value v) {
  Block* b = block(blockId);
  const int k = b ? b->outputIndex(port) : -1;
  if (k < 0) return false;
  BlockAccess::outputs(*b)[k] = std::move(v);
  return true;
}

bool Net::markCurrent(int blockId) {
  Block* b = block(blockId);
  if (!b) return false;
  BlockAccess::clean(*b);
  return true;
}

void Net::assign(Net&& other) {
  if (&other == this) return;
  // The links into each block, before and after: a block stays clean only with the same ones.
  auto byTarget = [](const std::vector<Link>& links) {
    std::map<int, std::vector<Link>> into;
    for (const Link& l : links) into[l.toBlock].push_back(l);
    for (auto& [id, v] : into)
      std::sort(v.begin(), v.end(), [](const Link& x, const Link& y) { return x.toPort < y.toPort; });
    return into;
  };
  const auto intoOld = byTarget(links_), intoNew = byTarget(other.links_);
  auto samePorts = [](const std::vector<PortSpec>& x, const std::vector<PortSpec>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].name != y[i].name || x[i].type != y[i].type) return false;
    return true;
  };
  for (auto& [id, node] : other.nodes_) {
    auto it = nodes_.find(id);
    if (it == nodes_.end()) continue;
    const Block& old = *it->second.block;
    Block& b = *node.block;
    // Another kind of block, or another shape: new to whoever copies this net (an executor's
    // mirror compares shape versions, which no two shapes share).
    if (old.type() != b.type() || old.values_.size() != b.values_.size() || !samePorts(old.inputs(), b.inputs()) ||
        !samePorts(old.outputs(), b.outputs()))
      continue;
    bool same = true;
    for (std::size_t i = 0; i < b.values_.size() && same; ++i)
      same = old.values_[i] == b.values_[i] && old.params()[i].name == b.params()[i].name;
    // A sub-net block may run another net than the old one (its file was saved since): new too.
    if (const Net* oldInner = subNetInner(old)) {
      const Net* newInner = subNetInner(b);
      if (!newInner || saveNetToString(*oldInner) != saveNetToString(*newInner)) continue;
    }
    // The same block but for its parameter values: the copies take those.
    b.shapeVersion_ = old.shapeVersion_;
    if (!same) continue;
    b.outputs_ = old.outputs_;
    // Clean only when its inputs are linked as they were: a link the step changed leaves the
    // results, but out of date.
    const auto o = intoOld.find(id), n = intoNew.find(id);
    const bool sameInputs = o == intoOld.end() ? n == intoNew.end() : n != intoNew.end() && o->second == n->second;
    if (!old.isDirty() && sameInputs) b.dirty_.store(false, std::memory_order_release);
  }
  nodes_ = std::move(other.nodes_);
  for (auto& [id, node] : nodes_) node.block->net_ = this;
  names_ = std::move(other.names_);
  nextSuffix_ = std::move(other.nextSuffix_);
  links_ = std::move(other.links_);
  into_ = std::move(other.into_);
  rules_ = std::move(other.rules_);
  exposed_ = std::move(other.exposed_);
  description_ = std::move(other.description_);
  designerState_ = std::move(other.designerState_);
  fileName_ = std::move(other.fileName_);
  version_ = std::max(version_, other.version_) + 1;
  other.nodes_.clear();
  other.names_.clear();
  other.nextSuffix_.clear();
  other.links_.clear();
  other.into_.clear();
  other.rules_.clear();
  other.exposed_.clear();
  ++other.version_;
  notify({NetChange::Kind::Replaced, 0, {}, {}});
}

bool Net::unexposeParam(int block, std::string_view param) {
  auto it = std::find_if(exposed_.begin(), exposed_.end(), [&](const ExposedParam& e) { return e.block == block && e.param == param; });
  if (it == exposed_.end()) return false;
  NetChange change{NetChange::Kind::ExposedChanged, block, std::string(param), {}};
  change.exposed = exposed_;
  exposed_.erase(it);
  ++version_;
  notify(change);
  return true;
}

void Net::setParamText(std::string_view blockDotParam, std::string_view text) {
  auto dot = blockDotParam.find('.');
  if (dot == std::string_view::npos)
    throw ParamError("'" + std::string(blockDotParam) + "' must be BLOCK.PARAM");
  std::string_view name = blockDotParam.substr(0, dot);
  Block* b = blockByName(name);
  if (!b) throw ParamError("no block named '" + std::string(name) + "' in the net");
  b->setParamText(blockDotParam.substr(dot + 1), text);
}

void Net::setPosition(int id, double x, double y) {
  auto it = nodes_.find(id);
  if (it == nodes_.end() || (it->second.x == x && it->second.y == y)) return;
  NetChange change{NetChange::Kind::BlockMoved, id, {}, {}};
  change.x = it->second.x;
  change.y = it->second.y;
  it->second.x = x;
  it->second.y = y;
  notify(change);
}

int Net::observe(std::function<void(const NetChange&)> f) {
  observers_.emplace_back(nextObserver_, std::move(f));
  return nextObserver_++;
}

void Net::unobserve(int handle) {
  std::erase_if(observers_, [&](const auto& o) { return o.first == handle; });
}

void Net::notify(const NetChange& c) const {
  for (const auto& o : observers_) o.second(c);
}

std::pair<double, double> Net::position(int id) const {
  auto it = nodes_.find(id);
  return it == nodes_.end() ? std::pair{0.0, 0.0} : std::pair{it->second.x, it->second.y};
}

void Net::markAllDirty() {
  for (auto& [id, n] : nodes_) n.block->markDirty();
}

void Net::resetAll() {
  for (auto& [id, n] : nodes_) {
    n.block->reset();
    n.block->markDirty();
  }
}

std::vector<int> Net::downstream(int id) const {
  std::map<int, std::vector<int>> succ;
  std::map<int, int> indeg;
  for (const auto& [bid, n] : nodes_) indeg[bid] = 0;
  for (const auto& l : links_)
    if (!l.feedback) {
      succ[l.fromBlock].push_back(l.toBlock);
      ++indeg[l.toBlock];
    }
  std::set<int> reach{id};
  std::vector<int> stack{id};
  while (!stack.empty()) {
    int n = stack.back();
    stack.pop_back();
    for (int s : succ[n])
      if (reach.insert(s).second) stack.push_back(s);
  }
  // Kahn order restricted to the reachable set
  std::vector<int> order, ready;
  for (auto& [bid, d] : indeg)
    if (d == 0) ready.push_back(bid);
  while (!ready.empty()) {
    int n = ready.back();
    ready.pop_back();
    if (reach.count(n)) order.push_back(n);
    for (int s : succ[n])
      if (--indeg[s] == 0) ready.push_back(s);
  }
  auto it = std::find(order.begin(), order.end(), id);
  if (it != order.end()) std::rotate(order.begin(), it, it + 1);
  return order;
}

std::vector<Problem> Net::validate() const {
  std::vector<Problem> out;
  auto who = [&](int id) {
    Block* b = block(id);
    return b ? "block '" + b->name() + "'" : "block " + std::to_string(id);
  };
  for (const auto& [id, n] : nodes_) {
    const Block& b = *n.block;
    if (isPlaceholder(b)) {
      out.push_back({id, who(id) + ": unknown block type '" + b.type() + "' (no loaded plug-in provides it)"});
      continue;
    }
    std::vector<std::string> own;
    if (!b.portsProblem().empty()) own.push_back(b.portsProblem());
    b.validate(own);
    for (auto& t : own) out.push_back({id, who(id) + ": " + t});
    for (const auto& in : b.inputs())
      if (!in.optional && !linkInto(id, in.name))
        out.push_back({id, who(id) + ": required input '" + in.name + "' (" + in.type + ") is not linked"});
  }
  for (const auto& l : links_)
    if (std::string why = checkLink(l); !why.empty()) out.push_back({l.toBlock, "link into " + who(l.toBlock) + ": " + why});

  // Cycles along normal links: what Kahn's algorithm cannot order lies on or behind a cycle.
  std::map<int, std::vector<int>> succ;
  std::map<int, int> indeg;
  for (const auto& [id, n] : nodes_) indeg[id] = 0;
  for (const auto& l : links_)
    if (!l.feedback && nodes_.count(l.fromBlock) && nodes_.count(l.toBlock)) {
      succ[l.fromBlock].push_back(l.toBlock);
      ++indeg[l.toBlock];
    }
  {
    auto deg = indeg;
    std::vector<int> ready;
    for (auto& [id, d] : deg)
      if (d == 0) ready.push_back(id);
    std::set<int> done;
    while (!ready.empty()) {
      int n = ready.back();
      ready.pop_back();
      done.insert(n);
      for (int s : succ[n])
        if (--deg[s] == 0) ready.push_back(s);
    }
    std::set<int> reported;
    for (const auto& [id, n] : nodes_) {
      if (done.count(id) || reported.count(id)) continue;
      // Walk forward inside the unordered set until a block repeats: that is a cycle.
      std::vector<int> path{id};
      std::map<int, std::size_t> at{{id, 0}};
      int cur = id;
      while (true) {
        int next = -1;
        for (int s : succ[cur])
          if (!done.count(s)) { next = s; break; }
        if (next < 0) break;
        if (at.count(next)) {
          std::string text = "cycle without a feedback link: ";
          for (std::size_t k = at[next]; k < path.size(); ++k) {
            text += block(path[k])->name() + " -> ";
            reported.insert(path[k]);
          }
          text += block(next)->name() + " (close it with a feedback rule and link, or remove a link)";
          out.push_back({next, text});
          break;
        }
        at[next] = path.size();
        path.push_back(next);
        cur = next;
      }
      reported.insert(id);
    }
  }

  // Feedback rules
  for (const auto& r : rules_) {
    Block* b = block(r.block);
    if (!b) {
      out.push_back({-1, "feedback rule for unknown block id " + std::to_string(r.block)});
      continue;
    }
    std::string pre = "feedback rule on '" + b->name() + "'";
    if (r.maxIterations <= 0) out.push_back({r.block, pre + ": no iteration bound (max-iterations must be at least 1)"});
    if (r.timeLimit < 0) out.push_back({r.block, pre + ": negative time limit"});
    std::set<std::pair<int, std::string>> driven;
    for (const auto& p : r.params) {
      Block* owner = block(p.block ? p.block : r.block);
      if (!owner) {
        out.push_back({r.block, pre + ": parameter '" + p.name + "' belongs to unknown block id " + std::to_string(p.block)});
        continue;
      }
      const std::string pname = owner == b ? p.name : owner->name() + "." + p.name;
      if (!driven.insert({owner->id(), p.name}).second)
        out.push_back({r.block, pre + ": parameter '" + pname + "' is driven twice"});
      const ParamSpec* spec = owner->findParam(p.name);
      if (!spec) {
        out.push_back({r.block, pre + ": " + owner->type() + " '" + owner->name() + "' has no parameter '" + p.name + "'"});
        continue;
      }
      if (!spec->isNumeric() && spec->kind != ParamKind::Bool) {
        out.push_back({r.block, pre + ": parameter '" + pname + "' is " + toString(spec->kind) + ", not numeric"});
        continue;
      }
      std::string pp = pre + ", parameter '" + pname + "'";
      if (!(p.step > 0)) out.push_back({r.block, pp + ": step must be positive"});
      if (p.from > p.to) out.push_back({r.block, pp + ": from " + formatParam(p.from) + " is above to " + formatParam(p.to)});
      if (p.from < spec->min || p.to > spec->max)
        out.push_back({r.block, pp + ": range [" + formatParam(p.from) + ", " + formatParam(p.to) +
                                    "] leaves the parameter's range " + spec->rangeText()});
      if (p.initial && (*p.initial < spec->min || *p.initial > spec->max))
        out.push_back({r.block, pp + ": initial value " + formatParam(*p.initial) + " is outside " + spec->rangeText()});
      if (p.initial && (*p.initial < p.from || *p.initial > p.to))
        out.push_back({r.block, pp + ": initial value " + formatParam(*p.initial) + " is outside the rule's range [" +
                                    formatParam(p.from) + ", " + formatParam(p.to) + "]"});
    }
    if (r.objective == Objective::Goal && r.goalMin > r.goalMax)
      out.push_back({r.block, pre + ": goal minimum " + formatParam(r.goalMin) + " is above goal maximum " +
                                  formatParam(r.goalMax)});
    if (r.objective == Objective::Goal && (!std::isfinite(r.goalMin) || !std::isfinite(r.goalMax)))
      out.push_back({r.block, pre + ": the goal range must be finite"});
    if (auto strategy = FeedbackStrategyRegistry::global().find(r.strategy)) {
      if (std::string why = strategy->check(r); !why.empty()) out.push_back({r.block, pre + ": " + why});
    } else {
      out.push_back({r.block, pre + ": " + FeedbackStrategyRegistry::global().unknown(r.strategy)});
    }
    const Link* fl = linkInto(r.block, FeedbackInput);
    if (r.objective != Objective::None && !fl)
      out.push_back({r.block, pre + ": objective " + toString(r.objective) + " needs a feedback link into its 'feedback' input"});
    if (fl) {
      std::set<int> owners{r.block};
      for (const auto& p : r.params)
        if (p.block && block(p.block)) owners.insert(p.block);
      const std::string src = block(fl->fromBlock) ? block(fl->fromBlock)->name() : std::string("?");
      for (int o : owners) {
        auto down = downstream(o);
        if (std::find(down.begin(), down.end(), fl->fromBlock) == down.end())
          out.push_back({r.block, pre + ": the feedback link comes from '" + src + "', which is not downstream of '" +
                                      block(o)->name() + "', so " +
                                      (o == r.block ? std::string("it closes no loop")
                                                    : "the parameters of '" + block(o)->name() + "' cannot change it")});
      }
    }
  }
  for (const auto& e : exposed_) {
    Block* b = block(e.block);
    if (!b) out.push_back({-1, "exposed parameter '" + e.as + "' refers to unknown block id " + std::to_string(e.block)});
    else if (!b->findParam(e.param))
      out.push_back({e.block, "exposed parameter '" + e.as + "': " + who(e.block) + " has no parameter '" + e.param + "'"});
  }
  return out;
}

}  // namespace inet
