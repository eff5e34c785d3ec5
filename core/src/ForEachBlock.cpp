// Net/ForEach: a sub-net mapped over lists, the elements in parallel.
//
// Each element runs in a copy of the sub-net of its own (an Instance: the net and its
// executor), so that elements in flight never share a block. Copies are made as the threads
// ask for them and kept for the next pass; there are at most as many as elements run at once.
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <sstream>

#include "CoreBlocks.h"
#include "TsanOrder.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Lists.h"
#include "logicnet/NetFile.h"

namespace inet {

struct ForEachBlock::Instance {
  std::unique_ptr<Net> net;
  std::unique_ptr<Executor> exec;
  std::vector<NetInputBlock*> ins;
  std::vector<NetOutputBlock*> outs;
  std::vector<std::pair<Block*, std::string>> targets;
};

namespace {

constexpr const char* kIndices = "indices";
constexpr const char* kFailed = "failed";

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) names.push_back(item.substr(b, e - b + 1));
  }
  return names;
}

}  // namespace

BlockInfo ForEachBlock::describe() {
  return BlockInfo(ForEachType,
                   "Runs a sub-net once for every element of a list, the elements in parallel on the run's "
                   "threads, and gathers each of the sub-net's outputs into a list in input order. The sub-net's "
                   "Net/Input blocks named in 'map' take one element each (their ports here take lists: a "
                   "Net/Input of type image becomes an input of type image[]); its other inputs get the same value "
                   "for every element. A failing element is reported with its index; the others complete. The "
                   "sub-net's exposed parameters become this block's parameters.")
      .param(ParamSpec::path("net", "", "ImageNets nets (*.inet)")
                 .withDoc("The .inet file to run for each element, relative to the folder of the net that contains "
                          "this block"))
      .param(ParamSpec::text("map", "")
                 .withDoc("The sub-net inputs to map over, by name, separated by commas; empty: the first input. "
                          "All mapped lists must have the same length"))
      .param(ParamSpec::boolean("parallel", true)
                 .withDoc("Run elements at the same time, on the threads of the run; off: one after another"))
      .param(ParamSpec::choice("on-failure", {"fail", "skip"})
                 .withDoc("What a failing element does to the block")
                 .withChoiceDocs({"the block fails once every element has run, naming the elements that failed",
                                  "the block succeeds; the failed elements are left out of the output lists "
                                  "('indices' says which elements the lists hold) and logged as warnings"}));
}

ForEachBlock::ForEachBlock() : RunsSubNet(describe().params), ownParams_(params_.size()) {}
ForEachBlock::~ForEachBlock() = default;

Net* ForEachBlock::inner() const { return instances_.empty() ? nullptr : instances_.front()->net.get(); }

std::unique_ptr<ForEachBlock::Instance> ForEachBlock::makeInstance() const {
  auto in = std::make_unique<Instance>();
  in->net = loadNet(file_, *registryOf(*this));
  SubNetInterface io(*in->net);
  in->ins = std::move(io.ins);
  in->outs = std::move(io.outs);
  in->targets = std::move(io.targets);
  // The exposed parameters as this block has them now (the first copy: the sub-net's own).
  for (std::size_t i = 0; i < in->targets.size() && ownParams_ + i < params_.size(); ++i)
    if (in->targets[i].first) in->targets[i].first->setParam(in->targets[i].second, paramValue(params_[ownParams_ + i].name));
  RunOptions o;
  o.threads = -1;
  o.subnet = true;
  in->exec = std::make_unique<Executor>(*in->net, o);
  return in;
}

void ForEachBlock::load() {
  {
    std::lock_guard lock(poolMutex_);
    instances_.clear();
    free_.clear();
  }
  loadError_.clear();
  ins_.clear();
  outs_.clear();
  params_.resize(ownParams_);
  mapped_.clear();
  badMap_.clear();
  file_.clear();
  const std::string file = param<std::string>("net");
  std::unique_ptr<Instance> first;
  if (!file.empty()) {
    file_ = resolvePath(baseDir(), file);
    try {
      first = makeInstance();
    } catch (const std::exception& e) {
      loadError_ = e.what();
    }
  }
  if (first) {
    SubNetInterface io(*first->net);
    std::vector<std::string> map = splitNames(param<std::string>("map"));
    if (map.empty() && !io.ins.empty()) map.push_back(io.ins.front()->portName());
    for (const std::string& name : map)
      if (std::none_of(io.ins.begin(), io.ins.end(), [&](NetInputBlock* b) { return b->portName() == name; }))
        badMap_.push_back(name);
    for (NetInputBlock* in : io.ins) {
      const bool mapped = std::find(map.begin(), map.end(), in->portName()) != map.end();
      mapped_.push_back(mapped);
      ins_.push_back({in->portName(), mapped ? listTypeOf(in->portType()) : in->portType(),
                      mapped ? "The list to map: element k goes to the sub-net's input '" + in->portName() + "' in run k"
                             : "Given to the sub-net's input '" + in->portName() + "' in every run",
                      false});
    }
    for (NetOutputBlock* out : io.outs)
      outs_.push_back({out->portName(), listTypeOf(out->param<std::string>("type")),
                       "The sub-net's output '" + out->portName() + "' of every element, in input order"});
    outs_.push_back({kIndices, listTypeOf(type::Int),
                     "For each entry of the output lists, the index of its element in the input lists (0, 1, 2 ... "
                     "unless elements failed and 'on-failure' is skip)"});
    outs_.push_back({kFailed, listTypeOf(type::Int), "The indexes of the elements that failed, in order"});
    params_.insert(params_.end(), io.params.begin(), io.params.end());
    std::lock_guard lock(poolMutex_);
    instances_.push_back(std::move(first));
    free_.push_back(instances_.back().get());
  }
  refreshInstance();  // keeps 'net', 'map' and the exposed values that still exist, by name
}

void ForEachBlock::paramChanged(std::string_view name) {
  if (name == "net" || name == "map") {
    load();
    return;
  }
  for (std::size_t i = ownParams_; i < params_.size(); ++i) {
    if (params_[i].name != name) continue;
    std::lock_guard lock(poolMutex_);
    for (const auto& in : instances_) {
      const auto& t = in->targets[i - ownParams_];
      if (t.first) t.first->setParam(t.second, paramValue(name));
    }
  }
}

void ForEachBlock::validate(std::vector<std::string>& problems) const {
  validateSubNet(param<std::string>("net"), inner(), loadError_, ins_, outs_, problems);
  if (!inner()) return;
  for (const std::string& name : badMap_) {
    std::string names;
    for (std::size_t i = 0; i < ins_.size(); ++i) names += (i ? ", " : "") + ins_[i].name;
    problems.push_back("parameter 'map' names '" + name + "', which is no input of sub-net '" + param<std::string>("net") +
                       "' (its inputs: " + (names.empty() ? "none" : names) + ")");
  }
  if (std::find(mapped_.begin(), mapped_.end(), true) == mapped_.end())
    problems.push_back("sub-net '" + param<std::string>("net") + "' has no Net/Input to map over");
  for (std::size_t i = 0; i + 2 < outs_.size(); ++i)
    if (outs_[i].name == kIndices || outs_[i].name == kFailed)
      problems.push_back("the sub-net's output '" + outs_[i].name + "' has the name of one of this block's own outputs");
}

void ForEachBlock::reset() {
  std::lock_guard lock(poolMutex_);
  for (const auto& in : instances_) in->net->resetAll();
}

ForEachBlock::Instance* ForEachBlock::acquire() {
  {
    std::lock_guard lock(poolMutex_);
    if (!free_.empty()) {
      Instance* in = free_.back();
      free_.pop_back();
      return in;
    }
  }
  auto made = makeInstance();  // every copy is in use: one more (loads the file again)
  std::lock_guard lock(poolMutex_);
  instances_.push_back(std::move(made));
  return instances_.back().get();
}

void ForEachBlock::release(Instance* instance) {
  std::lock_guard lock(poolMutex_);
  free_.push_back(instance);
}

void ForEachBlock::process(ProcessContext& ctx) {
  if (!inner()) throw Error(loadError_.empty() ? "no sub-net loaded" : loadError_);
  // The lists, all of one length.
  std::vector<std::vector<Value>> lists(ins_.size());
  std::size_t n = 0;
  int first = -1;
  for (std::size_t k = 0; k < ins_.size(); ++k) {
    if (!mapped_[k]) continue;
    const int port = static_cast<int>(k);
    try {
      lists[k] = elementsOf(ctx.value(port));
    } catch (const Error& e) {
      throw Error("input '" + ins_[k].name + "': " + e.what());
    }
    if (first < 0) {
      first = port;
      n = lists[k].size();
    } else if (lists[k].size() != n) {
      throw Error("input '" + ins_[k].name + "' has " + std::to_string(lists[k].size()) + " elements but input '" +
                  ins_[static_cast<std::size_t>(first)].name + "' has " + std::to_string(n) +
                  ": the lists mapped together must be as long as each other");
    }
  }
  std::vector<std::vector<Value>> results(n);
  std::vector<std::string> errors(n);
  const std::string net = param<std::string>("net");
  auto runOne = [&](std::size_t e) {
    if (ctx.cancelled()) return;
    Instance* in = nullptr;
    try {
      in = acquire();
      for (std::size_t k = 0; k < in->ins.size(); ++k) {
        const int port = static_cast<int>(k);
        in->ins[k]->inject(mapped_[k] ? lists[k][e] : (ctx.has(port) ? ctx.value(port) : Value()));
      }
      in->exec->setCancelFlag(ctx.cancelFlag());
      in->exec->setLog(ctx.eventLog());
      const RunResult r = in->exec->run();
      if (r.status == RunStatus::Invalid) {
        errors[e] = "sub-net '" + net + "' is not valid:";
        for (const auto& p : r.problems) errors[e] += " " + p.text + ";";
      } else if (r.status == RunStatus::Failed) {
        for (std::size_t i = 0; i < r.failures.size(); ++i) errors[e] += (i ? "; " : "") + r.failures[i].text;
      } else if (r.status == RunStatus::Done) {
        for (NetOutputBlock* out : in->outs) results[e].push_back(out->outputValues()[0]);
      }
    } catch (const std::exception& x) {
      errors[e] = x.what();
    }
    if (in) release(in);
  };
  if (param<bool>("parallel") && n > 1) {
    tsan::handOver();  // (oneTBB's hand-over of the ranges to its workers, stated for TSan)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      tsan::takeOver();
      for (std::size_t e = r.begin(); e != r.end(); ++e) runOne(e);
      tsan::handOver();
    });
    tsan::takeOver();
  } else
    for (std::size_t e = 0; e < n; ++e) runOne(e);
  if (ctx.cancelled()) return;

  std::vector<Value> indices, failed;
  std::string failures;
  int shown = 0;
  for (std::size_t e = 0; e < n; ++e) {
    const auto index = static_cast<std::int64_t>(e);
    if (errors[e].empty() && results[e].size() == outs_.size() - 2) {
      indices.push_back(Value::make<std::int64_t>(type::Int, index));
      continue;
    }
    if (errors[e].empty()) errors[e] = "gave no outputs";
    failed.push_back(Value::make<std::int64_t>(type::Int, index));
    ctx.log(LogLevel::Warning, "element " + std::to_string(e) + " failed: " + errors[e]);
    if (shown++ < 5) failures += (failures.empty() ? "" : "; ") + ("element " + std::to_string(e) + ": " + errors[e]);
  }
  if (!failed.empty() && param<int>("on-failure") == 0)
    throw Error(std::to_string(failed.size()) + " of " + std::to_string(n) + " elements of sub-net '" + net +
                "' failed (" + failures + (failed.size() > 5 ? "; ..." : "") + ")");
  for (std::size_t o = 0; o + 2 < outs_.size(); ++o) {
    std::vector<Value> items;
    for (const Value& i : indices) items.push_back(results[static_cast<std::size_t>(i.get<std::int64_t>())][o]);
    ctx.setOutput(static_cast<int>(o), makeList(elementTypeOf(outs_[o].type), std::move(items)));
  }
  ctx.setOutput(static_cast<int>(outs_.size() - 2), makeList(type::Int, std::move(indices)));
  ctx.setOutput(static_cast<int>(outs_.size() - 1), makeList(type::Int, std::move(failed)));
}

}  // namespace inet
