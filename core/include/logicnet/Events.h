#pragma once
// The event log and the execution observer.

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace inet {

class Block;

enum class LogLevel { Debug, Info, Warning, Error };
const char* toString(LogLevel level);

/// One entry of the event log. blockId is -1 for messages about the whole net.
struct Event {
  std::chrono::system_clock::time_point time;
  LogLevel level = LogLevel::Info;
  int blockId = -1;
  std::string blockName;
  std::string text;
};

/// A thread-safe log of events. Listeners are called on the thread that adds the event and
/// must not call back into the log.
///
///   EventLog log;
///   log.subscribe([](const Event& e) { std::cerr << e.text << '\n'; });
class EventLog {
 public:
  using Listener = std::function<void(const Event&)>;

  void add(LogLevel level, int blockId, std::string blockName, std::string text);
  std::vector<Event> events() const;
  std::size_t size() const;
  void clear();
  int subscribe(Listener l);
  void unsubscribe(int id);
  /// Keeps at most this many events (oldest dropped); 0 means no limit. Default 100000.
  void setCapacity(std::size_t n);

 private:
  mutable std::mutex mutex_;
  std::vector<Event> events_;
  std::vector<std::pair<int, Listener>> listeners_;
  int nextId_ = 1;
  std::size_t capacity_ = 100000;
};

/// How a block's last execution ended.
enum class BlockStatus {
  Idle,       ///< not run yet
  Running,
  Done,
  Cached,     ///< not dirty: its previous outputs were reused
  Failed,     ///< process() threw
  Skipped,    ///< an input came from a failed or skipped block, or it had nothing this pass
  Cancelled,  ///< the run was cancelled before it ran
  Off,        ///< designer-only block in a headless run or in a sub-net, or ignored part of a sub-net
};
const char* toString(BlockStatus s);

/// Notified by the executor from worker threads; implementations must be thread-safe and
/// cheap. Used by the Designer for badges and by inet-run for --profile.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  virtual void blockStarted(const Block& /*block*/) {}
  virtual void blockFinished(const Block& /*block*/, BlockStatus /*status*/,
                             std::chrono::nanoseconds /*duration*/) {}
  /// After each evaluated feedback iteration.
  virtual void feedbackIteration(const Block& /*block*/, int /*iteration*/,
                                 const std::vector<double>& /*params*/, double /*criterion*/) {}
};

}  // namespace inet
