#pragma once
// An engine in a process of its own (an isolated engine): inet-run serving its net on a private
// Unix socket, which this process drives through the engine service (logicnet/RemoteClient.h).
// A block that crashes, hangs past a time limit or exhausts a memory limit takes that process
// down, not this one; what ended it is told here, with the block that did it.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "logicnet/Value.h"

namespace inet::remote {

struct ChildEngineOptions {
  /// The engine program. Empty: $INET_ENGINE_PROGRAM, else inet-run beside this program, else
  /// inet-run on the PATH.
  std::string program = {};
  /// The engine's memory limit in MiB (inet-run --memory-limit); 0: none.
  std::size_t memoryLimitMiB = 0;
  /// A block that runs longer ends the engine (inet-run --block-time-limit); zero: no limit.
  std::chrono::milliseconds blockTimeLimit{0};
  /// Worker threads of the engine (0: one per core).
  int threads = 0;
  /// How long start() waits for the engine to serve.
  std::chrono::milliseconds startTimeout{20000};
  /// Shared memory for raw images from the engine to its owner (a memfd of this many bytes,
  /// inherited by the engine); 0: images go through the socket.
  std::size_t sharedMemoryBytes = 16u << 20;
};

/// How an engine process ended without being asked to.
struct EngineExit {
  enum class Kind {
    Crashed,  ///< a fatal signal (signal, and the block that caught it when one did)
    Hung,     ///< a block ran past the time limit (block)
    OutOfMemory,  ///< a block exhausted the memory limit (block)
    Exited,   ///< it ended by itself (exitCode), or was killed from outside (signal)
  };
  Kind kind = Kind::Exited;
  int signal = 0, exitCode = 0;
  std::string block, blockType;  ///< the block that crashed or hung; empty when none was named
  std::string reason;            ///< "SIGSEGV (invalid memory access)", "ran past the time limit of 5 s"
  std::vector<std::string> lastLines;  ///< what the engine wrote last
  /// In words: "block 'boom' (Test/Crash) crashed: SIGSEGV (invalid memory access)".
  std::string text() const;
};

/// Reads one of the crash report's lines (logicnet/CrashReport.h) into `exit`: the block, its
/// type and the reason. False when `line` is not one.
bool parseCrashLine(const std::string& line, EngineExit& exit);

/// An engine process, started and restarted on demand. Its standard input is a pipe held by
/// this object (inet-run --end-with-stdin), so the engine ends with its parent however the
/// parent ends. Thread-safe.
///
///   inet::remote::ChildEngine engine({.memoryLimitMiB = 4096});
///   engine.setExitHandler([](const inet::remote::EngineExit& e) { warn(e.text()); });
///   engine.start();
///   inet::remote::Client client(engine.address());
///   client.replaceNet(text, "net.inet", "/abs/path/net.inet");
class ChildEngine {
 public:
  explicit ChildEngine(ChildEngineOptions options = {});
  /// Ends the engine (stop()).
  ~ChildEngine();
  ChildEngine(const ChildEngine&) = delete;
  ChildEngine& operator=(const ChildEngine&) = delete;

  /// Starts the engine process (an empty net, idle) and waits until it serves. Ends the one
  /// running first. Throws inet::Error with the engine's own words when it does not start.
  void start();
  /// Ends the engine: its standard input is closed (it stops as SIGINT does), SIGKILL after 2 s.
  /// The exit handler is not called.
  void stop();
  bool isRunning() const;
  /// The engine's process id, 0 when none runs.
  int pid() const;
  /// "unix:/run/user/1000/imagenets-engine-XXXXXX/engine.sock"; empty before start().
  std::string address() const;
  /// The options it was made with.
  const ChildEngineOptions& options() const;
  /// The program it starts (options().program, or the one found).
  std::string program() const;
  /// The shared memory file of the engine running now (for ClientOptions::sharedMemoryFd), -1
  /// when it has none. Valid until the next start() or stop().
  int sharedMemoryFd() const;

  /// Called once when the engine process ends without stop(), on a thread of this object's own:
  /// copy what you need and return (do not call start() or stop() from it).
  void setExitHandler(std::function<void(const EngineExit&)> handler);
  /// The engine's output lines other than the crash report's, on the same thread.
  void setOutputHandler(std::function<void(const std::string& line)> handler);

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// --- A whole run in an engine process (inet-run --isolate) --------------------------------

/// One pass of an isolated run, as the engine reported it, or the crash that ended it.
struct IsolatedPass {
  std::uint64_t pass = 0;  ///< from 0, counted by the owner (engines that crashed included)
  std::string status;      ///< "done", "failed", "cancelled", "invalid"; "crashed" when the engine went
  bool endOfStream = false;
  std::vector<std::string> failures, problems;  ///< "block: text"
  std::vector<std::pair<std::string, Value>> values;  ///< the ports asked for, as they came
  std::optional<EngineExit> crash;
  std::string crashText;  ///< crash->text(), for programs that load this library at run time
};

struct IsolatedRunOptions {
  ChildEngineOptions engine;
  std::string netText;   ///< the net, as .inet text
  std::string netFile;   ///< where it is (its folder resolves relative paths)
  std::vector<std::string> ports;  ///< "block.port": their values after each pass
  long frames = -1;      ///< passes; -1: until the end of the stream, or one without a stream
  bool stream = false;   ///< the net has a stream source
  int maxCrashesInARow = 3;        ///< then the run gives up
  const std::atomic<bool>* cancel = nullptr;
  /// After each pass (and each crash); false ends the run.
  std::function<bool(const IsolatedPass&)> afterPass;
};

struct IsolatedRunSummary {
  std::uint64_t passes = 0, crashes = 0, failed = 0;
  bool gaveUp = false, cancelled = false;
  std::string invalid;  ///< why the net cannot run (its problems), when it cannot
};

/// Runs the net in an engine process, pass by pass: a pass that crashes it (or hangs past the
/// time limit) is reported as such, a new engine is started with the net, and the next pass
/// runs there (a stream source starts again with it: a camera gives its next frame, a video
/// starts over). Throws inet::Error when the engine does not start or refuses the net.
IsolatedRunSummary runIsolated(const IsolatedRunOptions& options);

}  // namespace inet::remote

/// runIsolated() for programs that load the library only when they need it (inet-run
/// --isolate): false with the reason in `error` when it throws.
extern "C" bool inet_remote_run_isolated(const inet::remote::IsolatedRunOptions* options,
                                         inet::remote::IsolatedRunSummary* summary, std::string* error);
