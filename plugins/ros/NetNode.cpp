#include "NetNode.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "MessageValues.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"
#include "logicnet/Session.h"
#include "logicnet/Types.h"

#include <atomic>

namespace inet::ros1 {

namespace {

/// The message kind a Net/Input of data type `t` subscribes to.
bool kindOfType(const std::string& t, Kind& k) {
  static const std::map<std::string, Kind> kinds{
      {type::Image, Kind::Image},    {type::Camera, Kind::Camera},   {type::PointCloud, Kind::Cloud},
      {type::Pose, Kind::Pose},      {type::Numbers, Kind::Numbers}, {type::Double, Kind::Float64},
      {type::Int, Kind::Int64},      {type::Bool, Kind::Bool},       {type::String, Kind::String}};
  auto it = kinds.find(t);
  if (it == kinds.end()) return false;
  k = it->second;
  return true;
}

ParamValue toRos(const ParamSpec& spec, const inet::ParamValue& v) {
  if (spec.kind == ParamKind::Int) return static_cast<int>(std::get<std::int64_t>(v));
  if (spec.kind == ParamKind::Double) return std::get<double>(v);
  if (spec.kind == ParamKind::Bool) return std::get<bool>(v);
  return formatParam(v);
}

std::string textOf(const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto* i = std::get_if<int>(&v)) return std::to_string(*i);
  if (auto* d = std::get_if<double>(&v)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *d);
    return buf;
  }
  return std::get<std::string>(v);
}

struct Input {
  std::string name;
  std::unique_ptr<Subscription> sub;
  bool seen = false;
};

struct Output {
  std::string name, topic;
  std::unique_ptr<Publication> pub;
};

/// The block parameters on the parameter server (~BLOCK/PARAM). A thread reads the node's
/// private namespace in one call ten times a second: values that differ from the net's are
/// handed to the next pass, and values that are missing (a master started again, a parameter
/// deleted) are written back, so the server always shows what the net runs with.
class ServerParams {
 public:
  /// `ns`: "~" (the node's private namespace) or "/name".
  explicit ServerParams(const std::string& ns) : ns_(ns), prefix_(ns == "~" ? "~" : ns + "/") {}
  const std::string& prefix() const { return prefix_; }

  struct Entry {
    std::string block, param, key;  ///< key: "BLOCK/PARAM", under the node's private namespace
    ParamValue value;         ///< what the net has
  };
  struct Change {
    std::size_t entry;
    ParamValue value;
  };

  void add(Entry e) { entries_.push_back(std::move(e)); }
  std::size_t size() const { return entries_.size(); }

  void start() {
    watcher_ = std::thread([this] { watch(); });
  }
  ~ServerParams() {
    stop_ = true;
    if (watcher_.joinable()) watcher_.join();
  }

  /// The changes seen since the last call.
  std::vector<Change> take() {
    std::lock_guard lock(mu_);
    std::vector<Change> c;
    for (auto& [k, v] : pending_) c.push_back({k, v});
    pending_.clear();
    return c;
  }
  const Entry& entry(std::size_t k) const { return entries_[k]; }
  /// The net took `v` (or, refusing it, keeps `v`): the server and dynamic_reconfigure's
  /// clients are to show it.
  void settle(std::size_t k, const ParamValue& v, bool writeBack) {
    {
      std::lock_guard lock(mu_);
      entries_[k].value = v;
    }
    if (writeBack) Node::setParam(prefix_ + entries_[k].key, v);
    if (reconfigure_) reconfigure_->update({{entries_[k].key, v}});
  }
  void setReconfigure(Reconfigure* r) { reconfigure_ = r; }
  /// The value the net has for "BLOCK/PARAM" (any thread); false for an unknown name.
  bool current(const std::string& key, ParamValue& v, std::size_t& index) {
    std::lock_guard lock(mu_);
    for (std::size_t k = 0; k < entries_.size(); ++k)
      if (entries_[k].key == key) {
        v = entries_[k].value;
        index = k;
        return true;
      }
    return false;
  }

 private:
  void watch() {
    std::vector<std::pair<std::string, ParamValue>> all;
    while (!stop_ && Node::ok()) {
      if (Node::getParams(ns_, all)) {
        std::map<std::string, ParamValue> server(all.begin(), all.end());
        std::vector<std::pair<std::string, ParamValue>> missing;
        {
          std::lock_guard lock(mu_);
          for (std::size_t k = 0; k < entries_.size(); ++k) {
            auto it = server.find(entries_[k].key);
            if (it == server.end())
              missing.emplace_back(prefix_ + entries_[k].key, entries_[k].value);
            else if (textOf(it->second) != textOf(entries_[k].value))
              pending_[k] = it->second;
          }
        }
        for (const auto& [key, v] : missing) Node::setParam(key, v);
      }
      for (int i = 0; i < 10 && !stop_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::vector<Entry> entries_;
  std::mutex mu_;
  std::map<std::size_t, ParamValue> pending_;
  std::thread watcher_;
  std::atomic<bool> stop_{false};
  std::string ns_, prefix_;
  Reconfigure* reconfigure_ = nullptr;
};

class NodeRunner : public PassObserver {
 public:
  NodeRunner(Session& s, std::vector<Input>& in, std::vector<Output>& out, ServerParams& params,
             const NetNodeOptions& o, const std::atomic<bool>& stop)
      : s_(s), in_(in), out_(out), params_(params), timeout_(o.timeout), waitSubscribers_(o.waitSubscribers),
        frames_(o.frames), queue_(o.queue), name_(o.name.empty() ? Node::name() : o.name), stop_(stop) {}

  bool stopping() const { return stop_ || !Node::ok(); }

  int exitCode = 0;

  bool beforePass(std::uint64_t pass) override {
    if (stopping() || (frames_ && pass >= frames_)) return false;
    takeParams();
    // The first input paces the passes; the others give what they have (the first pass waits
    // until each has a message).
    for (std::size_t k = 0; k < in_.size(); ++k) {
      Input& i = in_[k];
      const bool wait = k == 0 || !i.seen;
      for (;;) {
        Message m;
        bool got = false;
        try {
          got = i.sub->take(m, wait ? 0.1 : 0.0001, nullptr);
        } catch (const std::exception& e) {  // a message that cannot be converted: said, skipped
          Node::log(2, "input '" + i.name + "' (topic " + i.sub->topic() + "): " + e.what());
          continue;
        }
        if (got) {
          i.seen = true;
          s_.setInput(i.name, toValue(std::move(m)));
          waitedNs_ = 0;
          break;
        }
        if (!wait || stopping()) break;
        waitedNs_ += 100'000'000;
        if (timeout_ > 0 && waitedNs_ >= static_cast<std::int64_t>(timeout_ * 1e9)) {
          Node::log(2, "no message on " + i.sub->topic() + " within " + std::to_string(timeout_) + " s");
          exitCode = 3;
          return false;
        }
      }
      if (stopping()) return false;
    }
    return true;
  }

  bool afterPass(std::uint64_t, const RunResult& r) override {
    for (const auto& f : r.failures) Node::log(2, f.text);
    for (const auto& p : r.problems) Node::log(2, p.text);
    for (Output& o : out_) {
      Value v;
      try {
        v = s_.output(o.name + ".out");
      } catch (const std::exception&) {
      }
      if (v.empty()) continue;
      Message m;
      if (!toMessage(v, m)) {
        Node::log(1, "output '" + o.name + "': " + std::string(v.type() ? v.type() : "?") + " values have no ROS message");
        continue;
      }
      try {
        if (!o.pub) {
          o.pub = std::make_unique<Publication>(o.topic, m.kind, false, queue_);
          if (waitSubscribers_ > 0) o.pub->waitForSubscribers(waitSubscribers_, 0, nullptr);
        }
        o.pub->publish(m);
      } catch (const std::exception& e) {
        Node::log(2, "output '" + o.name + "': " + e.what());
      }
    }
    diagnostics(r);
    return !stopping();
  }

 private:
  // Parameters changed on the server since the last pass go into the net; a value the block
  // refuses is said and set back.
  void takeParams() {
    for (const auto& c : params_.take()) {
      const ServerParams::Entry& e = params_.entry(c.entry);
      const std::string text = textOf(c.value);
      try {
        s_.set(e.block + "." + e.param, text);
        params_.settle(c.entry, c.value, false);
        Node::log(0, "parameter " + params_.prefix() + e.key + " = " + text);
      } catch (const std::exception& ex) {
        Node::log(2, "parameter " + params_.prefix() + e.key + ": " + ex.what() + "; it stays " + textOf(e.value));
        params_.settle(c.entry, e.value, true);
      }
    }
  }

  void diagnostics(const RunResult& r) {
    ++passes_;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastDiagnostics_ < std::chrono::seconds(1)) return;
    lastDiagnostics_ = now;
    std::vector<DiagnosticStatus> all;
    const std::string& node = name_;
    DiagnosticStatus net;
    net.name = node + ": net";
    net.hardwareId = node;
    net.level = r.failures.empty() && r.problems.empty() ? 0 : 2;
    net.message = r.failures.empty() ? "ok" : r.failures.front().text;
    net.values = {{"passes", std::to_string(passes_)},
                  {"last pass (ms)", std::to_string(r.duration.count() * 1e-6)},
                  {"failures", std::to_string(r.failures.size())}};
    all.push_back(net);
    const Executor& ex = s_.executor();
    for (int id : s_.net().blockIds()) {
      const Block* b = s_.net().block(id);
      DiagnosticStatus d;
      d.name = node + ": " + b->name();
      d.hardwareId = node;
      const BlockStatus st = ex.status(id);
      d.level = st == BlockStatus::Failed ? 2 : 0;
      d.message = toString(st);
      for (const auto& f : r.failures)
        if (f.blockId == id) d.message = f.text;
      d.values = {{"type", b->type()}, {"time (ms)", std::to_string(ex.duration(id).count() * 1e-6)}};
      all.push_back(std::move(d));
    }
    Node::publishDiagnostics(all);
  }

  Session& s_;
  std::vector<Input>& in_;
  std::vector<Output>& out_;
  ServerParams& params_;
  double timeout_;
  int waitSubscribers_;
  std::uint64_t frames_;
  int queue_;
  std::string name_;
  const std::atomic<bool>& stop_;
  std::int64_t waitedNs_ = 0;
  std::uint64_t passes_ = 0;
  std::chrono::steady_clock::time_point lastDiagnostics_{};
};

}  // namespace

struct NetNode::Impl {
  NetNodeOptions options;
  std::unique_ptr<Session> session;
  std::vector<Input> inputs;
  std::vector<Output> outputs;
  std::unique_ptr<ServerParams> params;
  std::vector<ParamSpec> specs;  ///< of params' entries, in their order
  std::unique_ptr<Reconfigure> reconfigure;

  // dynamic_reconfigure: a value a client asks for goes to the parameter server (the next pass
  // takes it from there) when the block's parameter accepts it; a refusal keeps the net's.
  bool apply(const std::string& key, ParamValue& value) {
    ParamValue now;
    std::size_t k = 0;
    if (!params->current(key, now, k)) {
      Node::log(1, "dynamic_reconfigure: the net has no parameter " + key);
      return false;
    }
    std::string error;
    auto parsed = specs[k].parse(textOf(value), error);
    if (parsed && error.empty()) error = specs[k].check(*parsed);
    if (!parsed || !error.empty()) {
      // (What stays is the last value accepted: on the server, taken by the next pass.)
      ParamValue kept = now;
      Node::getParam(params->prefix() + key, kept);
      Node::log(2, "parameter " + params->prefix() + key + ": " + error + "; it stays " + textOf(kept));
      value = kept;
      return false;
    }
    value = toRos(specs[k], *parsed);
    Node::setParam(params->prefix() + key, value);
    return true;
  }
};

NetNode::NetNode(const NetNodeOptions& o) : d_(std::make_unique<Impl>()) {
  d_->options = o;
  RunOptions options;
  options.threads = o.threads;
  try {
    d_->session = std::make_unique<Session>(o.net, options);
    for (const std::string& s : o.sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw Error("--set " + s + ": write NAME.PARAM=VALUE");
      d_->session->set(s.substr(0, eq), s.substr(eq + 1));
    }
  } catch (const std::exception& e) {
    throw NetNodeError(2, e.what());
  }
  try {
    Node::ensure(5);
  } catch (const std::exception& e) {
    throw NetNodeError(3, e.what());
  }
  auto topicOf = [&](const std::string& name) { return o.resolve ? o.resolve(name) : name; };
  d_->params = std::make_unique<ServerParams>(o.paramNamespace);
  Session& session = *d_->session;
  Net& net = session.net();
  for (int id : net.blockIds()) {
    Block* b = net.block(id);
    if (b->type() == "Net/Input") {
      const std::string name = b->param<std::string>("name"), t = b->param<std::string>("type");
      Kind kind;
      if (!kindOfType(t, kind))
        throw NetNodeError(2, "input '" + name + "' (block " + b->name() + ") is of type '" + t +
                                  "', which has no ROS message: set its 'type' (image, camera, points, pose, numbers, ...)");
      Input in;
      in.name = name;
      in.sub = std::make_unique<Subscription>(topicOf(name), kind, o.queue,
                                              o.latest ? Subscription::Policy::Latest : Subscription::Policy::Queue);
      d_->inputs.push_back(std::move(in));
    } else if (b->type() == "Net/Output") {
      const std::string name = b->param<std::string>("name");
      d_->outputs.push_back({name, topicOf(name), nullptr});
    }
    // Every parameter on the server: a value there already (a launch file's) goes into the
    // net, else the net's goes there.
    for (const ParamSpec& spec : b->params()) {
      ServerParams::Entry p{b->name(), spec.name, b->name() + "/" + spec.name, {}};
      ParamValue v;
      if (Node::getParam(d_->params->prefix() + p.key, v)) {
        try {
          session.set(p.block + "." + p.param, textOf(v));
        } catch (const std::exception& e) {
          throw NetNodeError(2, "parameter " + d_->params->prefix() + p.key + ": " + e.what());
        }
      }
      p.value = toRos(spec, b->paramValue(spec.name));
      Node::setParam(d_->params->prefix() + p.key, p.value);
      d_->params->add(std::move(p));
      d_->specs.push_back(spec);
    }
  }
  // The same parameters for rqt_reconfigure and dynparam.
  std::vector<ReconfigureParam> described;
  for (std::size_t k = 0; k < d_->specs.size(); ++k) {
    const ParamSpec& spec = d_->specs[k];
    const ServerParams::Entry& e = d_->params->entry(k);
    ReconfigureParam r;
    r.name = e.key;
    r.description = spec.doc.empty() ? spec.rangeText() : spec.doc + " (" + spec.rangeText() + ")";
    r.value = e.value;
    r.dflt = toRos(spec, spec.defaultValue);
    if (spec.kind == ParamKind::Int) {
      r.min = static_cast<int>(spec.min);
      r.max = static_cast<int>(spec.max);
    } else if (spec.kind == ParamKind::Double) {
      r.min = spec.min;
      r.max = spec.max;
    } else if (spec.kind == ParamKind::Bool) {
      r.min = false;
      r.max = true;
    } else {
      r.min = std::string();
      r.max = std::string();
      r.choices = spec.choices;
    }
    described.push_back(std::move(r));
  }
  Impl* d = d_.get();
  d_->reconfigure = std::make_unique<Reconfigure>(
      o.paramNamespace, std::move(described), [d](const std::string& key, ParamValue& v) { return d->apply(key, v); });
  d_->params->setReconfigure(d_->reconfigure.get());
  Node::log(0, "running " + o.net + ": " + std::to_string(d_->inputs.size()) + " inputs, " +
                   std::to_string(d_->outputs.size()) + " outputs");
}

NetNode::~NetNode() = default;

int NetNode::run(const std::atomic<bool>& stop) {
  const NetNodeOptions& o = d_->options;
  d_->params->start();
  NodeRunner runner(*d_->session, d_->inputs, d_->outputs, *d_->params, o, stop);
  // With inputs, passes come with their messages; without, the net's stream sources pace them
  // (a net with neither runs once and its node stays until it is stopped).
  const bool paced = !d_->inputs.empty();
  Passes passes = paced ? Passes::untilCancelled() : Passes::untilEndOfStream();
  if (o.frames) passes.limit = o.frames;
  if (o.rate > 0) passes.minPeriod = std::chrono::milliseconds(static_cast<long>(1000 / o.rate));
  d_->session->run(passes, &runner);
  while (!paced && !o.frames && !runner.stopping()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return runner.exitCode;
}

}  // namespace inet::ros1
