#pragma once
// IO/Record and IO/Replay: values to and from ROS 1 bag files, written and read with rosbag's
// own storage library, so rosbag, rqt_bag and the other bag tools open them.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::ros1 {
class Writer;
class Reader;
}  // namespace inet::ros1

namespace inet::bag {

class Record : public Block {
  static constexpr InGroup kIn{0, "inputs"};
  static constexpr Out kMessages{0, "messages"}, kFile{1, "file"};

 public:
  static BlockInfo describe();
  Record();
  ~Record() override;
  void process(ProcessContext& ctx) override;
  /// Closes the bag (its index is written): the recording is complete.
  void reset() override;

 private:
  void paramChanged(std::string_view name) override;
  std::unique_ptr<ros1::Writer> bag_;
  std::string path_;
  std::int64_t messages_ = 0;
  std::int64_t lastFlushNs_ = 0;
  std::vector<std::string> warned_;  ///< inputs whose type has no message (said once)
};

class Replay : public Block {
 public:
  static BlockInfo describe();
  Replay();
  ~Replay() override;
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
  /// Back to the start of the bag.
  void reset() override;

 private:
  void paramChanged(std::string_view name) override;
  void configure();
  void open();

  struct Port {
    std::string topic;
    Value last;
  };
  std::vector<PortSpec> outs_;
  std::vector<Port> ports_;
  std::string problem_;
  std::unique_ptr<ros1::Reader> bag_;
  std::int64_t wall0Ns_ = 0;
};

}  // namespace inet::bag
