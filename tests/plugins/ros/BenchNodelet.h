#pragma once
// Nodelets loaded into the benchmark's own process, as a nodelet manager loads them
// (nodelet::Loader). No ROS header here: BenchNodelet.cpp is C++17, the benchmark C++20.

#include <map>
#include <memory>
#include <string>

namespace inet::bench {

class InProcessNodelets {
 public:
  InProcessNodelets();
  ~InProcessNodelets();
  /// Loads nodelet `type` as `name` with its private parameters (text values) and remappings;
  /// false when the loader refuses it.
  bool load(const std::string& name, const std::string& type, const std::map<std::string, std::string>& params,
            const std::map<std::string, std::string>& remappings);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace inet::bench
