#pragma once
// The embedding API for robot applications: load a net, set parameters, feed inputs, run,
// read outputs, cancel.

#include <memory>
#include <string>
#include <string_view>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

/// A loaded net with its executor, addressed by block names.
///
///   inet::Session s("nets/gray-threshold.inet");   // loads the plug-ins once, then the net
///   s.set("threshold.value", "97");
///   s.setInput("image", inet::Value::make<cv::Mat>(inet::type::Image, frame));  // Net/Input "image"
///   if (s.run().status == inet::RunStatus::Done)
///     cv::Mat out = s.output("threshold.image").get<cv::Mat>();
///
/// Thread-safety: cancel() may be called from any thread; everything else from one thread.
class Session {
 public:
  /// Loads the default plug-ins (once per process) and the net; throws LoadError.
  explicit Session(const std::string& netFile, RunOptions options = {});
  /// Wraps a net built in memory.
  explicit Session(std::unique_ptr<Net> net, RunOptions options = {});
  ~Session();

  Net& net() { return *net_; }
  Executor& executor() { return *executor_; }

  /// Sets "block.param" from text; throws ParamError naming block, parameter and range.
  void set(std::string_view blockDotParam, std::string_view value);
  /// Feeds a value into the net's Net/Input block whose `name` parameter is `input`.
  void setInput(std::string_view input, Value value);
  /// One pass.
  RunResult run();
  /// Pass after pass (Passes::count(n), untilEndOfStream(), untilCancelled()), telling
  /// `observer` about each: the place to feed the next frame or read the outputs.
  RunResult run(const Passes& passes, PassObserver* observer = nullptr);
  void cancel() { executor_->cancel(); }
  /// The value at "block.port" after the last run; throws Error for an unknown name.
  const Value& output(std::string_view blockDotPort) const;

 private:
  std::unique_ptr<Net> net_;
  std::unique_ptr<Executor> executor_;
};

/// Feeds `v` into a Net/Input block (the value it outputs from the next run on, until
/// replaced; an empty value clears it). Throws Error when `block` is not a Net/Input.
void injectInput(Block& netInput, Value v);

/// Splits "block.rest" at the first '.'; throws Error when there is none.
std::pair<std::string, std::string> splitBlockDot(std::string_view text);

}  // namespace inet
