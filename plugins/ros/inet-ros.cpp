// inet-ros: runs a net as a ROS 1 node (NetNode.h): inputs and outputs as topics, block
// parameters on the parameter server under the node's private namespace (~BLOCK/PARAM),
// diagnostics. SIGINT, SIGTERM and `rosnode kill` end it.

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "NetNode.h"
#include "RosNode.h"
#include "logicnet/OpenCvThreads.h"

namespace {

using namespace inet;

// Set by SIGINT and SIGTERM; the runner reads it between passes (a lock-free atomic may be
// set in a signal handler).
std::atomic<bool> stopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void onSignal(int) { stopRequested = true; }

const char* usage =
    "Usage: inet-ros NET [options] [ROS arguments]\n"
    "Runs an ImageNets net (.inet) as a ROS 1 node.\n"
    "\n"
    "  Net/Input NAME    subscribes to topic NAME (a pass per message of the first input; the\n"
    "                    others give their latest message)\n"
    "  Net/Output NAME   publishes on topic NAME after every pass\n"
    "  ~BLOCK/PARAM      every block parameter, on the parameter server; `rosparam set` changes\n"
    "                    it from the next pass on (a value the block refuses is set back); after\n"
    "                    a master restart the node writes them to the new master; the same\n"
    "                    parameters through dynamic_reconfigure (rqt_reconfigure, dynparam)\n"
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

std::string nodeNameOf(const std::string& net) {
  std::string n = std::filesystem::path(net).stem().string(), out;
  for (char c : n) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "inet_" + out;
  return out;
}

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
  ros1::NetNodeOptions options;
  options.net = netFile;
  options.sets = sets;
  options.latest = latest;
  options.queue = queue;
  options.waitSubscribers = waitSubscribers;
  options.threads = threads;
  options.timeout = timeout;
  options.rate = rate;
  options.frames = frames;
  std::unique_ptr<ros1::NetNode> node;
  try {
    node = std::make_unique<ros1::NetNode>(options);
  } catch (const ros1::NetNodeError& e) {
    std::cerr << "inet-ros: " << e.what() << "\n";
    return e.code;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const int code = node->run(stopRequested);
  node.reset();
  ros1::Node::shutdown();
  return code;
}