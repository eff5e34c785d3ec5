#include "logicnet/Block.h"

#include <algorithm>
#include <filesystem>

#include "RunState.h"
#include "logicnet/Net.h"

namespace inet {

Block::~Block() = default;

namespace {
std::atomic<std::uint64_t> g_shapeEpoch{1};
}
std::uint64_t Block::shapeEpoch() { return g_shapeEpoch.load(std::memory_order_acquire); }

namespace {
template <class V>
int indexOf(const V& specs, std::string_view name) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int Block::inputIndex(std::string_view port) const { return indexOf(inputs(), port); }
int Block::outputIndex(std::string_view port) const { return indexOf(outputs(), port); }
int Block::paramIndex(std::string_view name) const { return indexOf(params(), name); }

const ParamSpec* Block::findParam(std::string_view name) const {
  int i = paramIndex(name);
  return i < 0 ? nullptr : &params()[static_cast<std::size_t>(i)];
}

const ParamValue& Block::paramValue(std::string_view name) const {
  int i = paramIndex(name);
  if (i < 0) throw ParamError(name_ + ": " + type() + " has no parameter '" + std::string(name) + "'");
  return values_[static_cast<std::size_t>(i)];
}

template <>
std::int64_t Block::param<std::int64_t>(std::string_view name) const {
  const ParamValue& v = paramValue(name);
  if (auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (auto* d = std::get_if<double>(&v)) return static_cast<std::int64_t>(*d);
  if (auto* b = std::get_if<bool>(&v)) return *b;
  // Enum: the index of the choice
  const ParamSpec* spec = findParam(name);
  for (std::size_t k = 0; k < spec->choices.size(); ++k)
    if (spec->choices[k] == std::get<std::string>(v)) return static_cast<std::int64_t>(k);
  throw ParamError(name_ + "." + std::string(name) + ": not a number");
}

template <>
int Block::param<int>(std::string_view name) const {
  return static_cast<int>(param<std::int64_t>(name));
}

template <>
double Block::param<double>(std::string_view name) const {
  const ParamValue& v = paramValue(name);
  if (auto* d = std::get_if<double>(&v)) return *d;
  return static_cast<double>(param<std::int64_t>(name));
}

template <>
bool Block::param<bool>(std::string_view name) const {
  const ParamValue& v = paramValue(name);
  if (auto* b = std::get_if<bool>(&v)) return *b;
  return param<std::int64_t>(name) != 0;
}

template <>
std::string Block::param<std::string>(std::string_view name) const {
  return formatParam(paramValue(name));
}

void Block::setParam(std::string_view name, const ParamValue& v) {
  int i = paramIndex(name);
  if (i < 0) {
    std::string known;
    for (const auto& p : params()) known += (known.empty() ? "" : ", ") + p.name;
    throw ParamError(name_ + ": " + type() + " has no parameter '" + std::string(name) + "'" +
                     (known.empty() ? std::string(" (it has none)") : " (it has " + known + ")"));
  }
  const ParamSpec& spec = params()[static_cast<std::size_t>(i)];
  ParamValue value = v;
  // An integer given to a double parameter is fine; the reverse only when it is whole.
  if (spec.kind == ParamKind::Double && std::holds_alternative<std::int64_t>(value))
    value = static_cast<double>(std::get<std::int64_t>(value));
  std::string why = spec.check(value);
  if (!why.empty()) throw ParamError(name_ + "." + spec.name + ": " + why);
  const std::string changedName = spec.name;  // (paramChanged() may change params(): a sub-net's)
  // What it replaced, for the net's observers (an undo); a feedback loop's iterations in a net
  // nobody watches pay nothing for it.
  const bool observed = net_ && net_->observed();
  ParamValue before;
  bool beforeSet = false;
  if (observed) {
    before = values_[static_cast<std::size_t>(i)];
    beforeSet = set_[static_cast<std::size_t>(i)] != 0;
  }
  setParamUnchecked(i, std::move(value));
  paramChanged(changedName);
  if (observed) notifyParam(changedName, before, beforeSet);
}

void Block::resetParam(std::string_view name) {
  const int i = paramIndex(name);
  if (i < 0) throw ParamError(name_ + ": " + type() + " has no parameter '" + std::string(name) + "'");
  const auto k = static_cast<std::size_t>(i);
  const std::string changedName = params()[k].name;
  const ParamValue before = values_[k];
  const bool beforeSet = set_[k] != 0;
  setParamUnchecked(i, params()[k].defaultValue);
  set_[static_cast<std::size_t>(paramIndex(changedName))] = 0;
  paramChanged(changedName);
  notifyParam(changedName, before, beforeSet);
}

void Block::notifyParam(std::string_view name, const ParamValue& before, bool beforeSet) {
  if (!net_ || !net_->observed()) return;
  NetChange c{NetChange::Kind::ParamChanged, id_, std::string(name), {}};
  c.before = before;
  c.beforeSet = beforeSet;
  net_->notify(c);
}

void Block::setParamUnchecked(int index, ParamValue v) {
  auto i = static_cast<std::size_t>(index);
  values_[i] = std::move(v);
  set_[i] = 1;
  markDirty();
  if (!info_->inputGroups.empty()) {
    const std::string& name = params()[i].name;
    for (const PortGroup& g : info_->inputGroups)
      if (g.countParam == name) {
        if (rebuildGroups()) refreshInstance();
        break;
      }
  }
}

namespace {
// "a, b ,c" -> {"a", "b", "c"}; an empty text names no port. Throws for a bad or repeated name.
std::vector<std::string> portNames(const std::string& param, const std::string& text) {
  std::vector<std::string> out;
  if (text.find_first_not_of(" \t") == std::string::npos) return out;
  std::size_t from = 0;
  while (from <= text.size()) {
    std::size_t to = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, to - from);
    auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    std::string name = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (!isValidBlockName(name))
      throw Error("parameter '" + param + "': '" + name + "' is not a port name (letters, digits, '_' and '-')");
    for (const auto& o : out)
      if (o == name) throw Error("parameter '" + param + "': '" + name + "' is named twice");
    out.push_back(std::move(name));
    from = to + 1;
  }
  return out;
}
}  // namespace

bool Block::rebuildGroups() {
  std::vector<PortSpec> ports = info_->inputs;
  std::vector<int> counts;
  try {
    for (const PortGroup& g : info_->inputGroups) {
      const int k = paramIndex(g.countParam);
      const ParamValue* v = k < 0 ? nullptr : &values_[static_cast<std::size_t>(k)];
      if (const auto* number = v ? std::get_if<std::int64_t>(v) : nullptr) {
        counts.push_back(static_cast<int>(std::max<std::int64_t>(*number, 0)));
        for (int i = 0; i < counts.back(); ++i) ports.push_back(g.port(i));
      } else if (const auto* text = v ? std::get_if<std::string>(v) : nullptr) {
        const std::vector<std::string> names = portNames(g.countParam, *text);
        counts.push_back(static_cast<int>(names.size()));
        for (const std::string& n : names) {
          for (const PortSpec& p : ports)
            if (p.name == n) throw Error("parameter '" + g.countParam + "': '" + n + "' is the name of another input");
          ports.push_back(g.port(n, n));
        }
      } else {
        counts.push_back(0);
      }
    }
  } catch (const Error& e) {
    portsProblem_ = e.what();  // the ports stay as they were
    return false;
  }
  portsProblem_.clear();
  bool same = ports.size() == groupedInputs_.size();
  for (std::size_t i = 0; same && i < ports.size(); ++i) same = ports[i].name == groupedInputs_[i].name;
  groupCounts_ = std::move(counts);
  groupedInputs_ = std::move(ports);
  return !same;
}

int Block::groupCount(int g) const {
  return g >= 0 && static_cast<std::size_t>(g) < groupCounts_.size() ? groupCounts_[static_cast<std::size_t>(g)] : 0;
}

int Block::groupStart(int g) const {
  if (g < 0 || static_cast<std::size_t>(g) >= groupCounts_.size()) return -1;
  int start = static_cast<int>(info_->inputs.size());
  for (int k = 0; k < g; ++k) start += groupCounts_[static_cast<std::size_t>(k)];
  return start;
}

void Block::setParamText(std::string_view name, std::string_view text) {
  const ParamSpec* spec = findParam(name);
  if (!spec) setParam(name, std::string(text));  // throws the unknown-parameter error
  std::string error;
  auto v = spec->parse(text, error);
  if (!v) throw ParamError(name_ + "." + spec->name + ": " + error + "; allowed: " + spec->rangeText());
  setParam(name, *v);
}

bool Block::isParamSet(std::string_view name) const {
  int i = paramIndex(name);
  return i >= 0 && set_[static_cast<std::size_t>(i)];
}

const Value& Block::output(std::string_view port) const {
  int i = outputIndex(port);
  if (i < 0) throw Error(name_ + ": " + type() + " has no output '" + std::string(port) + "'");
  return outputs_[static_cast<std::size_t>(i)];
}

void Block::refreshInstance() {
  NetChange c{NetChange::Kind::PortsChanged, id_, {}, {}};
  rebuildSlots(&c.dropped);
  // Unique among all blocks: a block that takes another's place in a net (Net::assign) has
  // another shape version unless it is the same block.
  shapeVersion_ = static_cast<unsigned>(g_shapeEpoch.fetch_add(1, std::memory_order_acq_rel) + 1);
  markDirty();
  if (net_) net_->notify(c);
}

void Block::rebuildSlots(std::vector<std::pair<std::string, ParamValue>>* dropped) {
  const auto& specs = params();
  std::vector<ParamValue> values;
  std::vector<char> set;
  values.reserve(specs.size());
  // Keep values of parameters that still exist (by name); the old names are gone with the
  // old specs, so the caller keeps them in values_ order until here.
  for (const auto& s : specs) {
    values.push_back(s.defaultValue);
    set.push_back(0);
  }
  for (std::size_t i = 0; i < oldNames_.size() && i < values_.size(); ++i) {
    int k = indexOf(specs, oldNames_[i]);
    if (k >= 0 && specs[static_cast<std::size_t>(k)].check(values_[i]).empty()) {
      values[static_cast<std::size_t>(k)] = values_[i];
      set[static_cast<std::size_t>(k)] = set_[i];
    } else if (dropped && i < set_.size() && set_[i]) {
      dropped->emplace_back(oldNames_[i], values_[i]);
    }
  }
  values_ = std::move(values);
  set_ = std::move(set);
  oldNames_.clear();
  for (const auto& s : specs) oldNames_.push_back(s.name);
  outputs_.assign(outputs().size(), Value());
  outputTypes_.clear();
  for (const auto& o : outputs()) outputTypes_.push_back(TypeRegistry::intern(o.type));
}

std::string resolvePath(const std::string& base, const std::string& path) {
  if (path.empty() || base.empty()) return path;
  std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(base) / p).lexically_normal().string();
}

std::string resolveOutputPath(const std::string& base, const std::string& path) {
  std::string file = resolvePath(base, path);
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  std::error_code ec;
  if (!file.empty() && !parent.empty()) std::filesystem::create_directories(parent, ec);
  return file;
}

// ---- ProcessContext ---------------------------------------------------------------------

int ProcessContext::count(InGroup g) const { return block_.groupCount(g.order); }

int ProcessContext::index(InGroup::Item port) const {
  const int start = block_.groupStart(port.group);
  if (start < 0)
    throw Error(block_.name() + ": " + block_.type() + " has no repeated inputs number " + std::to_string(port.group));
  const int n = block_.groupCount(port.group);
  if (port.k < 0 || port.k >= n) {
    const std::string& name = block_.info().inputGroups[static_cast<std::size_t>(port.group)].name;
    throw Error(block_.name() + ": " + block_.type() + " has no input '" + name + std::to_string(port.k) + "' (it has " +
                (n == 0 ? std::string("none of them") : name + "0 .. " + name + std::to_string(n - 1)) + ")");
  }
  return start + port.k;
}

bool ProcessContext::has(InGroup::Item port) const {
  if (port.k < 0 || port.k >= block_.groupCount(port.group)) return false;
  return has(index(port));
}

bool ProcessContext::has(std::string_view port) const {
  int i = inputIndex(port);
  return i >= 0 && has(i);
}

int ProcessContext::inputIndex(std::string_view port) const {
  int i = block_.inputIndex(port);
  if (i < 0) throw Error(block_.name() + ": " + block_.type() + " has no input '" + std::string(port) + "'");
  return i;
}

int ProcessContext::outputIndex(std::string_view port) const {
  int i = block_.outputIndex(port);
  if (i < 0) throw Error(block_.name() + ": " + block_.type() + " has no output '" + std::string(port) + "'");
  return i;
}

const Value& ProcessContext::value(int i) const {
  if (!has(i))
    throw Error(block_.name() + ": input '" + block_.inputs()[static_cast<std::size_t>(i)].name + "' has no value");
  return *inputs_[i];
}

const Value& ProcessContext::value(std::string_view port) const { return value(inputIndex(port)); }

double ProcessContext::number(int i) const {
  double d = 0;
  const Value& v = value(i);
  if (!v.toDouble(d)) wrongType(i, v);
  return d;
}

void ProcessContext::wrongType(int i, const Value& v) const {
  const PortSpec& p = block_.inputs()[static_cast<std::size_t>(i)];
  throw Error(block_.name() + ": input '" + p.name + "' expects " + p.type + ", got " + v.type());
}

const char* ProcessContext::outputType(int i) const { return block_.outputTypes_[static_cast<std::size_t>(i)]; }

void ProcessContext::setOutput(int i, Value v) {
  const auto& outs = block_.outputs();
  if (i < 0 || static_cast<std::size_t>(i) >= outs.size())
    throw Error(block_.name() + ": output index " + std::to_string(i) + " out of range");
  const char* want = block_.outputTypes_[static_cast<std::size_t>(i)];
  if (!v.empty() && want != v.type() && !TypeRegistry::instance().accepts(want, v.type()))
    throw Error(block_.name() + ": output '" + outs[static_cast<std::size_t>(i)].name + "' is " + want +
                ", the block produced " + v.type());
  if (!v.empty() && !v.stamp().valid()) {
    const Stamp s = stamp();
    if (s.valid()) v.setStamp(s);
  }
  outputs_[i] = std::move(v);
}

Stamp ProcessContext::stamp() const {
  if (!stampKnown_) {
    stampKnown_ = true;
    const std::size_t n = block_.inputs().size();
    for (std::size_t i = 0; i < n; ++i) {
      const Value* in = inputs_[i];
      if (in && in->stamp().valid() && (!stamp_.valid() || in->stamp().ns > stamp_.ns)) stamp_ = in->stamp();
    }
  }
  return stamp_;
}

void ProcessContext::setStamp(const Stamp& s) {
  stamp_ = s;
  stampKnown_ = true;
}

bool ProcessContext::cancelled() const { return run_ && run_->cancel && run_->cancel->load(std::memory_order_relaxed); }
void ProcessContext::endOfStream() {
  if (run_) run_->endOfStream.store(true);
}
std::uint64_t ProcessContext::pass() const { return run_ ? run_->pass : 0; }
std::atomic<bool>* ProcessContext::cancelFlag() const { return run_ ? run_->cancel : nullptr; }
EventLog* ProcessContext::eventLog() const { return run_ ? run_->log : nullptr; }
void ProcessContext::log(LogLevel level, std::string text) const {
  if (run_ && run_->log) run_->log->add(level, block_.id(), block_.name(), std::move(text));
}

}  // namespace inet
