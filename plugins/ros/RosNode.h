#pragma once
// The process's ROS 1 node and its topics, in the terms of ../ros1/Message.h. RosNode.cpp
// includes roscpp (C++17, see ../ros1/Convert.h); this header includes no ROS header, so the
// blocks (C++20) use it. Errors are std::runtime_error saying what went wrong; the blocks add
// the block and parameter.

#include <Eigen/Geometry>

#include <atomic>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "Message.h"

// The node is one per process: this library is shared by the plug-in and inet-ros.
#define INET_ROS_API __attribute__((visibility("default")))

namespace inet::ros1 {

/// A value on the parameter server.
using ParamValue = std::variant<bool, int, double, std::string>;

/// One entry of a diagnostic_msgs/DiagnosticArray (level: 0 OK, 1 warning, 2 error, 3 stale).
struct DiagnosticStatus {
  int level = 0;
  std::string name, message, hardwareId;
  std::vector<std::pair<std::string, std::string>> values;
};

/// The node of this process: started on first use with an anonymous name ("imagenets_..."), no
/// SIGINT handler of its own and a spinner in the background, unless the program started it
/// (inet-ros does, with its name and the command line's remappings). When the master is
/// restarted, the node registers its topics with the new one.
class INET_ROS_API Node {
 public:
  /// Starts the node as a program's own, named `name` unless the command line says otherwise:
  /// the ROS arguments of the command line (remappings FROM:=TO, __name:=, __ns:=, _param:=)
  /// are applied and taken out of argv. The program keeps its own SIGINT handler.
  static void init(int& argc, char** argv, const std::string& name);
  /// Throws when no master answers within `timeout` seconds, naming the URI asked.
  static void ensure(double timeout);
  /// False once the node was asked to end (rosnode kill, requestShutdown()).
  static bool ok();
  static void requestShutdown();
  /// Ends the node: its topics are unregistered from the master.
  static void shutdown();
  /// The parameter server; names are resolved as topics are ("~x": the node's private x).
  static void setParam(const std::string& name, const ParamValue& v);
  static bool getParam(const std::string& name, ParamValue& v);
  /// Every parameter under `ns` in one call, by name relative to it ("block/param"); false
  /// when the master cannot be asked.
  static bool getParams(const std::string& ns, std::vector<std::pair<std::string, ParamValue>>& out);
  /// Publishes the statuses on /diagnostics.
  static void publishDiagnostics(const std::vector<DiagnosticStatus>& statuses);
  /// Writes to the node's log (and /rosout): level 0 info, 1 warning, 2 error.
  static void log(int level, const std::string& text);
  /// The node's fully qualified name and the master's URI (ROS_MASTER_URI).
  static std::string name();
  static std::string masterUri();
  /// A name as the node resolves it (remappings applied): "image" -> "/ns/image".
  static std::string resolve(const std::string& topic);
  /// The type each publisher on the master says `topic` has; "" when the topic is not published.
  static std::string publishedType(const std::string& topic);
};

/// A subscriber whose messages a block takes one at a time.
class INET_ROS_API Subscription {
 public:
  /// Latest: a take gives the newest message and drops the older ones; Queue: messages are
  /// taken in order, and the oldest is dropped when `queue` are waiting.
  enum class Policy { Latest, Queue };
  Subscription(const std::string& topic, Kind kind, int queue, Policy policy);
  ~Subscription();
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  const std::string& topic() const;
  /// Waits for the next message: up to `timeout` seconds (0: no limit) or until `cancel` is
  /// set; false then. The message is converted here, in the caller's thread: one that cannot be
  /// converted throws and the next take goes on with the next message.
  bool take(Message& out, double timeout, const std::atomic<bool>* cancel, cv::Mat* reuse = nullptr);
  /// Messages dropped by the policy since the subscription started.
  std::uint64_t dropped() const;
  int publishers() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> d_;
};

/// A publisher of one message type.
class INET_ROS_API Publication {
 public:
  Publication(const std::string& topic, Kind kind, bool latch, int queue);
  ~Publication();
  Publication(const Publication&) = delete;
  Publication& operator=(const Publication&) = delete;

  const std::string& topic() const;
  Kind kind() const;
  /// Waits until at least `n` subscribers are connected, up to `timeout` seconds or until
  /// `cancel` is set; false then.
  bool waitForSubscribers(int n, double timeout, const std::atomic<bool>* cancel);
  void publish(const Message& m);
  int subscribers() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> d_;
};

/// One parameter as dynamic_reconfigure describes it: rqt_reconfigure shows it (a slider for
/// a number, a check box, a list for `choices`), dynparam and its Python client set it.
struct ReconfigureParam {
  std::string name, description;
  ParamValue value, min, max, dflt;  ///< (min and max: numbers only)
  std::vector<std::string> choices;  ///< a text parameter with a list of values
};

/// dynamic_reconfigure's protocol, served for parameters known only at run time: the service
/// NS/set_parameters and the latched topics NS/parameter_descriptions and NS/parameter_updates,
/// on a thread of its own.
class INET_ROS_API Reconfigure {
 public:
  /// `apply` gets each value a client asks for and returns false to refuse it (then it sets
  /// `value` to the one that stays); it runs on the service's thread.
  using Apply = std::function<bool(const std::string& name, ParamValue& value)>;
  Reconfigure(const std::string& ns, std::vector<ReconfigureParam> params, Apply apply);
  ~Reconfigure();
  Reconfigure(const Reconfigure&) = delete;
  Reconfigure& operator=(const Reconfigure&) = delete;
  /// Values that changed another way (rosparam set, a refusal): told to the clients.
  void update(const std::vector<std::pair<std::string, ParamValue>>& values);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

/// tf2 through the node: one buffer and listener for the process, and a broadcaster.
class INET_ROS_API Transforms {
 public:
  /// The transform that takes points of frame `source` into frame `target` at `stampNs` (0:
  /// the latest both have), waiting up to `timeout` seconds; throws with tf2's reason.
  static Eigen::Isometry3d lookup(const std::string& target, const std::string& source, std::int64_t stampNs,
                                  double timeout, const std::atomic<bool>* cancel);
  /// Broadcasts `pose` as the transform from `parent` to `child` at `stampNs` (0: now);
  /// `fixed`: on /tf_static (latched, for transforms that do not change).
  static void broadcast(const std::string& parent, const std::string& child, const Eigen::Isometry3d& pose,
                        std::int64_t stampNs, bool fixed);
};

}  // namespace inet::ros1
