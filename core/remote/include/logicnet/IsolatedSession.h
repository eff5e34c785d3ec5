#pragma once
// A session whose net runs in an engine process of its own: what a robot application links to
// run a net that a crashing block cannot take down with it (logicnet/Session.h runs it in the
// application's own process).

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/ChildEngine.h"
#include "logicnet/Value.h"

namespace inet::remote {

struct IsolatedSessionOptions {
  ChildEngineOptions engine = {};
  /// "block.port": their values come with each pass's report (IsolatedPass::values).
  std::vector<std::string> ports = {};
};

/// The net in an engine process, pass by pass. A pass whose block crashes, hangs past the time
/// limit or exhausts the memory limit ends that process: the pass is reported as "crashed"
/// (the block and the reason in IsolatedPass::crash), and the next pass runs in a new engine
/// process that has the net, every parameter set and every input fed through this object (a
/// stream source starts again there: a camera gives its next frame, a video starts over).
///
///   inet::remote::IsolatedSession s("nets/gray-threshold.inet", {.engine = {.memoryLimitMiB = 2048}});
///   s.set("threshold.value", "97");
///   inet::remote::IsolatedPass p = s.run();   // p.status: "done", "failed", ... or "crashed"
///   if (p.status == "done") cv::Mat mask = s.output("threshold.image").get<cv::Mat>();
///
/// Thread-safety: cancel() from any thread; everything else from one thread.
class IsolatedSession {
 public:
  /// Starts an engine process and gives it the net; throws inet::Error (LoadError for a net
  /// that does not load, with the file's name) when either fails.
  explicit IsolatedSession(const std::string& netFile, IsolatedSessionOptions options = {});
  /// The net as .inet text; `netFile` is where it is (its folder resolves relative paths).
  IsolatedSession(const std::string& netText, const std::string& netFile, IsolatedSessionOptions options);
  ~IsolatedSession();
  IsolatedSession(const IsolatedSession&) = delete;
  IsolatedSession& operator=(const IsolatedSession&) = delete;

  /// Sets "block.param" from text, checked by the engine as Session::set() checks it (throws
  /// RemoteError with its message, the value as it was). Kept for the engines started later.
  void set(std::string_view blockDotParam, std::string_view value);
  /// Feeds `value` into the Net/Input block named `input`, for the next pass and those after.
  void setInput(std::string_view input, const Value& value);
  /// One pass; its report, or "crashed" with what ended the engine.
  IsolatedPass run();
  /// Ends the pass going on (it reports "cancelled"). From any thread.
  void cancel();
  /// The value at "block.port" after the last pass ("sub/inner.port" inside a sub-net); empty
  /// after a crashed pass. Throws RemoteError for a name that names nothing.
  Value output(std::string_view blockDotPort);
  /// Problems that keep the net from running, as the engine found them when it got the net
  /// ("block: text"); empty when it can run.
  const std::vector<std::string>& problems() const;
  /// Passes run and crashed so far (the engines restarted).
  std::uint64_t passes() const;
  std::uint64_t crashes() const;
  /// The engine process now (0 after a crash, until the next pass starts another).
  int enginePid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inet::remote
