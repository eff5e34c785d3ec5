// imagenets/NetNodelet: a net run in a nodelet manager (NetNode.h), beside other nodelets: nets
// of one manager pass images to each other without copying them (ImageValue in
// ../ros1/Convert.h). Its private parameters: ~net (the .inet file, required), ~latest,
// ~queue, ~wait_subscribers, ~frames, ~rate, ~timeout and ~threads as inet-ros's options;
// the block parameters live beside them (~BLOCK/PARAM). Topic names are resolved with the
// nodelet's remappings. C++17, like every file that includes ROS (../ros1/Convert.h).

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <thread>

#include "NetNode.h"

namespace inet::ros1 {

class NetNodelet : public nodelet::Nodelet {
 public:
  ~NetNodelet() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& p = getPrivateNodeHandle();
    NetNodeOptions o;
    if (!p.getParam("net", o.net) || o.net.empty()) {
      NODELET_ERROR("parameter %s/net names no net (.inet file): nothing runs", p.getNamespace().c_str());
      return;
    }
    p.param("latest", o.latest, false);
    p.param("queue", o.queue, 100);
    p.param("wait_subscribers", o.waitSubscribers, 0);
    p.param("threads", o.threads, 0);
    p.param("timeout", o.timeout, 0.0);
    p.param("rate", o.rate, 0.0);
    int frames = 0;
    p.param("frames", frames, 0);
    o.frames = static_cast<std::uint64_t>(std::max(frames, 0));
    o.paramNamespace = p.getNamespace();
    o.name = getName();
    ros::NodeHandle n = getNodeHandle();
    o.resolve = [n](const std::string& topic) { return n.resolveName(topic); };
    // onInit must return at once: the net starts and runs on a thread of its own.
    thread_ = std::thread([this, o] {
      try {
        NetNode net(o);
        net.run(stop_);
      } catch (const std::exception& e) {
        NODELET_ERROR("%s: %s", o.net.c_str(), e.what());
      }
    });
  }

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace inet::ros1

PLUGINLIB_EXPORT_CLASS(inet::ros1::NetNodelet, nodelet::Nodelet)
