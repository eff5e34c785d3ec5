#pragma once
// A net as the work of a ROS node: its Net/Input blocks subscribe to the topics of their names,
// its Net/Output blocks publish on theirs, the parameters of its blocks live on the parameter
// server (NAMESPACE/BLOCK/PARAM) and are taken from there before every pass, and the blocks'
// times and failures go to /diagnostics. inet-ros runs one in a process of its own; the
// nodelet imagenets/NetNodelet runs one in a nodelet manager, beside other nets.
// This header includes no ROS and no project header: NetNode.cpp is C++20, the nodelet C++17.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "RosNode.h"

namespace inet::ros1 {

struct NetNodeOptions {
  std::string net;                 ///< the .inet file
  std::vector<std::string> sets;   ///< NAME.PARAM=VALUE, before the start
  bool latest = false;             ///< inputs take the newest message, not every one
  int queue = 100;                 ///< messages an input keeps waiting, an output for a slow subscriber
  int waitSubscribers = 0;         ///< the first message of each output waits for this many
  int threads = 0;                 ///< worker threads (0: one per core)
  double timeout = 0;              ///< an input with no message for this long ends the run (0: never)
  double rate = 0;                 ///< at most this many passes a second (0: no limit)
  std::uint64_t frames = 0;        ///< end after this many passes (0: until stopped)
  std::string paramNamespace = "~";  ///< where BLOCK/PARAM live: "~" (the node's), or "/name"
  /// A topic name as the node resolves it (remappings applied); empty: the process node's.
  std::function<std::string(const std::string&)> resolve;
  std::string name;                ///< for diagnostics; empty: the node's name
};

/// Why a net could not start: `code` 2 (the net, a parameter) or 3 (the master).
struct NetNodeError : std::runtime_error {
  NetNodeError(int c, const std::string& what) : std::runtime_error(what), code(c) {}
  int code;
};

class INET_ROS_API NetNode {
 public:
  /// Loads the net, applies the parameters (the server's win over the net's), subscribes and
  /// advertises. Throws NetNodeError.
  explicit NetNode(const NetNodeOptions& options);
  ~NetNode();
  NetNode(const NetNode&) = delete;
  NetNode& operator=(const NetNode&) = delete;
  /// Pass after pass until `stop` is set, the node is asked to end, `frames` are done or an
  /// input timed out (then 3 is returned; else 0). A net without inputs or stream sources runs
  /// once, then waits for the end.
  int run(const std::atomic<bool>& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace inet::ros1
