#include "BenchNodelet.h"

#include <nodelet/loader.h>
#include <ros/ros.h>

namespace inet::bench {

struct InProcessNodelets::Impl {
  nodelet::Loader loader{false};  // (no services: the benchmark is the manager)
};

InProcessNodelets::InProcessNodelets() : d_(std::make_unique<Impl>()) {}
InProcessNodelets::~InProcessNodelets() = default;

bool InProcessNodelets::load(const std::string& name, const std::string& type,
                             const std::map<std::string, std::string>& params,
                             const std::map<std::string, std::string>& remappings) {
  for (const auto& [k, v] : params) ros::param::set("/" + name + "/" + k, v);
  nodelet::M_string remap(remappings.begin(), remappings.end());
  return d_->loader.load("/" + name, type, remap, nodelet::V_string());
}

}  // namespace inet::bench
