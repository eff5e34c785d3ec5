#include "CoreBlocks.h"

#include <algorithm>

#include "RunState.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/NetFile.h"

namespace inet {

namespace {
// The ports of Net/Input and Net/Output (their types follow the 'type' parameter).
constexpr In kIn{0, "in"};
constexpr Out kOut{0, "out"};
}  // namespace

void registerCoreBlocks(BlockRegistry& r) {
  r.add<SubNetBlock>();
  r.add<ForEachBlock>();
  r.add<NetInputBlock>();
  r.add<NetOutputBlock>();
}

// ---- Net/Input ----------------------------------------------------------------------------

BlockInfo NetInputBlock::describe() {
  return BlockInfo(NetInputType,
                   "An input of the net. When the net runs as a sub-net, this block becomes an input "
                   "port of the sub-net block and outputs what flows into that port; everything before "
                   "it is then ignored. When the net runs on its own it passes on its own 'in' input, "
                   "so a net can be tested stand-alone with a loader in front of it.")
      .in(kIn, type::Any, "Stand-alone only: the value to use when nothing is fed in", true)
      .out(kOut, type::Any, "The value fed in")
      .param(ParamSpec::text("name", "input").withDoc("Port name on the sub-net block"))
      .param(ParamSpec::text("type", type::Any).withDoc("Data type id of the port (image, double, ...)"));
}

void NetInputBlock::paramChanged(std::string_view name) {
  if (name == "type") {
    outs_[kOut].type = portType();
    refreshInstance();
  }
}

void NetInputBlock::validate(std::vector<std::string>& problems) const {
  if (!TypeRegistry::instance().contains(portType())) problems.push_back("unknown data type '" + portType() + "'");
  if (!isValidBlockName(portName())) problems.push_back("port name '" + portName() + "' is not valid");
}

void NetInputBlock::inject(Value v) {
  if (v.identity() != injected_.identity() || !(v.stamp() == injected_.stamp())) markDirty();
  injected_ = std::move(v);
}

void NetInputBlock::process(ProcessContext& ctx) {
  if (!injected_.empty()) {
    ctx.setOutput(kOut, injected_);
  } else if (ctx.has(kIn)) {
    ctx.setOutput(kOut, ctx.value(kIn));
  } else {
    throw Error("net input '" + portName() + "' has no value: link the sub-net block's input '" + portName() +
                "', or when running the net on its own, this block's 'in'");
  }
}

// ---- Net/Output ---------------------------------------------------------------------------

BlockInfo NetOutputBlock::describe() {
  return BlockInfo(NetOutputType,
                   "An output of the net. When the net runs as a sub-net, this block becomes an output "
                   "port of the sub-net block; everything after it is then ignored.")
      .in(kIn, type::Any, "The result to hand out")
      .out(kOut, type::Any, "The same value, for blocks after the output (ignored in a sub-net)")
      .param(ParamSpec::text("name", "output").withDoc("Port name on the sub-net block"))
      .param(ParamSpec::text("type", type::Any).withDoc("Data type id of the port (image, double, ...)"));
}

void NetOutputBlock::paramChanged(std::string_view name) {
  if (name == "type") {
    ins_[kIn].type = param<std::string>("type");
    outs_[kOut].type = ins_[kIn].type;
    refreshInstance();
  }
}

void NetOutputBlock::validate(std::vector<std::string>& problems) const {
  if (!TypeRegistry::instance().contains(param<std::string>("type")))
    problems.push_back("unknown data type '" + param<std::string>("type") + "'");
  if (!isValidBlockName(portName())) problems.push_back("port name '" + portName() + "' is not valid");
}

void NetOutputBlock::process(ProcessContext& ctx) { ctx.setOutput(kOut, ctx.value(kIn)); }

// ---- Net/SubNet ---------------------------------------------------------------------------

BlockInfo SubNetBlock::describe() {
  return BlockInfo(SubNetType,
                   "Runs another net as one block. Its Net/Input and Net/Output blocks become this "
                   "block's ports; the parameters it exposes become this block's parameters and can be "
                   "overridden here. Feedback loops inside finish before this block does, so loops "
                   "cascade; sub-nets nest to any depth.")
      .param(ParamSpec::path("net", "", "ImageNets nets (*.inet)")
                 .withDoc("The .inet file to run, relative to the folder of the net that contains this block"));
}

const Net* subNetInner(const Block& block) {
  const auto* s = dynamic_cast<const RunsSubNet*>(&block);
  return s ? s->inner() : nullptr;
}

SubNetInterface::SubNetInterface(Net& inner) {
  for (int id : inner.blockIds()) {
    Block* b = inner.block(id);
    if (auto* in = dynamic_cast<NetInputBlock*>(b))
      ins.push_back(in);
    else if (auto* out = dynamic_cast<NetOutputBlock*>(b))
      outs.push_back(out);
  }
  for (const auto& e : inner.exposedParams()) {
    Block* b = inner.block(e.block);
    const ParamSpec* spec = b ? b->findParam(e.param) : nullptr;
    if (!spec) continue;
    ParamSpec s = *spec;
    s.name = e.as;
    s.defaultValue = b->paramValue(e.param);  // the sub-net's own setting is the default
    s.doc = "Exposed from '" + b->name() + "." + e.param + "'" + (spec->doc.empty() ? "" : ": " + spec->doc);
    params.push_back(std::move(s));
    targets.emplace_back(b, e.param);
  }
}

SubNetBlock::SubNetBlock() : RunsSubNet(describe().params) {}
SubNetBlock::~SubNetBlock() = default;

void SubNetBlock::paramChanged(std::string_view name) {
  if (name == "net") {
    load();
    return;
  }
  for (std::size_t i = 1; i < params_.size(); ++i)
    if (params_[i].name == name && exposedTargets_[i - 1].first) {
      exposedTargets_[i - 1].first->setParam(exposedTargets_[i - 1].second, paramValue(name));
    }
}

void SubNetBlock::load() {
  inner_.reset();
  exec_.reset();
  loadError_.clear();
  ins_.clear();
  outs_.clear();
  params_.resize(1);
  inBlocks_.clear();
  outBlocks_.clear();
  exposedTargets_.clear();
  lastInputs_.clear();
  std::string file = param<std::string>("net");
  if (!file.empty()) {
    try {
      inner_ = loadNet(resolvePath(baseDir(), file), *registryOf(*this));
    } catch (const std::exception& e) {
      loadError_ = e.what();
    }
  }
  if (inner_) {
    SubNetInterface io(*inner_);
    for (NetInputBlock* in : io.ins) ins_.push_back({in->portName(), in->portType(), "Sub-net input '" + in->portName() + "'", false});
    for (NetOutputBlock* out : io.outs)
      outs_.push_back({out->portName(), out->param<std::string>("type"), "Sub-net output '" + out->portName() + "'"});
    inBlocks_ = std::move(io.ins);
    outBlocks_ = std::move(io.outs);
    params_.insert(params_.end(), io.params.begin(), io.params.end());
    exposedTargets_ = std::move(io.targets);
    RunOptions o;
    o.threads = -1;
    o.subnet = true;
    exec_ = std::make_unique<Executor>(*inner_, o);
  }
  refreshInstance();  // keeps 'net' (and exposed values that still exist) by name
}

void validateSubNet(const std::string& file, const Net* inner, const std::string& loadError,
                    const std::vector<PortSpec>& ins, const std::vector<PortSpec>& outs, std::vector<std::string>& problems) {
  if (file.empty()) {
    problems.push_back("parameter 'net' names no .inet file");
    return;
  }
  if (!loadError.empty()) {
    problems.push_back("cannot load its sub-net: " + loadError);
    return;
  }
  if (!inner) return;
  for (const Problem& p : inner->validate()) problems.push_back("in sub-net '" + file + "': " + p.text);
  std::vector<std::string> names;
  for (const auto& p : ins) names.push_back("in:" + p.name);
  for (const auto& p : outs) names.push_back("out:" + p.name);
  std::sort(names.begin(), names.end());
  for (std::size_t i = 1; i < names.size(); ++i)
    if (names[i] == names[i - 1]) problems.push_back("its sub-net has two ports named '" + names[i].substr(names[i].find(':') + 1) + "'");
}

void SubNetBlock::validate(std::vector<std::string>& problems) const {
  validateSubNet(param<std::string>("net"), inner_.get(), loadError_, ins_, outs_, problems);
}

void SubNetBlock::reset() {
  if (inner_) inner_->resetAll();
}

void SubNetBlock::process(ProcessContext& ctx) {
  if (!inner_ || !exec_) throw Error(loadError_.empty() ? "no sub-net loaded" : loadError_);
  for (std::size_t i = 0; i < inBlocks_.size(); ++i)
    inBlocks_[i]->inject(ctx.has(static_cast<int>(i)) ? ctx.value(static_cast<int>(i)) : Value());
  exec_->setCancelFlag(ctx.cancelFlag());
  exec_->setLog(ctx.eventLog());
  RunResult r = exec_->run();
  lastFeedback_ = r.feedback;
  if (r.status == RunStatus::Invalid) {
    std::string text = "sub-net '" + param<std::string>("net") + "' is not valid:";
    for (const auto& p : r.problems) text += " " + p.text + ";";
    throw Error(text);
  }
  if (r.status == RunStatus::Failed) {
    std::string text = "in sub-net '" + param<std::string>("net") + "': ";
    for (std::size_t i = 0; i < r.failures.size(); ++i) text += (i ? "; " : "") + r.failures[i].text;
    throw Error(text);
  }
  if (r.status == RunStatus::Cancelled || ctx.cancelled()) return;
  for (std::size_t i = 0; i < outBlocks_.size(); ++i) ctx.setOutput(static_cast<int>(i), outBlocks_[i]->outputValues()[0]);
}

}  // namespace inet
