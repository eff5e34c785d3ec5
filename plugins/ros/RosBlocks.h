#pragma once
// ROS 1 topics as blocks: subscribers are stream sources (a pass per message), publishers take
// any value that has a message, and tf2 transforms are looked up and broadcast. The process's
// node starts with the first of them (RosNode.h).

#include <memory>
#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::ros1 {
class Subscription;
class Publication;
}  // namespace inet::ros1

namespace inet::ros {

class Subscribe : public Block {
  static constexpr Out kValue{0, "value"}, kFrame{1, "frame"}, kDropped{2, "dropped"};

 public:
  static BlockInfo describe();
  Subscribe();
  ~Subscribe() override;
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
  /// Unsubscribes: the next pass subscribes again, with no message left from before.
  void reset() override;

 private:
  void paramChanged(std::string_view name) override;
  std::vector<PortSpec> outs_;
  std::unique_ptr<ros1::Subscription> sub_;
  Value last_;  ///< the previous image: a frame from the wire is read into it when no one holds it
};

/// Several topics, a pass per set of messages whose stamps agree (exactly, or within 'slop').
class SubscribeSync : public Block {
  static constexpr Out kDropped{0, "dropped"};  ///< then one output per topic

 public:
  static BlockInfo describe();
  SubscribeSync();
  ~SubscribeSync() override;
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
  void reset() override;

 private:
  void paramChanged(std::string_view name) override;
  void configure(const std::string& topics, const std::string& types);
  bool match(std::vector<Value>& set);
  struct Topic {
    std::string port, name;
    int kind = 0;  ///< ros1::Kind
    std::unique_ptr<ros1::Subscription> sub;
    std::vector<Value> waiting;  ///< converted messages, oldest first
  };
  std::vector<PortSpec> outs_;
  std::vector<Topic> topics_;
  std::string problem_;
  std::int64_t dropped_ = 0;
};

class Publish : public Block {
  static constexpr In kIn{0, "value"};
  static constexpr Out kPublished{0, "published"}, kSubscribers{1, "subscribers"};

 public:
  static BlockInfo describe();
  Publish();
  ~Publish() override;
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
  /// Unadvertises: the next pass advertises again.
  void reset() override;

 private:
  void paramChanged(std::string_view name) override;
  std::unique_ptr<ros1::Publication> pub_;
  std::int64_t published_ = 0;
};

class LookupTransform : public Block {
  static constexpr In kAt{0, "at"};
  static constexpr Out kPose{0, "pose"};

 public:
  static BlockInfo describe();
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
};

class PublishTransform : public Block {
  static constexpr In kPose{0, "pose"};
  static constexpr Out kOut{0, "pose"};

 public:
  static BlockInfo describe();
  void validate(std::vector<std::string>& problems) const override;
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::ros
