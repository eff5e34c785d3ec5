#include "BagBlocks.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <thread>

#include "MessageValues.h"
#include "RosBag.h"
#include "logicnet/Clock.h"
#include "logicnet/TextList.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Pose.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Error.h"
#include "logicnet/Net.h"
#include "logicnet/Types.h"

#include <opencv2/core.hpp>

namespace fs = std::filesystem;

namespace inet::bag {

namespace {

/// "/camera/image_raw" -> "camera_image_raw": a port name for a topic.
std::string portNameOf(const std::string& topic) {
  std::string n;
  for (char c : topic) n += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  while (!n.empty() && n.front() == '_') n.erase(n.begin());
  return n.empty() ? "topic" : n;
}

/// Why a bag cannot be read; a file that starts as a bag does (a recording that was killed, a
/// copy cut short) gets the advice to reindex it.
std::string unreadable(const std::string& path, const std::string& why) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return "cannot read bag '" + path + "': no such file";
  char magic[13] = {};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  const bool bag = f && std::fread(magic, 1, sizeof magic, f) == sizeof magic && std::string(magic, 13) == "#ROSBAG V2.0\n";
  if (f) std::fclose(f);
  if (!bag) return "cannot read bag '" + path + "': it is not a ROS 1 bag (" + why + ")";
  return "cannot read bag '" + path + "': " + why + "; if its recording was cut short, 'rosbag reindex " + path +
         "' repairs it";
}

}  // namespace

// ---- IO/Record ------------------------------------------------------------------------------

BlockInfo Record::describe() {
  return BlockInfo("IO/Record",
                   "Records its inputs into a ROS 1 bag file, one topic per input, written with rosbag's own "
                   "storage library: rosbag info, rosbag play, rqt_bag and the other bag tools open it. Images "
                   "become sensor_msgs/Image, cameras CameraInfo, poses geometry_msgs/PoseStamped, clouds "
                   "PointCloud2, posed robots JointState, numbers Float64MultiArray, and numbers, integers, "
                   "booleans and text the std_msgs; a stamped value keeps its stamp in the message header "
                   "(the bag time is when it was recorded). An input of another type is skipped with a warning. "
                   "The bag is complete (indexed) when the run ends or the block is reset; its data is on disk "
                   "within a second of being recorded, so a recording that is killed loses at most its last "
                   "second ('rosbag reindex' repairs the file).")
      .repeatedIn(kIn, type::Any, "The value recorded on the topic of input '{}'", "inputs")
      .out(kMessages, type::Int, "Messages written so far")
      .out(kFile, type::String, "The bag file being written")
      .param(ParamSpec::path("file", "recording.bag", "ROS bags (*.bag)")
                 .withDoc("The bag to write; a relative path is taken from the net's folder, missing folders are made"))
      .param(ParamSpec::text("inputs", "image").withDoc("The inputs, by name, separated by commas: one port and one topic each"))
      .param(ParamSpec::text("topics", "")
                 .withDoc("The topic of each input, in the same order, separated by commas; empty (or fewer): "
                          "/NAME for the input NAME"))
      .param(ParamSpec::text("frame", "").withDoc("The frame_id of the messages' headers, e.g. camera"))
      .param(ParamSpec::choice("compression", {"none", "lz4", "bz2"}, "none")
                 .withDoc("How chunks are compressed")
                 .withChoiceDocs({"no compression: fastest, and the data reaches the disk as it comes",
                                  "LZ4, fast", "BZip2, smallest"}))
      .param(ParamSpec::choice("existing", {"number", "replace"}, "number")
                 .withDoc("When the file already exists at the start of a recording")
                 .withChoiceDocs({"write NAME-1.bag (or -2, ...) beside it: nothing recorded earlier is lost",
                                  "write over it"}));
}

Record::Record() = default;
Record::~Record() { reset(); }

void Record::paramChanged(std::string_view name) {
  if (name == "file" || name == "compression" || name == "existing") reset();
}

void Record::reset() {
  bag_.reset();  // the destructor writes the index
  messages_ = 0;
  warned_.clear();
}

void Record::process(ProcessContext& ctx) {
  const int n = ctx.count(kIn);
  if (n == 0) throw Error("parameter 'inputs' names no input: name what to record, e.g. image");
  std::vector<std::string> topics = splitItems(param<std::string>("topics"), ",\n");
  if (static_cast<int>(topics.size()) > n)
    throw Error("parameter 'topics' has " + std::to_string(topics.size()) + " topics for " + std::to_string(n) + " inputs");
  const auto& in = inputs();
  const int first = groupStart(0);
  for (int k = 0; k < n; ++k) {
    if (static_cast<int>(topics.size()) <= k) topics.push_back("/" + in[static_cast<std::size_t>(first + k)].name);
    if (topics[static_cast<std::size_t>(k)].empty() || topics[static_cast<std::size_t>(k)][0] != '/')
      topics[static_cast<std::size_t>(k)] = "/" + topics[static_cast<std::size_t>(k)];
  }
  if (!bag_) {
    std::string file = param<std::string>("file");
    if (file.empty()) throw Error("parameter 'file' is empty: name the bag to write");
    fs::path p = resolvePath(baseDir(), file);
    std::error_code ec;
    if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
    if (param<std::string>("existing") == "number" && fs::exists(p, ec)) {
      fs::path stem = p.parent_path() / p.stem();
      for (int i = 1;; ++i) {
        fs::path q = stem.string() + "-" + std::to_string(i) + p.extension().string();
        if (!fs::exists(q, ec)) {
          p = q;
          break;
        }
      }
    }
    std::unique_ptr<ros1::Writer> bag;
    try {
      std::string c = param<std::string>("compression");
      bag = std::make_unique<ros1::Writer>(p.string(), c == "lz4"   ? ros1::Writer::Compression::LZ4
                                                        : c == "bz2" ? ros1::Writer::Compression::BZ2
                                                                     : ros1::Writer::Compression::None);
    } catch (const std::exception& e) {
      throw Error("cannot write bag '" + p.string() + "': " + e.what());
    }
    bag_ = std::move(bag);
    path_ = p.string();
    lastFlushNs_ = steadyClockNs();
    ctx.log(LogLevel::Info, "recording to " + path_);
  }
  // Once a second the chunk being written is closed and everything is flushed to the disk, so
  // that a killed recording loses at most the last second.
  const std::int64_t now = steadyClockNs();
  const bool flush = now - lastFlushNs_ >= 1'000'000'000;
  const std::int64_t t = wallClockNs();
  const std::string frame = param<std::string>("frame");
  for (int k = 0; k < n; ++k) {
    const auto item = kIn[k];
    if (!ctx.has(item)) continue;
    const Value& v = ctx.value(item);
    ros1::Message m;
    if (!ros1::toMessage(v, m)) {
      const std::string& name = in[static_cast<std::size_t>(first + k)].name;
      if (std::find(warned_.begin(), warned_.end(), name) == warned_.end()) {
        warned_.push_back(name);
        ctx.log(LogLevel::Warning, "input '" + name + "': " + std::string(v.type() ? v.type() : "?") +
                                       " values have no ROS message; not recorded");
      }
      continue;
    }
    m.topic = topics[static_cast<std::size_t>(k)];
    m.timeNs = t;
    m.frame = frame;
    try {
      if (flush && k == n - 1) bag_->closeChunkAfterNext();
      bag_->write(m);
      ++messages_;
    } catch (const std::exception& e) {
      throw Error("cannot write bag '" + path_ + "' (topic " + m.topic + "): " + e.what());
    }
  }
  if (flush) {
    std::fflush(nullptr);  // rosbag writes through stdio: to the disk with it
    lastFlushNs_ = now;
  }
  ctx.out<std::int64_t>(kMessages, messages_);
  ctx.out(kFile, path_);
}

// ---- IO/Replay ------------------------------------------------------------------------------

BlockInfo Replay::describe() {
  return BlockInfo("IO/Replay",
                   "Plays topics of a ROS 1 bag back as a stream (read with rosbag's own storage library): one "
                   "output per topic, of the data type its messages have (sensor_msgs/Image an image, "
                   "CompressedImage (JPEG, PNG) an image too, CameraInfo a camera, PoseStamped a pose, PointCloud2 a cloud, JointState and "
                   "Float64MultiArray numbers, the std_msgs numbers and text). A pass is one recorded instant: "
                   "the messages with the next bag time; a topic without a message then keeps its last value, "
                   "so every output has a value from the first pass on. Values keep the stamps of their "
                   "message headers; a headerless std_msgs value takes the stamp of a stamped message of the "
                   "same instant, else the time it was recorded. As fast as possible or in real time (the bag's own pace), from a start "
                   "time, once or looping. A bag whose recording was killed is refused with the advice to run "
                   "'rosbag reindex'; a topic that is not in the bag is named with the topics it has.")
      .flag(Source | Stream)
      .param(ParamSpec::path("file", "recording.bag", "ROS bags (*.bag)")
                 .withDoc("The bag; a relative path is taken from the net's folder"))
      .param(ParamSpec::text("topics", "")
                 .withDoc("The topics, separated by commas, each as /topic (the output is named after it) or "
                          "NAME=/topic; empty: every topic of a supported message type"))
      .param(ParamSpec::choice("rate", {"fast", "realtime"}, "fast")
                 .withDoc("How fast the passes come")
                 .withChoiceDocs({"as fast as the net runs", "at the pace the bag was recorded at"}))
      .param(ParamSpec::real("start", 0, 0, 1e9, 1).withDoc("Seconds after the bag's first message to start at, >= 0"))
      .param(ParamSpec::boolean("loop", false).withDoc("true: start again at the end (the stamps repeat)"))
      .param(ParamSpec::choice("missing", {"error", "skip"}, "error")
                 .withDoc("A topic of 'topics' that the bag does not have")
                 .withChoiceDocs({"makes the block invalid, naming it", "is left out (it gets no output)"}));
}

Replay::Replay() = default;
Replay::~Replay() = default;

void Replay::paramChanged(std::string_view name) {
  if (name == "file" || name == "topics" || name == "missing") configure();
  reset();
}

void Replay::configure() {
  problem_.clear();
  ports_.clear();
  outs_.clear();
  std::string file = param<std::string>("file");
  if (file.empty()) {
    problem_ = "parameter 'file' names no bag";
    refreshInstance();
    return;
  }
  const std::string path = resolvePath(baseDir(), file);
  std::map<std::string, std::string> types;  // topic -> message type
  try {
    ros1::Reader bag(path);
    for (const auto& [t, m] : bag.topics()) types[t] = m;
  } catch (const std::exception& e) {
    problem_ = unreadable(path, e.what());
    refreshInstance();
    return;
  }
  auto listing = [&] {
    std::string s;
    for (const auto& [t, m] : types) s += (s.empty() ? "" : ", ") + t + " (" + m + ")";
    return s.empty() ? std::string("none") : s;
  };
  std::vector<std::pair<std::string, std::string>> wanted;  // port, topic
  const auto items = splitItems(param<std::string>("topics"), ",\n");
  if (items.empty()) {
    for (const auto& [t, m] : types) {
      ros1::Kind k;
      if (ros1::kindOf(m, k)) wanted.emplace_back(portNameOf(t), t);
    }
  } else {
    for (const auto& item : items) {
      auto eq = item.find('=');
      std::string port = eq == std::string::npos ? "" : trimmed(item.substr(0, eq));
      std::string topic = trimmed(eq == std::string::npos ? item : item.substr(eq + 1));
      if (topic.empty() || topic[0] != '/') topic = "/" + topic;
      if (port.empty()) port = portNameOf(topic);
      wanted.emplace_back(port, topic);
    }
  }
  std::set<std::string> names;
  for (const auto& [port, topic] : wanted) {
    auto it = types.find(topic);
    if (it == types.end()) {
      if (param<std::string>("missing") == "skip") continue;
      problem_ = "bag '" + path + "' has no topic '" + topic + "'; its topics are " + listing();
      break;
    }
    ros1::Kind kind;
    if (!ros1::kindOf(it->second, kind)) {
      problem_ = "topic '" + topic + "' of bag '" + path + "' holds " + it->second + " messages, which are not supported";
      break;
    }
    if (!isValidBlockName(port) || !names.insert(port).second) {
      problem_ = "parameter 'topics': '" + port + "' is not a usable output name (letters, digits, '_' and '-', once each)";
      break;
    }
    outs_.push_back({port, ros1::dataTypeOf(kind), "Topic " + topic + " (" + it->second + ")"});
    ports_.push_back({topic, {}});
  }
  if (!problem_.empty()) {
    outs_.clear();
    ports_.clear();
  }
  refreshInstance();
}

void Replay::validate(std::vector<std::string>& problems) const {
  if (!problem_.empty()) problems.push_back(problem_);
}

void Replay::reset() {
  bag_.reset();
  for (auto& p : ports_) p.last = Value();
}

void Replay::open() {
  const std::string path = resolvePath(baseDir(), param<std::string>("file"));
  std::vector<std::string> topics;
  for (const auto& p : ports_) topics.push_back(p.topic);
  const auto start = static_cast<std::int64_t>(param<double>("start") * 1e9);
  try {
    bag_ = std::make_unique<ros1::Reader>(path);
    if (!bag_->start(topics, start)) {
      bag_.reset();
      throw Error("bag '" + path + "' has no messages on the chosen topics after start = " +
                  formatParam(param<double>("start")) + " s");
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    bag_.reset();
    throw Error(unreadable(path, e.what()));
  }
  wall0Ns_ = steadyClockNs();
}

void Replay::process(ProcessContext& ctx) {
  if (!problem_.empty()) throw Error(problem_);
  if (ports_.empty()) throw Error("no topic to play: parameter 'topics' chose none the bag has");
  if (!bag_) open();
  if (bag_->atEnd()) {
    if (!param<bool>("loop")) throw Error("the bag has been played to its end");
    reset();
    open();
  }
  const bool realtime = param<std::string>("rate") == "realtime";
  const std::int64_t startNs = bag_->firstNs() + static_cast<std::int64_t>(param<double>("start") * 1e9);
  auto takeInstant = [&] {
    const std::int64_t t = bag_->nextTimeNs();
    if (realtime) {
      const std::int64_t due = wall0Ns_ + (t - startNs);
      while (steadyClockNs() < due && !ctx.cancelled())
        std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<std::int64_t>(due - steadyClockNs(), 20'000'000)));
    }
    // Headerless messages (std_msgs) recorded at the same instant as stamped ones of this block
    // take their stamp: a source stamps all its outputs of a pass alike.
    std::vector<std::size_t> headerless;
    Stamp instant;
    while (!bag_->atEnd() && bag_->nextTimeNs() == t) {
      const std::string& topic = bag_->nextTopic();
      std::size_t k = 0;
      while (k < ports_.size() && ports_[k].topic != topic) ++k;
      if (k == ports_.size()) {  // the view holds only the played topics; skip anything else
        bag_->next();
        continue;
      }
      Port& port = ports_[k];
      // A frame whose value no one holds any more (the net has moved on) lends its buffer to the
      // next one: a replay allocates no image per pass.
      cv::Mat spare;
      if (port.last.is<cv::Mat>()) {
        auto sp = port.last.shared<cv::Mat>();
        if (sp.use_count() == 2 && sp->u && sp->u->refcount == 1) {
          spare = *sp;
          sp.reset();
          port.last = Value();
        }
      }
      ros1::Message m = bag_->next(spare.empty() ? nullptr : &spare);
      spare.release();
      const bool header = ros1::hasHeader(m.kind);
      port.last = ros1::toValue(std::move(m));
      if (!header)
        headerless.push_back(k);
      else if (port.last.stamp().valid() && (!instant.valid() || port.last.stamp().ns > instant.ns))
        instant = port.last.stamp();
    }
    if (instant.valid())
      for (std::size_t k : headerless) ports_[k].last.setStamp(instant);
  };
  try {
    takeInstant();
    // The first pass waits until every topic has a value.
    while (!bag_->atEnd() && std::any_of(ports_.begin(), ports_.end(), [](const Port& p) { return p.last.empty(); }))
      takeInstant();
  } catch (const std::exception& e) {
    const std::string path = resolvePath(baseDir(), param<std::string>("file"));
    reset();
    throw Error(unreadable(path, e.what()));
  }
  for (std::size_t k = 0; k < ports_.size(); ++k) {
    if (ports_[k].last.empty()) throw Error("topic '" + ports_[k].topic + "' has no message in the part played");
    ctx.setOutput(static_cast<int>(k), ports_[k].last);
  }
  if (bag_->atEnd() && !param<bool>("loop")) ctx.endOfStream();
}

}  // namespace inet::bag
