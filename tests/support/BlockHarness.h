#pragma once
// Runs one block alone with given inputs, as GStreamer's GstHarness does for an element.
//
//   inet::test::Harness h("Segmentation/Threshold");
//   h.set("value", 97.0).input("image", gray);
//   ASSERT_TRUE(h.run()) << h.error();
//   const cv::Mat& out = h.out<cv::Mat>("image");

#include <map>
#include <memory>
#include <string>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/Types.h"

namespace inet::test {

class Harness {
 public:
  /// A net with one block of `type`, named "block". Throws Error for an unknown type.
  explicit Harness(const std::string& type, RunOptions options = {}) {
    id_ = net_.addBlock(type, "block");
    options.incremental = false;
    ex_ = std::make_unique<Executor>(net_, options);
  }

  Block& block() { return *net_.block(id_); }
  Net& net() { return net_; }

  /// Sets a parameter; throws ParamError exactly as the block refuses the value.
  Harness& set(std::string_view param, const ParamValue& v) {
    block().setParam(param, v);
    return *this;
  }
  Harness& setText(std::string_view param, std::string_view text) {
    block().setParamText(param, text);
    return *this;
  }
  /// Feeds a payload into an input, wrapped as the input port's data type (or `typeId`).
  template <class T>
  Harness& input(const std::string& port, T payload, const char* typeId = nullptr) {
    return inputValue(port, Value::make<T>(typeId ? TypeRegistry::intern(typeId) : portType(port), std::move(payload)));
  }
  Harness& inputValue(const std::string& port, Value v) {
    auto it = feeders_.find(port);
    if (it == feeders_.end()) {
      int in = net_.addBlock("Net/Input", "in_" + std::to_string(feeders_.size()));
      net_.block(in)->setParam("name", port);
      std::string why = net_.connect({in, "out", id_, port});
      if (!why.empty()) throw Error("harness: cannot feed input '" + port + "': " + why);
      it = feeders_.emplace(port, in).first;
    }
    values_[port] = std::move(v);
    return *this;
  }
  /// Runs the block once; true when it succeeded. See error() and result().
  bool run() {
    for (auto& [port, in] : feeders_) inject(in, values_[port]);
    result_ = ex_->run();
    return result_.status == RunStatus::Done;
  }
  const RunResult& result() const { return result_; }
  /// The first failure or validation problem, "" when there is none.
  std::string error() const {
    if (!result_.failures.empty()) return result_.failures.front().text;
    if (!result_.problems.empty()) return result_.problems.front().text;
    return {};
  }
  const Value& output(std::string_view port) { return block().output(port); }
  template <class T>
  const T& out(std::string_view port) {
    return output(port).get<T>();
  }
  double number(std::string_view port) {
    double d = 0;
    if (!output(port).toDouble(d)) throw Error("harness: output '" + std::string(port) + "' is not a number");
    return d;
  }

 private:
  const char* portType(const std::string& port) {
    int i = block().inputIndex(port);
    if (i < 0) throw Error("harness: " + block().type() + " has no input '" + port + "'");
    return TypeRegistry::intern(block().inputs()[static_cast<std::size_t>(i)].type);
  }
  void inject(int inputBlock, const Value& v);

  Net net_;
  int id_ = 0;
  std::unique_ptr<Executor> ex_;
  std::map<std::string, int> feeders_;
  std::map<std::string, Value> values_;
  RunResult result_;
};

}  // namespace inet::test

#include "logicnet/Session.h"  // Net/Input injection goes through the embedding API's mechanism

inline void inet::test::Harness::inject(int inputBlock, const Value& v) { injectInput(*net_.block(inputBlock), v); }
