#include "RosNode.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/ConfigDescription.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "Convert.h"

namespace inet::ros1 {

namespace {

/// A topic or publisher that registers with the master: again after a restart.
struct Endpoint {
  virtual ~Endpoint() = default;
  virtual void connect() = 0;
  /// The nodes that publish each topic, as the master says (subscriptions want to know
  /// whether any of them is another process).
  virtual void publishers(const std::map<std::string, std::vector<std::string>>& /*byTopic*/) {}
};

/// The process's node: its handle, spinner, the endpoints to register again when the master
/// restarts, and the thread that watches for that.
struct NodeState {
  std::mutex mu;
  std::unique_ptr<ros::NodeHandle> handle;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::set<Endpoint*> endpoints;
  std::thread watcher;
  std::atomic<bool> stop{false};
  std::atomic<bool> started{false};  ///< the handle, spinner and watcher are there
  bool ownsRos = false;              ///< ros::init was called here, not by the program
  int masterPid = -1;

  ~NodeState() {
    stop = true;
    if (watcher.joinable()) watcher.join();
  }

  static int pidOfMaster() {
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    if (!ros::master::execute("getPid", args, result, payload, false)) return -1;
    return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(payload) : -1;
  }

  // A master with another process id than the one the endpoints registered with: a restart.
  // Who publishes what: [[topic, [node, ...]], ...] of getSystemState.
  static bool publishersByTopic(std::map<std::string, std::vector<std::string>>& out) {
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    if (!ros::master::execute("getSystemState", args, result, payload, false)) return false;
    if (payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 1) return false;
    XmlRpc::XmlRpcValue& pubs = payload[0];
    for (int i = 0; i < pubs.size(); ++i) {
      if (pubs[i].getType() != XmlRpc::XmlRpcValue::TypeArray || pubs[i].size() < 2) continue;
      std::vector<std::string>& nodes = out[static_cast<std::string>(pubs[i][0])];
      for (int k = 0; k < pubs[i][1].size(); ++k) nodes.push_back(static_cast<std::string>(pubs[i][1][k]));
    }
    return true;
  }

  // Every half second: a master with another process id than the one the endpoints registered
  // with is a restart; and the subscriptions hear who publishes their topics.
  void watch() {
    while (!stop) {
      for (int i = 0; i < 10 && !stop; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (stop || !ros::ok()) break;
      const int pid = pidOfMaster();
      if (pid < 0) continue;
      std::map<std::string, std::vector<std::string>> byTopic;
      const bool known = publishersByTopic(byTopic);
      std::lock_guard<std::mutex> lock(mu);
      if (known)
        for (Endpoint* e : endpoints) e->publishers(byTopic);
      if (pid == masterPid) continue;
      masterPid = pid;
      ROS_INFO("the ROS master was restarted: registering %zu topics again", endpoints.size());
      for (Endpoint* e : endpoints) e->connect();
    }
  }
};

NodeState& state() {
  static NodeState s;
  return s;
}

void add(Endpoint* e) {
  std::lock_guard<std::mutex> lock(state().mu);
  e->connect();
  state().endpoints.insert(e);
}

void remove(Endpoint* e) {
  std::lock_guard<std::mutex> lock(state().mu);
  state().endpoints.erase(e);
}

ros::NodeHandle& handle() { return *state().handle; }

}  // namespace

// ---- Node -----------------------------------------------------------------------------------

void Node::init(int& argc, char** argv, const std::string& name) {
  std::lock_guard<std::mutex> lock(state().mu);
  if (!ros::isInitialized()) {
    ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
    state().ownsRos = true;
  }
}

bool Node::ok() { return ros::ok(); }
void Node::requestShutdown() { ros::requestShutdown(); }

void Node::shutdown() {
  NodeState& s = state();
  s.stop = true;
  if (s.watcher.joinable()) s.watcher.join();
  {
    std::lock_guard<std::mutex> lock(s.mu);
    if (s.spinner) s.spinner->stop();
  }
  if (ros::isStarted()) ros::shutdown();
}

void Node::setParam(const std::string& name, const ParamValue& v) {
  std::visit([&](const auto& x) { ros::param::set(name, x); }, v);
}

namespace {

bool toParam(XmlRpc::XmlRpcValue& x, ParamValue& v) {
  switch (x.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: v = static_cast<bool>(x); return true;
    case XmlRpc::XmlRpcValue::TypeInt: v = static_cast<int>(x); return true;
    case XmlRpc::XmlRpcValue::TypeDouble: v = static_cast<double>(x); return true;
    case XmlRpc::XmlRpcValue::TypeString: v = static_cast<std::string>(x); return true;
    default: return false;
  }
}

void flatten(XmlRpc::XmlRpcValue& x, const std::string& prefix, std::vector<std::pair<std::string, ParamValue>>& out) {
  if (x.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto& [k, v] : x) flatten(v, prefix.empty() ? k : prefix + "/" + k, out);
    return;
  }
  ParamValue v;
  if (toParam(x, v)) out.emplace_back(prefix, v);
}

}  // namespace

bool Node::getParam(const std::string& name, ParamValue& v) {
  XmlRpc::XmlRpcValue x;
  return ros::param::get(name, x) && toParam(x, v);
}

bool Node::getParams(const std::string& ns, std::vector<std::pair<std::string, ParamValue>>& out) {
  out.clear();
  XmlRpc::XmlRpcValue x;
  if (!ros::master::check()) return false;
  if (!ros::param::get(ns, x)) return true;  // (nothing there: a new master, say)
  flatten(x, "", out);
  return true;
}

void Node::publishDiagnostics(const std::vector<DiagnosticStatus>& statuses) {
  static std::mutex mu;
  static ros::Publisher pub;
  std::lock_guard<std::mutex> lock(mu);
  if (!pub) pub = handle().advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  for (const auto& s : statuses) {
    diagnostic_msgs::DiagnosticStatus d;
    d.level = static_cast<std::int8_t>(s.level);
    d.name = s.name;
    d.message = s.message;
    d.hardware_id = s.hardwareId;
    for (const auto& [k, v] : s.values) {
      diagnostic_msgs::KeyValue kv;
      kv.key = k;
      kv.value = v;
      d.values.push_back(kv);
    }
    a.status.push_back(std::move(d));
  }
  pub.publish(a);
}

void Node::log(int level, const std::string& text) {
  if (level >= 2)
    ROS_ERROR("%s", text.c_str());
  else if (level == 1)
    ROS_WARN("%s", text.c_str());
  else
    ROS_INFO("%s", text.c_str());
}

void Node::ensure(double timeout) {
  NodeState& s = state();
  if (s.started) return;  // (every pass of every ROS block asks: no call to the master then)
  std::lock_guard<std::mutex> lock(s.mu);
  if (!ros::isInitialized()) {
    int argc = 0;
    ros::init(argc, nullptr, "imagenets", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
    s.ownsRos = true;
  }
  ros::master::setRetryTimeout(ros::WallDuration(std::max(timeout, 0.1)));
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() >= end)
      throw std::runtime_error("no ROS master answers at " + ros::master::getURI() +
                               " (start roscore, or set ROS_MASTER_URI to the robot's master)");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!s.handle) {
    s.handle = std::make_unique<ros::NodeHandle>();
    // A program that started ROS itself (a nodelet manager) spins its global queue itself.
    if (s.ownsRos) {
      s.spinner = std::make_unique<ros::AsyncSpinner>(2);
      s.spinner->start();
    }
    s.masterPid = NodeState::pidOfMaster();
    s.watcher = std::thread([&s] { s.watch(); });
    s.started = true;
  }
}

std::string Node::name() { return ros::this_node::getName(); }
std::string Node::masterUri() { return ros::master::getURI(); }
std::string Node::resolve(const std::string& topic) { return ros::names::resolve(topic); }

std::string Node::publishedType(const std::string& topic) {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return "";
  const std::string name = resolve(topic);
  for (const auto& t : topics)
    if (t.name == name) return t.datatype;
  return "";
}

// ---- Subscription ---------------------------------------------------------------------------

// A subscription's messages go into a callback queue of its own, which take() serves on the
// block's thread: a message published in this process just before the take (roscpp queues it
// on the publisher's thread) is taken at once, and one from another process wakes the taking
// thread itself, with no thread in between either way. While no take waits, a pump thread
// hands messages on to `waiting`, so that the policy drops and counts what a slow net does not
// take and nothing piles up in roscpp's queue: when another process publishes the topic, at
// once (it reads the message off the wire while the net works on the previous one); when only
// this process does, every 10 ms (a message passed on in memory is no work, and a pump woken
// by every message would take a core from the net).
struct Subscription::Impl : Endpoint, std::enable_shared_from_this<Subscription::Impl> {
  std::string topic;
  Kind kind = Kind::Image;
  int queue = 1;

  struct Entry {
    std::int64_t arrivedNs;
    std::function<void(Message&)> decode;
  };
  std::mutex mu;
  std::deque<Entry> waiting;
  std::uint64_t dropped = 0;
  ros::CallbackQueue callbacks;
  std::mutex subMu;  // (connect() runs on the master watcher's thread too)
  ros::Subscriber sub;
  std::thread pump;
  std::atomic<bool> stop{false}, taking{false};
  std::atomic<bool> remote{true};  ///< another process publishes the topic (or it is not known yet)

  void publishers(const std::map<std::string, std::vector<std::string>>& byTopic) override {
    auto it = byTopic.find(topic);
    bool other = false;
    if (it != byTopic.end())
      for (const std::string& n : it->second) other = other || n != ros::this_node::getName();
    remote = other;
  }

  // Wakes a take() that waits on the callback queue while the pump handed a message on.
  struct WakeUp : ros::CallbackInterface {
    CallResult call() override { return Success; }
  };

  void push(Entry e) {
    {
      std::lock_guard<std::mutex> lock(mu);
      waiting.push_back(std::move(e));
      while (static_cast<int>(waiting.size()) > queue) {
        waiting.pop_front();
        ++dropped;
      }
    }
    if (taking && std::this_thread::get_id() == pump.get_id()) callbacks.addCallback(boost::make_shared<WakeUp>());
  }

  void startPump() {
    pump = std::thread([this] {
      while (!stop) {
        if (taking) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        } else if (remote) {
          callbacks.callAvailable(ros::WallDuration(0.01));
        } else {
          callbacks.callAvailable();
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      }
    });
  }

  void stopPump() {
    stop = true;
    if (pump.joinable()) pump.join();
  }

  void connect() override {
    std::lock_guard<std::mutex> lock(subMu);
    sub.shutdown();  // (after a master restart: the old registration is gone with the master)
    withType(kind, [&](auto* type) {
      using M = std::remove_pointer_t<decltype(type)>;
      // The callback holds a weak reference: one that runs as the block goes away finds nothing.
      std::weak_ptr<Impl> self = weak_from_this();
      boost::function<void(const ros::MessageEvent<M const>&)> cb = [self](const ros::MessageEvent<M const>& ev) {
        auto d = self.lock();
        if (!d) return;
        boost::shared_ptr<const M> msg = ev.getConstMessage();
        d->push({nanoseconds(ev.getReceiptTime()), [msg](Message& m) { decode(*msg, m); }});
      };
      ros::SubscribeOptions ops;
      ops.template initByFullCallbackType<const ros::MessageEvent<M const>&>(topic, 100, cb);
      ops.callback_queue = &callbacks;
      ops.transport_hints = ros::TransportHints().tcpNoDelay();
      sub = handle().subscribe(ops);
    });
  }
};

Subscription::Subscription(const std::string& topic, Kind kind, int queue, Policy policy)
    : d_(std::make_shared<Impl>()) {
  d_->topic = Node::resolve(topic);
  d_->kind = kind;
  d_->queue = policy == Policy::Latest ? 1 : std::max(queue, 1);
  add(d_.get());
  d_->startPump();
}

Subscription::~Subscription() {
  remove(d_.get());
  {
    std::lock_guard<std::mutex> lock(d_->subMu);
    d_->sub.shutdown();
  }
  d_->stopPump();
}

const std::string& Subscription::topic() const { return d_->topic; }

bool Subscription::take(Message& out, double timeout, const std::atomic<bool>* cancel, cv::Mat* reuse) {
  Impl::Entry e;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  struct Taking {
    std::atomic<bool>& flag;
    explicit Taking(std::atomic<bool>& f) : flag(f) { flag = true; }
    ~Taking() { flag = false; }
  } taking(d_->taking);
  ImageLoan loan(reuse);  // (an image read off the wire on this thread goes into `reuse`)
  d_->callbacks.callAvailable();  // what is queued already
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(d_->mu);
      if (!d_->waiting.empty()) {
        e = std::move(d_->waiting.front());
        d_->waiting.pop_front();
        break;
      }
    }
    const double left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
    if ((cancel && cancel->load()) || !ros::ok() || (timeout > 0 && left <= 0)) return false;
    d_->callbacks.callAvailable(ros::WallDuration(timeout > 0 ? std::min(left, 0.02) : 0.02));
  }
  out = Message{};
  out.topic = d_->topic;
  out.datatype = datatypeOf(d_->kind);
  out.kind = d_->kind;
  out.timeNs = e.arrivedNs;
  e.decode(out);
  return true;
}

std::uint64_t Subscription::dropped() const {
  std::lock_guard<std::mutex> lock(d_->mu);
  return d_->dropped;
}
int Subscription::publishers() const {
  std::lock_guard<std::mutex> lock(d_->subMu);
  return static_cast<int>(d_->sub.getNumPublishers());
}

// ---- Publication ----------------------------------------------------------------------------

struct Publication::Impl : Endpoint {
  std::string topic;
  Kind kind = Kind::Image;
  bool latch = false;
  int queue = 1;
  std::mutex mu;
  ros::Publisher pub;

  void connect() override {
    std::lock_guard<std::mutex> lock(mu);
    pub.shutdown();
    withType(kind, [&](auto* type) {
      pub = handle().advertise<std::remove_pointer_t<decltype(type)>>(topic, static_cast<std::uint32_t>(queue), latch);
    });
  }
};

Publication::Publication(const std::string& topic, Kind kind, bool latch, int queue) : d_(std::make_shared<Impl>()) {
  d_->topic = Node::resolve(topic);
  d_->kind = kind;
  d_->latch = latch;
  d_->queue = std::max(queue, 1);
  add(d_.get());
}

Publication::~Publication() {
  remove(d_.get());
  std::lock_guard<std::mutex> lock(d_->mu);
  d_->pub.shutdown();
}

const std::string& Publication::topic() const { return d_->topic; }
Kind Publication::kind() const { return d_->kind; }

int Publication::subscribers() const {
  std::lock_guard<std::mutex> lock(d_->mu);
  return static_cast<int>(d_->pub.getNumSubscribers());
}

bool Publication::waitForSubscribers(int n, double timeout, const std::atomic<bool>* cancel) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (subscribers() < n) {
    if ((cancel && cancel->load()) || !ros::ok()) return false;
    if (timeout > 0 && std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

void Publication::publish(const Message& m) {
  if (m.kind != d_->kind)
    throw std::runtime_error(std::string("this value is a ") + datatypeOf(m.kind) + ", the topic carries " +
                             datatypeOf(d_->kind));
  withType(m.kind, [&](auto* type) {
    using M = std::remove_pointer_t<decltype(type)>;
    auto msg = boost::make_shared<M>();
    encode(m, *msg);
    // ROS reads a header stamp of 0 as "no stamp": a value stamped at exactly 0 (the first
    // frame of a video) goes out 1 ns later, still stamped.
    if constexpr (ros::message_traits::HasHeader<M>::value)
      if (m.stamp.stamped && m.stamp.ns == 0) msg->header.stamp = ros::Time(0, 1);
    std::lock_guard<std::mutex> lock(d_->mu);
    d_->pub.publish(msg);  // (a shared pointer: a subscriber in this process gets it without a copy)
  });
}

// ---- Reconfigure ----------------------------------------------------------------------------

namespace {

const char* reconfigureType(const ParamValue& v) {
  switch (v.index()) {
    case 0: return "bool";
    case 1: return "int";
    case 2: return "double";
    default: return "str";
  }
}

void addTo(dynamic_reconfigure::Config& c, const std::string& name, const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) {
    dynamic_reconfigure::BoolParameter p;
    p.name = name;
    p.value = *b;
    c.bools.push_back(p);
  } else if (auto* i = std::get_if<int>(&v)) {
    dynamic_reconfigure::IntParameter p;
    p.name = name;
    p.value = *i;
    c.ints.push_back(p);
  } else if (auto* d = std::get_if<double>(&v)) {
    dynamic_reconfigure::DoubleParameter p;
    p.name = name;
    p.value = *d;
    c.doubles.push_back(p);
  } else {
    dynamic_reconfigure::StrParameter p;
    p.name = name;
    p.value = std::get<std::string>(v);
    c.strs.push_back(p);
  }
}

// A Python literal as rqt_reconfigure reads an edit_method: the choices of a list.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
  return q + "'";
}

std::string enumMethod(const std::vector<std::string>& choices) {
  std::string e = "{'enum': [";
  for (std::size_t k = 0; k < choices.size(); ++k)
    e += std::string(k ? ", " : "") + "{'name': " + quoted(choices[k]) + ", 'type': 'str', 'value': " + quoted(choices[k]) +
         ", 'srcline': 0, 'srcfile': '', 'description': '', 'cconsttype': 'const char * const', 'ctype': 'std::string'}";
  return e + "], 'enum_description': 'choices'}";
}

}  // namespace

struct Reconfigure::Impl {
  std::vector<ReconfigureParam> params;
  Apply apply;
  std::mutex mu;
  ros::CallbackQueue queue;
  std::unique_ptr<ros::NodeHandle> nh;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  ros::ServiceServer service;
  ros::Publisher descriptions, updates;

  dynamic_reconfigure::Config config() {
    dynamic_reconfigure::Config c;
    for (const auto& p : params) addTo(c, p.name, p.value);
    dynamic_reconfigure::GroupState g;
    g.name = "Default";
    g.state = true;
    c.groups.push_back(g);
    return c;
  }

  bool set(dynamic_reconfigure::Reconfigure::Request& req, dynamic_reconfigure::Reconfigure::Response& res) {
    std::vector<std::pair<std::string, ParamValue>> asked;
    for (const auto& b : req.config.bools) asked.emplace_back(b.name, static_cast<bool>(b.value));
    for (const auto& i : req.config.ints) asked.emplace_back(i.name, static_cast<int>(i.value));
    for (const auto& d : req.config.doubles) asked.emplace_back(d.name, d.value);
    for (const auto& s : req.config.strs) asked.emplace_back(s.name, s.value);
    for (auto& [name, v] : asked) {
      ParamValue value = v;
      apply(name, value);
      std::lock_guard<std::mutex> lock(mu);
      for (auto& p : params)
        if (p.name == name) p.value = value;
    }
    std::lock_guard<std::mutex> lock(mu);
    res.config = config();
    updates.publish(res.config);
    return true;
  }
};

Reconfigure::Reconfigure(const std::string& ns, std::vector<ReconfigureParam> params, Apply apply)
    : d_(std::make_unique<Impl>()) {
  d_->params = std::move(params);
  d_->apply = std::move(apply);
  d_->nh = std::make_unique<ros::NodeHandle>(ns);
  d_->nh->setCallbackQueue(&d_->queue);
  dynamic_reconfigure::ConfigDescription desc;
  dynamic_reconfigure::Group g;
  g.name = "Default";
  g.type = "";
  g.parent = 0;
  g.id = 0;
  for (const auto& p : d_->params) {
    dynamic_reconfigure::ParamDescription pd;
    pd.name = p.name;
    pd.type = reconfigureType(p.value);
    pd.level = 0;
    pd.description = p.description;
    if (!p.choices.empty()) pd.edit_method = enumMethod(p.choices);
    g.parameters.push_back(pd);
    addTo(desc.dflt, p.name, p.dflt);
    addTo(desc.min, p.name, p.min);
    addTo(desc.max, p.name, p.max);
  }
  desc.groups.push_back(g);
  dynamic_reconfigure::GroupState gs;
  gs.name = "Default";
  gs.state = true;
  for (auto* c : {&desc.dflt, &desc.min, &desc.max}) c->groups.push_back(gs);
  d_->descriptions = d_->nh->advertise<dynamic_reconfigure::ConfigDescription>("parameter_descriptions", 1, true);
  d_->updates = d_->nh->advertise<dynamic_reconfigure::Config>("parameter_updates", 1, true);
  d_->descriptions.publish(desc);
  {
    std::lock_guard<std::mutex> lock(d_->mu);
    d_->updates.publish(d_->config());
  }
  d_->service = d_->nh->advertiseService("set_parameters", &Impl::set, d_.get());
  d_->spinner = std::make_unique<ros::AsyncSpinner>(1, &d_->queue);
  d_->spinner->start();
}

Reconfigure::~Reconfigure() {
  d_->spinner->stop();
  d_->service.shutdown();
}

void Reconfigure::update(const std::vector<std::pair<std::string, ParamValue>>& values) {
  std::lock_guard<std::mutex> lock(d_->mu);
  bool changed = false;
  for (const auto& [name, v] : values)
    for (auto& p : d_->params)
      if (p.name == name && p.value != v) {
        p.value = v;
        changed = true;
      }
  if (changed) d_->updates.publish(d_->config());
}

// ---- Transforms -----------------------------------------------------------------------------

namespace {

struct Tf {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener{buffer, handle()};
  tf2_ros::TransformBroadcaster broadcaster;
  tf2_ros::StaticTransformBroadcaster fixed;
};

Tf& tf() {
  static Tf t;  // (after Node::ensure: it needs the node)
  return t;
}

}  // namespace

Eigen::Isometry3d Transforms::lookup(const std::string& target, const std::string& source, std::int64_t stampNs,
                                     double timeout, const std::atomic<bool>* cancel) {
  Tf& t = tf();
  const ros::Time at = stampNs > 0 ? rosTime(stampNs) : ros::Time(0);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  std::string why;
  for (;;) {
    why.clear();
    if (t.buffer.canTransform(target, source, at, &why)) break;
    if ((cancel && cancel->load()) || std::chrono::steady_clock::now() >= end || !ros::ok())
      throw std::runtime_error("no transform from '" + source + "' to '" + target + "'" +
                               (stampNs > 0 ? " at " + std::to_string(stampNs * 1e-9) + " s" : std::string()) +
                               " within " + std::to_string(timeout) + " s: " + why);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const geometry_msgs::Transform tr = t.buffer.lookupTransform(target, source, at).transform;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(tr.translation.x, tr.translation.y, tr.translation.z);
  pose.linear() = Eigen::Quaterniond(tr.rotation.w, tr.rotation.x, tr.rotation.y, tr.rotation.z).normalized().toRotationMatrix();
  return pose;
}

void Transforms::broadcast(const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose,
                           std::int64_t stampNs, bool fixed) {
  Tf& t = tf();
  geometry_msgs::TransformStamped m;
  m.transform.translation.x = pose.translation().x();
  m.transform.translation.y = pose.translation().y();
  m.transform.translation.z = pose.translation().z();
  const Eigen::Quaterniond q(pose.linear());
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  m.header.stamp = stampNs > 0 ? rosTime(stampNs) : ros::Time::now();
  m.header.frame_id = parent;
  m.child_frame_id = child;
  if (fixed)
    t.fixed.sendTransform(m);
  else
    t.broadcaster.sendTransform(m);
}

}  // namespace inet::ros1
