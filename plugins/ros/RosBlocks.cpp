#include "RosBlocks.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <set>

#include "MessageValues.h"
#include "RosNode.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"
#include "logicnet/TextList.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"

namespace inet::ros {

namespace {

constexpr double kMasterTimeout = 5;  ///< seconds a block waits for the master to answer

/// The process's node, or an Error that says which master did not answer.
void ensureNode() {
  try {
    ros1::Node::ensure(kMasterTimeout);
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

ros1::Kind kindOfParam(const Block& b) {
  ros1::Kind k = ros1::Kind::Image;
  ros1::kindOf(b.param<std::string>("type"), k);
  return k;
}

/// A problem for each of the `params` of `b` that is empty: they name tf2 frames.
void requireFrames(const Block& b, std::initializer_list<const char*> params, std::vector<std::string>& problems) {
  for (const char* p : params)
    if (b.param<std::string>(p).empty()) problems.push_back("parameter '" + std::string(p) + "' names no frame");
}

std::string topicProblem(const std::string& topic) {
  if (topic.empty()) return "parameter 'topic' is empty: name a topic, e.g. /camera/image_raw";
  for (char c : topic)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '~'))
      return "parameter 'topic': '" + topic + "' is not a ROS name (letters, digits, '_' and '/')";
  return "";
}

}  // namespace

// ---- Ros/Subscribe --------------------------------------------------------------------------

BlockInfo Subscribe::describe() {
  return BlockInfo("Ros/Subscribe",
                   "Subscribes to a ROS 1 topic: a stream source that runs a pass per message. Images "
                   "(sensor_msgs/Image of any encoding cv_bridge knows, colour as BGR; CompressedImage JPEG or "
                   "PNG), cameras (CameraInfo as a camera model), clouds (PointCloud2), poses (PoseStamped), "
                   "joint states (the positions, as numbers), Float64MultiArray and the std_msgs numbers, "
                   "booleans and text. A value keeps its message's header stamp and sequence number (a "
                   "headerless or unstamped message is stamped with the time it arrived). Each pass waits for "
                   "the next message up to 'timeout'; a message that cannot be converted (a wrong encoding, "
                   "data shorter than its size) fails that pass, naming the topic, and the next pass goes on. "
                   "The process's ROS node starts with the first ROS block (ROS_MASTER_URI says where the "
                   "master is).")
      .out(kValue, type::Image, "The message, as a value of the data type 'type' gives")
      .out(kFrame, type::String, "The frame_id of the message's header (empty for headerless types)")
      .out(kDropped, type::Int, "Messages dropped so far by 'messages' (not taken by any pass)")
      .param(ParamSpec::text("topic", "/camera/image_raw")
                 .withDoc("The topic; a relative name is resolved in the node's namespace, and ROS remappings apply"))
      .param(ParamSpec::choice("type", ros1::supportedDatatypes(), "sensor_msgs/Image")
                 .withDoc("The message type the topic carries"))
      .param(ParamSpec::choice("messages", {"latest", "every"}, "latest")
                 .withDoc("Which messages the passes take when the net is slower than the topic")
                 .withChoiceDocs({"The newest: older ones waiting are dropped (a live camera's latency stays one message)",
                                  "Every one, in order, up to 'queue' waiting; then the oldest is dropped"}))
      .param(ParamSpec::integer("queue", 10, 1, 100000)
                 .withDoc("With messages = every: how many messages may wait for a pass"))
      .param(ParamSpec::real("timeout", 5, 0, 86400, 0.5)
                 .withDoc("Seconds each pass waits for a message; 0: until one comes or the run is stopped"))
      .flag(Source | Stream | Hardware);
}

Subscribe::Subscribe()
    : outs_{{kValue.name, type::Image, "The message, as a value of the data type 'type' gives"},
            {kFrame.name, type::String, "The frame_id of the message's header (empty for headerless types)"},
            {kDropped.name, type::Int, "Messages dropped so far by 'messages' (not taken by any pass)"}} {}
Subscribe::~Subscribe() = default;

void Subscribe::paramChanged(std::string_view name) {
  if (name == "type") {
    outs_[kValue].type = ros1::dataTypeOf(kindOfParam(*this));
    refreshInstance();
  }
  reset();
}

void Subscribe::reset() {
  sub_.reset();
  last_ = Value();
}

void Subscribe::validate(std::vector<std::string>& problems) const {
  std::string p = topicProblem(param<std::string>("topic"));
  if (!p.empty()) problems.push_back(p);
}

void Subscribe::process(ProcessContext& ctx) {
  const std::string topic = param<std::string>("topic");
  if (std::string p = topicProblem(topic); !p.empty()) throw Error(p);
  ensureNode();
  const ros1::Kind kind = kindOfParam(*this);
  if (!sub_) {
    const bool every = param<std::string>("messages") == "every";
    sub_ = std::make_unique<ros1::Subscription>(topic, kind, param<int>("queue"),
                                                every ? ros1::Subscription::Policy::Queue
                                                      : ros1::Subscription::Policy::Latest);
  }
  // The previous image lends its buffer when the net has let go of it: no allocation per message.
  cv::Mat spare;
  if (last_.is<cv::Mat>()) {
    auto sp = last_.shared<cv::Mat>();
    if (sp.use_count() == 2 && sp->u && sp->u->refcount == 1) spare = *sp;
  }
  last_ = Value();
  const double timeout = param<double>("timeout");
  ros1::Message m;
  bool got = false;
  try {
    got = sub_->take(m, timeout, ctx.cancelFlag(), spare.empty() ? nullptr : &spare);
  } catch (const std::exception& e) {
    throw Error("topic '" + sub_->topic() + "': " + e.what());
  }
  spare.release();
  if (!got) {
    if (ctx.cancelled()) {
      ctx.skipPass();
      return;
    }
    const std::string published = ros1::Node::publishedType(topic);
    const std::string wanted = ros1::datatypeOf(kind);
    std::string why = published.empty()            ? "nobody publishes it"
                      : published != wanted        ? "it is published as " + published + ", not " + wanted
                      : sub_->publishers() == 0    ? "its publishers cannot be reached"
                                                   : "its publishers sent nothing";
    throw Error("no message on topic '" + sub_->topic() + "' within " + formatParam(timeout) + " s: " + why);
  }
  const bool stamped = m.stamp.stamped;
  const std::int64_t arrived = m.timeNs;
  const std::string frame = m.frame;
  Value v = ros1::toValue(std::move(m));
  if (!stamped && ros1::hasHeader(kind)) {
    Stamp s = v.stamp();
    s.ns = arrived;
    v.setStamp(s);
  }
  ctx.setStamp(v.stamp());
  if (v.is<cv::Mat>()) last_ = v;
  ctx.setOutput(kValue, std::move(v));
  ctx.out<std::string>(kFrame, frame);
  ctx.out<std::int64_t>(kDropped, static_cast<std::int64_t>(sub_->dropped()));
}

// ---- Ros/SubscribeSync ----------------------------------------------------------------------

namespace {
constexpr const char* kSyncTopics = "image=/camera/image_raw, info=/camera/camera_info";
constexpr const char* kSyncTypes = "sensor_msgs/Image, sensor_msgs/CameraInfo";
}  // namespace

BlockInfo SubscribeSync::describe() {
  return BlockInfo("Ros/SubscribeSync",
                   "Subscribes to several ROS 1 topics and runs a pass per set of messages, one from each, whose "
                   "header stamps agree: exactly (a camera's image and camera info, a stereo pair triggered "
                   "together), or within 'slop' seconds, each message the nearest in time to the others among "
                   "those that have arrived (sensors with clocks of their own); a set is handed on as soon as it "
                   "is complete. Messages that find no partner are dropped and counted. "
                   "One output per topic, of the data type its message type gives; the pass is stamped with "
                   "the latest stamp of the set. Only stamped message types can be synchronised.")
      .out(kDropped, type::Int, "Messages dropped so far because they found no partner")
      .param(ParamSpec::text("topics", kSyncTopics)
                 .withDoc("The topics, separated by commas, each as NAME=/topic (NAME names its output) or /topic"))
      .param(ParamSpec::text("types", kSyncTypes)
                 .withDoc("The message type of each topic, in the same order; fewer: the last one for the rest"))
      .param(ParamSpec::choice("sync", {"exact", "approximate"}, "exact")
                 .withDoc("How stamps must agree")
                 .withChoiceDocs({"equal to the nanosecond", "within 'slop', each message the nearest to the others"}))
      .param(ParamSpec::real("slop", 0.01, 0, 10, 0.005).withDoc("With sync = approximate: the largest spread of a set's stamps, in seconds"))
      .param(ParamSpec::integer("queue", 30, 1, 100000).withDoc("Messages of each topic that may wait for partners"))
      .param(ParamSpec::real("timeout", 5, 0, 86400, 0.5)
                 .withDoc("Seconds each pass waits for a set; 0: until one comes or the run is stopped"))
      .flag(Source | Stream | Hardware);
}

SubscribeSync::SubscribeSync() { configure(kSyncTopics, kSyncTypes); }
SubscribeSync::~SubscribeSync() = default;

void SubscribeSync::paramChanged(std::string_view name) {
  if (name == "topics" || name == "types") {
    configure(param<std::string>("topics"), param<std::string>("types"));
    refreshInstance();
  }
  reset();
}

void SubscribeSync::reset() {
  for (Topic& t : topics_) {
    t.sub.reset();
    t.waiting.clear();
  }
  dropped_ = 0;
}

void SubscribeSync::configure(const std::string& topicsText, const std::string& typesText) {
  problem_.clear();
  topics_.clear();
  outs_.assign(1, PortSpec{kDropped.name, type::Int, "Messages dropped so far because they found no partner"});
  const auto items = splitItems(topicsText, ",\n");
  const auto types = splitItems(typesText, ",\n");
  std::set<std::string> names{kDropped.name};
  for (std::size_t k = 0; k < items.size() && problem_.empty(); ++k) {
    const auto eq = items[k].find('=');
    std::string port = eq == std::string::npos ? "" : trimmed(items[k].substr(0, eq));
    const std::string topic = trimmed(eq == std::string::npos ? items[k] : items[k].substr(eq + 1));
    if (port.empty()) {
      for (char ch : topic) port += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      while (!port.empty() && port.front() == '_') port.erase(port.begin());
    }
    const std::string type = types.empty() ? "sensor_msgs/Image" : types[std::min(k, types.size() - 1)];
    ros1::Kind kind;
    if (std::string p = topicProblem(topic); !p.empty())
      problem_ = "parameter 'topics': " + p.substr(p.find(':') + 2);
    else if (!ros1::kindOf(type, kind))
      problem_ = "parameter 'types': '" + type + "' is not a supported message type";
    else if (!ros1::hasHeader(kind))
      problem_ = "topic '" + topic + "' cannot be synchronised: " + type + " messages have no header stamp";
    else if (!isValidBlockName(port) || !names.insert(port).second)
      problem_ = "parameter 'topics': '" + port + "' is not a usable output name (letters, digits, '_' and '-', once each)";
    else {
      outs_.push_back({port, ros1::dataTypeOf(kind), "Topic " + topic + " (" + type + ")"});
      topics_.push_back({port, topic, static_cast<int>(kind), nullptr, {}});
    }
  }
  if (problem_.empty() && topics_.size() < 2) problem_ = "parameter 'topics' names fewer than two topics to synchronise";
  if (!problem_.empty()) {
    topics_.clear();
    outs_.resize(1);
  }
}

void SubscribeSync::validate(std::vector<std::string>& problems) const {
  if (!problem_.empty()) problems.push_back(problem_);
}

// A set from the waiting messages, or false. Each topic's messages arrive in stamp order, so
// a message older than every other topic's oldest can have no partner any more.
bool SubscribeSync::match(std::vector<Value>& set) {
  const bool exact = param<std::string>("sync") == "exact";
  const auto slop = static_cast<std::int64_t>(std::llround(param<double>("slop") * 1e9));
  auto drop = [&](Topic& t, std::size_t n) {
    t.waiting.erase(t.waiting.begin(), t.waiting.begin() + static_cast<long>(n));
    dropped_ += static_cast<std::int64_t>(n);
  };
  for (;;) {
    for (const Topic& t : topics_)
      if (t.waiting.empty()) return false;
    // The pivot: the newest of the oldest messages. Anything older than it (by more than the
    // slop) can no longer be in a set.
    std::int64_t pivot = INT64_MIN;
    for (const Topic& t : topics_) pivot = std::max(pivot, t.waiting.front().stamp().ns);
    const std::int64_t low = exact ? pivot : pivot - slop;
    for (Topic& t : topics_) {
      std::size_t n = 0;
      while (n < t.waiting.size() && t.waiting[n].stamp().ns < low) ++n;
      // (Approximate: those within the slop before the pivot stay; one may be the nearest.)
      drop(t, n);
    }
    bool wait = false, again = false;
    std::vector<std::size_t> pick(topics_.size(), 0);
    for (std::size_t k = 0; k < topics_.size() && !wait && !again; ++k) {
      const auto& w = topics_[k].waiting;
      if (w.empty()) {
        wait = true;
        break;
      }
      if (exact) {
        if (w.front().stamp().ns != pivot) again = true;  // its oldest is newer: the pivot has no partner
        continue;
      }
      // The message nearest the pivot among those that have arrived (a set within the slop is
      // handed on at once, not held back for a nearer message that may never come).
      std::size_t best = 0;
      while (best + 1 < w.size() && std::llabs(w[best + 1].stamp().ns - pivot) <= std::llabs(w[best].stamp().ns - pivot)) ++best;
      pick[k] = best;
    }
    if (wait) return false;
    if (!again && !exact) {
      std::int64_t lo = INT64_MAX, hi = INT64_MIN;
      for (std::size_t k = 0; k < topics_.size(); ++k) {
        const std::int64_t s = topics_[k].waiting[pick[k]].stamp().ns;
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      again = hi - lo > slop;
    }
    if (again) {
      // The pivot's message cannot be matched: drop it and look again.
      for (Topic& t : topics_)
        if (t.waiting.front().stamp().ns == pivot) {
          drop(t, 1);
          break;
        }
      continue;
    }
    set.clear();
    for (std::size_t k = 0; k < topics_.size(); ++k) {
      Topic& t = topics_[k];
      set.push_back(t.waiting[pick[k]]);
      drop(t, pick[k]);
      t.waiting.erase(t.waiting.begin());
    }
    return true;
  }
}

void SubscribeSync::process(ProcessContext& ctx) {
  if (!problem_.empty()) throw Error(problem_);
  ensureNode();
  const int queue = param<int>("queue");
  for (Topic& t : topics_)
    if (!t.sub)
      t.sub = std::make_unique<ros1::Subscription>(t.name, static_cast<ros1::Kind>(t.kind), queue,
                                                   ros1::Subscription::Policy::Queue);
  // One message of topic t, converted, if one comes within `wait` seconds (a message that
  // cannot be converted fails the pass, naming the topic).
  auto pull = [&](Topic& t, double wait, const std::atomic<bool>* cancel) {
    ros1::Message m;
    try {
      if (!t.sub->take(m, wait, cancel)) return false;
      const bool stamped = m.stamp.stamped;
      Value v = ros1::toValue(std::move(m));
      if (!stamped) throw std::runtime_error("a message without a header stamp cannot be synchronised");
      t.waiting.push_back(std::move(v));
    } catch (const std::exception& e) {
      throw Error("topic '" + t.sub->topic() + "': " + e.what());
    }
    if (static_cast<int>(t.waiting.size()) > queue) {
      t.waiting.erase(t.waiting.begin());
      ++dropped_;
    }
    return true;
  };
  const double timeout = param<double>("timeout");
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  std::vector<Value> set;
  for (;;) {
    std::size_t fewest = 0;
    for (std::size_t k = 0; k < topics_.size(); ++k) {
      while (pull(topics_[k], 1e-6, nullptr)) {
      }
      if (topics_[k].waiting.size() < topics_[fewest].waiting.size()) fewest = k;
    }
    if (match(set)) break;
    if (ctx.cancelled()) return ctx.skipPass();
    if (timeout > 0 && std::chrono::steady_clock::now() >= end) {
      std::string state;
      for (const Topic& t : topics_)
        state += (state.empty() ? "" : ", ") + t.sub->topic() + " " +
                 (t.waiting.empty() ? std::string("none waiting")
                                    : std::to_string(t.waiting.size()) + " waiting, the newest at " + t.waiting.back().stamp().text());
      throw Error("no synchronised set within " + formatParam(timeout) + " s (" + state + ")");
    }
    pull(topics_[fewest], 0.02, ctx.cancelFlag());  // waits for the topic that has the fewest
  }
  Stamp latest = set.front().stamp();
  for (const Value& v : set)
    if (v.stamp().ns > latest.ns) latest = v.stamp();
  ctx.setStamp(latest);
  ctx.out<std::int64_t>(kDropped, dropped_);
  for (std::size_t k = 0; k < set.size(); ++k) ctx.setOutput(kDropped + 1 + static_cast<int>(k), set[k]);
}

// ---- Ros/Publish ----------------------------------------------------------------------------

BlockInfo Publish::describe() {
  return BlockInfo("Ros/Publish",
                   "Publishes its input on a ROS 1 topic, as the message its data type has: images as "
                   "sensor_msgs/Image (or CompressedImage, see 'images'), cameras as CameraInfo, clouds as "
                   "PointCloud2, poses as PoseStamped, posed robots as JointState, numbers as "
                   "Float64MultiArray, and numbers, integers, booleans and text as the std_msgs. The message "
                   "header carries the value's stamp and sequence number. The topic is advertised with the "
                   "first value; 'subscribers' lets the first message wait until that many have connected.")
      .in(kIn, type::Any, "The value to publish")
      .out(kPublished, type::Int, "Messages published so far")
      .out(kSubscribers, type::Int, "Subscribers connected now")
      .param(ParamSpec::text("topic", "/imagenets/out")
                 .withDoc("The topic; a relative name is resolved in the node's namespace, and ROS remappings apply"))
      .param(ParamSpec::choice("images", {"raw", "jpeg", "png"}, "raw")
                 .withDoc("How images are sent")
                 .withChoiceDocs({"sensor_msgs/Image, uncompressed",
                                  "sensor_msgs/CompressedImage, JPEG (8-bit gray or colour), as image_transport's "
                                  "compressed transport sends it (subscribers of TOPIC/compressed: name it so)",
                                  "sensor_msgs/CompressedImage, PNG (lossless; 8 or 16 bits)"}))
      .param(ParamSpec::text("frame", "").withDoc("The frame_id of the messages' headers, e.g. camera"))
      .param(ParamSpec::boolean("latch", false)
                 .withDoc("true: the last message is kept and sent to every subscriber that connects later"))
      .param(ParamSpec::integer("queue", 10, 1, 100000).withDoc("Messages kept for a slow subscriber before ROS drops them"))
      .param(ParamSpec::integer("subscribers", 0, 0, 1000)
                 .withDoc("The first message waits until this many subscribers are connected (0: it does not wait)"))
      .param(ParamSpec::real("wait", 10, 0, 86400, 1)
                 .withDoc("Seconds the first message waits for 'subscribers'; then the block fails"))
      .flag(Hardware);
}

Publish::Publish() = default;
Publish::~Publish() = default;

void Publish::paramChanged(std::string_view name) {
  if (name != "frame") reset();
}

void Publish::reset() {
  pub_.reset();
  published_ = 0;
}

void Publish::validate(std::vector<std::string>& problems) const {
  std::string p = topicProblem(param<std::string>("topic"));
  if (!p.empty()) problems.push_back(p);
}

void Publish::process(ProcessContext& ctx) {
  const std::string topic = param<std::string>("topic");
  if (std::string p = topicProblem(topic); !p.empty()) throw Error(p);
  const Value& v = ctx.value(kIn);
  const std::string images = param<std::string>("images");
  ros1::Message m;
  if (!ros1::toMessage(v, m, images != "raw"))
    throw Error("input 'value': " + std::string(v.type() ? v.type() : "?") +
                " values have no ROS message (images, cameras, clouds, poses, robots, numbers and text have)");
  m.frame = param<std::string>("frame");
  if (m.kind == ros1::Kind::Compressed) m.text = images;
  ensureNode();
  if (!pub_) {
    auto pub = std::make_unique<ros1::Publication>(topic, m.kind, param<bool>("latch"), param<int>("queue"));
    const int wanted = param<int>("subscribers");
    if (wanted > 0 && !pub->waitForSubscribers(wanted, param<double>("wait"), ctx.cancelFlag())) {
      if (ctx.cancelled()) return ctx.skipPass();
      throw Error("topic '" + pub->topic() + "': " + std::to_string(pub->subscribers()) + " of the " +
                  std::to_string(wanted) + " subscribers wanted connected within " + formatParam(param<double>("wait")) +
                  " s");
    }
    pub_ = std::move(pub);
  }
  if (pub_->kind() != m.kind)
    throw Error("topic '" + pub_->topic() + "' was advertised as " + ros1::datatypeOf(pub_->kind()) +
                "; this value is a " + ros1::datatypeOf(m.kind) + " (a new run advertises it again)");
  try {
    pub_->publish(m);
  } catch (const std::exception& e) {
    throw Error("topic '" + pub_->topic() + "': " + e.what());
  }
  ++published_;
  ctx.out<std::int64_t>(kPublished, published_);
  ctx.out<std::int64_t>(kSubscribers, pub_->subscribers());
}

// ---- Ros/LookupTransform --------------------------------------------------------------------

BlockInfo LookupTransform::describe() {
  return BlockInfo("Ros/LookupTransform",
                   "Looks a transform up in ROS's tf2 tree (/tf and /tf_static): the pose that takes points of "
                   "frame 'source' into frame 'target', at the stamp of the input 'at' (an image from a "
                   "camera, say), or the latest one when 'at' is not linked or not stamped. Waits up to "
                   "'timeout' for the transform; then fails with tf2's reason (unknown frames, a stamp outside "
                   "what the buffer holds).")
      .in(kAt, type::Any, "A value whose stamp is the time to look the transform up at", true)
      .out(kPose, type::Pose, "The transform from 'source' to 'target', stamped like 'at'")
      .param(ParamSpec::text("target", "base_link").withDoc("The frame the pose is expressed in"))
      .param(ParamSpec::text("source", "camera").withDoc("The frame whose pose is looked up"))
      .param(ParamSpec::real("timeout", 1, 0, 3600, 0.1).withDoc("Seconds to wait for the transform to be known"))
      .flag(Hardware);
}

void LookupTransform::validate(std::vector<std::string>& problems) const {
  requireFrames(*this, {"target", "source"}, problems);
}

void LookupTransform::process(ProcessContext& ctx) {
  ensureNode();
  const Stamp at = ctx.has(kAt) ? ctx.value(kAt).stamp() : Stamp{};
  Pose p;
  try {
    p = ros1::Transforms::lookup(param<std::string>("target"), param<std::string>("source"), at.valid() ? at.ns : 0,
                                 param<double>("timeout"), ctx.cancelFlag());
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
  ctx.out<Pose>(kPose, p);
}

// ---- Ros/PublishTransform -------------------------------------------------------------------

BlockInfo PublishTransform::describe() {
  return BlockInfo("Ros/PublishTransform",
                   "Broadcasts a pose as a tf2 transform from frame 'parent' to frame 'child' (the child's "
                   "pose in the parent), at the pose's stamp (or now when it has none): on /tf, or on "
                   "/tf_static for a transform that does not change.")
      .in(kPose, type::Pose, "The child frame's pose in the parent frame")
      .out(kOut, type::Pose, "The same pose, for blocks after this one")
      .param(ParamSpec::text("parent", "base_link").withDoc("The frame the pose is expressed in"))
      .param(ParamSpec::text("child", "camera").withDoc("The frame the pose places"))
      .param(ParamSpec::boolean("static", false).withDoc("true: on /tf_static, latched (a fixed mounting)"))
      .flag(Hardware);
}

void PublishTransform::validate(std::vector<std::string>& problems) const {
  requireFrames(*this, {"parent", "child"}, problems);
}

void PublishTransform::process(ProcessContext& ctx) {
  ensureNode();
  const Value& v = ctx.value(kPose);
  const Pose& p = ctx.in<Pose>(kPose);
  if (!p.matrix().allFinite()) throw Error("input 'pose' is not finite");
  ros1::Transforms::broadcast(param<std::string>("parent"), param<std::string>("child"), p,
                              v.stamp().valid() ? v.stamp().ns : 0, param<bool>("static"));
  ctx.setOutput(kOut, v);
}

}  // namespace inet::ros
