// inet-ros: runs a net as a ROS 1 node. Its Net/Input blocks subscribe to the topics of their
// names, its Net/Output blocks publish on theirs (relative names: the node's namespace, and ROS
// remappings apply), the parameters of its blocks live on the parameter server under the
// node's private namespace (~BLOCK/PARAM) and are taken from there before every pass, and the
// blocks' times and failures go to /diagnostics. SIGINT, SIGTERM and `rosnode kill` end it.

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "MessageValues.h"
#include "RosNode.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/Session.h"
#include "logicnet/Types.h"

namespace {

using namespace inet;

volatile std::sig_atomic_t stopRequested = 0;
extern "C" void onSignal(int) { stopRequested = 1; }

bool stopping() { return stopRequested || !ros1::Node::ok(); }

const char* usage =
    "Usage: inet-ros NET [options] [ROS arguments]\n"
    "Runs an ImageNets net (.inet) as a ROS 1 node.\n"
    "\n"
    "  Net/Input NAME    subscribes to topic NAME (a pass per message of the first input; the\n"
    "                    others give their latest message)\n"
    "  Net/Output NAME   publishes on topic NAME after every pass\n"
    "  ~BLOCK/PARAM      every block parameter, on the parameter server; `rosparam set` changes\n"
    "                    it from the next pass on (a value the block refuses is set back); after\n"
    "                    a master restart the node writes them to the new master\n"
    "  /diagnostics      per-block times and failures, once a second\n"
    "\n"
    "Options:\n"
    "  --set NAME.PARAM=VALUE   set a parameter before the start (repeatable); values already on\n"
    "                           the parameter server (a launch file's) win over the net's\n"
    "  --latest                 inputs take the newest message (drop what waits) instead of\n"
    "                           every message in order\n"
    "  --queue N                messages an input keeps waiting, and an output keeps for a slow\n"
    "                           subscriber before ROS drops the oldest (default 100)\n"
    "  --wait-subscribers N     the first message of each output waits until N subscribers\n"
    "                           are connected (default 0)\n"
    "  --frames N               end after N passes (default: until stopped)\n"
    "  --rate HZ                at most HZ passes a second (a recording played at its camera's\n"
    "                           pace; default: as fast as the net and its inputs go)\n"
    "  --timeout S              an input with no message for S seconds ends the node, exit code 3\n"
    "                           (default 0: wait for ever)\n"
    "  --threads N              worker threads (default: one per core)\n"
    "  --help                   this text\n"
    "\n"
    "ROS arguments: NAME:=NEW (remap a topic), __name:=NODE, __ns:=NAMESPACE, _param:=value.\n"
    "The node's name is the net file's name unless __name says otherwise. ROS_MASTER_URI says\n"
    "where the master is. Exit codes: 0 stopped, 1 usage, 2 the net cannot be loaded, 3 no\n"
    "master or an input timed out.\n";

/// The message kind a Net/Input of data type `t` subscribes to.
bool kindOfType(const std::string& t, ros1::Kind& k) {
  static const std::map<std::string, ros1::Kind> kinds{
      {type::Image, ros1::Kind::Image},    {type::Camera, ros1::Kind::Camera},   {type::PointCloud, ros1::Kind::Cloud},
      {type::Pose, ros1::Kind::Pose},      {type::Numbers, ros1::Kind::Numbers}, {type::Double, ros1::Kind::Float64},
      {type::Int, ros1::Kind::Int64},      {type::Bool, ros1::Kind::Bool},       {type::String, ros1::Kind::String}};
  auto it = kinds.find(t);
  if (it == kinds.end()) return false;
  k = it->second;
  return true;
}

std::string nodeNameOf(const std::string& net) {
  std::string n = std::filesystem::path(net).stem().string(), out;
  for (char c : n) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "inet_" + out;
  return out;
}

ros1::ParamValue toRos(const ParamSpec& spec, const inet::ParamValue& v) {
  if (spec.kind == ParamKind::Int) return static_cast<int>(std::get<std::int64_t>(v));
  if (spec.kind == ParamKind::Double) return std::get<double>(v);
  if (spec.kind == ParamKind::Bool) return std::get<bool>(v);
  return formatParam(v);
}

std::string textOf(const ros1::ParamValue& v) {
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
  std::unique_ptr<ros1::Subscription> sub;
  bool seen = false;
};

struct Output {
  std::string name;
  std::unique_ptr<ros1::Publication> pub;
};

/// The block parameters on the parameter server (~BLOCK/PARAM). A thread reads the node's
/// private namespace in one call ten times a second: values that differ from the net's are
/// handed to the next pass, and values that are missing (a master started again, a parameter
/// deleted) are written back, so the server always shows what the net runs with.
class ServerParams {
 public:
  struct Entry {
    std::string block, param, key;  ///< key: "BLOCK/PARAM", under the node's private namespace
    ros1::ParamValue value;         ///< what the net has
  };
  struct Change {
    std::size_t entry;
    ros1::ParamValue value;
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
  /// The net took `v` (or, refusing it, keeps `v`): the server is to show it.
  void settle(std::size_t k, const ros1::ParamValue& v, bool writeBack) {
    {
      std::lock_guard lock(mu_);
      entries_[k].value = v;
    }
    if (writeBack) ros1::Node::setParam("~" + entries_[k].key, v);
  }

 private:
  void watch() {
    std::vector<std::pair<std::string, ros1::ParamValue>> all;
    while (!stop_ && ros1::Node::ok()) {
      if (ros1::Node::getParams("~", all)) {
        std::map<std::string, ros1::ParamValue> server(all.begin(), all.end());
        std::vector<std::pair<std::string, ros1::ParamValue>> missing;
        {
          std::lock_guard lock(mu_);
          for (std::size_t k = 0; k < entries_.size(); ++k) {
            auto it = server.find(entries_[k].key);
            if (it == server.end())
              missing.emplace_back("~" + entries_[k].key, entries_[k].value);
            else if (textOf(it->second) != textOf(entries_[k].value))
              pending_[k] = it->second;
          }
        }
        for (const auto& [key, v] : missing) ros1::Node::setParam(key, v);
      }
      for (int i = 0; i < 10 && !stop_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::vector<Entry> entries_;
  std::mutex mu_;
  std::map<std::size_t, ros1::ParamValue> pending_;
  std::thread watcher_;
  std::atomic<bool> stop_{false};
};

class NodeRunner : public PassObserver {
 public:
  NodeRunner(Session& s, std::vector<Input>& in, std::vector<Output>& out, ServerParams& params,
             double timeout, int waitSubscribers, std::uint64_t frames, int queue)
      : s_(s), in_(in), out_(out), params_(params), timeout_(timeout), waitSubscribers_(waitSubscribers),
        frames_(frames), queue_(queue) {}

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
        ros1::Message m;
        bool got = false;
        try {
          got = i.sub->take(m, wait ? 0.1 : 0.0001, nullptr);
        } catch (const std::exception& e) {  // a message that cannot be converted: said, skipped
          ros1::Node::log(2, "input '" + i.name + "' (topic " + i.sub->topic() + "): " + e.what());
          continue;
        }
        if (got) {
          i.seen = true;
          s_.setInput(i.name, ros1::toValue(std::move(m)));
          waitedNs_ = 0;
          break;
        }
        if (!wait || stopping()) break;
        waitedNs_ += 100'000'000;
        if (timeout_ > 0 && waitedNs_ >= static_cast<std::int64_t>(timeout_ * 1e9)) {
          std::cerr << "inet-ros: no message on " << i.sub->topic() << " within " << timeout_ << " s\n";
          exitCode = 3;
          return false;
        }
      }
      if (stopping()) return false;
    }
    return true;
  }

  bool afterPass(std::uint64_t, const RunResult& r) override {
    for (const auto& f : r.failures) ros1::Node::log(2, f.text);
    for (const auto& p : r.problems) ros1::Node::log(2, p.text);
    for (Output& o : out_) {
      Value v;
      try {
        v = s_.output(o.name + ".out");
      } catch (const std::exception&) {
      }
      if (v.empty()) continue;
      ros1::Message m;
      if (!ros1::toMessage(v, m)) {
        ros1::Node::log(1, "output '" + o.name + "': " + std::string(v.type() ? v.type() : "?") + " values have no ROS message");
        continue;
      }
      try {
        if (!o.pub) {
          o.pub = std::make_unique<ros1::Publication>(o.name, m.kind, false, queue_);
          if (waitSubscribers_ > 0) o.pub->waitForSubscribers(waitSubscribers_, 0, nullptr);
        }
        o.pub->publish(m);
      } catch (const std::exception& e) {
        ros1::Node::log(2, "output '" + o.name + "': " + e.what());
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
        ros1::Node::log(0, "parameter ~" + e.key + " = " + text);
      } catch (const std::exception& ex) {
        ros1::Node::log(2, "parameter ~" + e.key + ": " + ex.what() + "; it stays " + textOf(e.value));
        params_.settle(c.entry, e.value, true);
      }
    }
  }

  void diagnostics(const RunResult& r) {
    ++passes_;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastDiagnostics_ < std::chrono::seconds(1)) return;
    lastDiagnostics_ = now;
    std::vector<ros1::DiagnosticStatus> all;
    const std::string node = ros1::Node::name();
    ros1::DiagnosticStatus net;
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
      ros1::DiagnosticStatus d;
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
    ros1::Node::publishDiagnostics(all);
  }

  Session& s_;
  std::vector<Input>& in_;
  std::vector<Output>& out_;
  ServerParams& params_;
  double timeout_;
  int waitSubscribers_;
  std::uint64_t frames_;
  int queue_;
  std::int64_t waitedNs_ = 0;
  std::uint64_t passes_ = 0;
  std::chrono::steady_clock::time_point lastDiagnostics_{};
};

}  // namespace

int main(int argc, char** argv) {
  // The net file names the node: find it before ROS takes its arguments out.
  std::string netFile;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage;
      return 0;
    }
    if (a.rfind("--", 0) == 0) {
      if (a != "--latest") ++i;  // options with a value
      continue;
    }
    if (a.find(":=") != std::string::npos) continue;
    if (netFile.empty()) netFile = a;
  }
  if (netFile.empty()) {
    std::cerr << usage;
    return 1;
  }
  ros1::Node::init(argc, argv, nodeNameOf(netFile));

  std::vector<std::string> sets;
  bool latest = false;
  int queue = 100, waitSubscribers = 0, threads = 0;
  double timeout = 0, rate = 0;
  std::uint64_t frames = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
        return argv[++i];
      };
      if (a == "--set") sets.push_back(value());
      else if (a == "--latest") latest = true;
      else if (a == "--queue") queue = std::stoi(value());
      else if (a == "--wait-subscribers") waitSubscribers = std::stoi(value());
      else if (a == "--frames") frames = std::stoull(value());
      else if (a == "--timeout") timeout = std::stod(value());
      else if (a == "--rate") {
        rate = std::stod(value());
        if (!(rate > 0 && rate <= 10000)) throw std::invalid_argument("--rate takes a number of passes a second, 0 < HZ <= 10000");
      }
      else if (a == "--threads") threads = std::stoi(value());
      else if (a.rfind("--", 0) == 0) throw std::invalid_argument("unknown option " + a);
      else if (a != netFile) throw std::invalid_argument("one net only: '" + a + "' is a second one");
    }
  } catch (const std::exception& e) {
    std::cerr << "inet-ros: " << e.what() << "\n" << usage;
    return 1;
  }

  inet::shareOpenCvThreads();  // OpenCV's loops run on the threads of the block that calls them
  RunOptions options;
  options.threads = threads;
  std::unique_ptr<Session> session;
  try {
    session = std::make_unique<Session>(netFile, options);
    for (const std::string& s : sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw Error("--set " + s + ": write NAME.PARAM=VALUE");
      session->set(s.substr(0, eq), s.substr(eq + 1));
    }
  } catch (const std::exception& e) {
    std::cerr << "inet-ros: " << e.what() << "\n";
    return 2;
  }
  try {
    ros1::Node::ensure(5);
  } catch (const std::exception& e) {
    std::cerr << "inet-ros: " << e.what() << "\n";
    return 3;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  Net& net = session->net();
  std::vector<Input> inputs;
  std::vector<Output> outputs;
  ServerParams params;
  try {
    for (int id : net.blockIds()) {
      Block* b = net.block(id);
      if (b->type() == "Net/Input") {
        const std::string name = b->param<std::string>("name"), t = b->param<std::string>("type");
        ros1::Kind kind;
        if (!kindOfType(t, kind))
          throw Error("input '" + name + "' (block " + b->name() + ") is of type '" + t +
                      "', which has no ROS message: set its 'type' (image, camera, points, pose, numbers, ...)");
        Input in;
        in.name = name;
        in.sub = std::make_unique<ros1::Subscription>(
            name, kind, queue, latest ? ros1::Subscription::Policy::Latest : ros1::Subscription::Policy::Queue);
        inputs.push_back(std::move(in));
      } else if (b->type() == "Net/Output") {
        outputs.push_back({b->param<std::string>("name"), nullptr});
      }
      // Every parameter on the server: a value there already (a launch file's) goes into the
      // net, else the net's goes there.
      for (const ParamSpec& spec : b->params()) {
        ServerParams::Entry p{b->name(), spec.name, b->name() + "/" + spec.name, {}};
        ros1::ParamValue v;
        if (ros1::Node::getParam("~" + p.key, v)) {
          try {
            session->set(p.block + "." + p.param, textOf(v));
          } catch (const std::exception& e) {
            std::cerr << "inet-ros: parameter ~" << p.key << ": " << e.what() << "\n";
            return 2;
          }
        }
        p.value = toRos(spec, b->paramValue(spec.name));
        ros1::Node::setParam("~" + p.key, p.value);
        params.add(std::move(p));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "inet-ros: " << e.what() << "\n";
    return 2;
  }
  ros1::Node::log(0, "running " + netFile + ": " + std::to_string(inputs.size()) + " inputs, " +
                         std::to_string(outputs.size()) + " outputs");

  params.start();
  NodeRunner runner(*session, inputs, outputs, params, timeout, waitSubscribers, frames, queue);
  // With inputs, passes come with their messages; without, the net's stream sources pace them
  // (a net with neither runs once and its node stays until it is stopped).
  const bool paced = !inputs.empty();
  Passes passes = paced ? Passes::untilCancelled() : Passes::untilEndOfStream();
  if (frames) passes.limit = frames;
  if (rate > 0) passes.minPeriod = std::chrono::milliseconds(static_cast<long>(1000 / rate));
  session->run(passes, &runner);
  while (!paced && !frames && !stopping()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ros1::Node::shutdown();
  return runner.exitCode;
}
