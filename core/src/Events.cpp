#include "logicnet/Events.h"

#include <algorithm>

namespace inet {

const char* toString(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}

const char* toString(BlockStatus s) {
  switch (s) {
    case BlockStatus::Idle: return "idle";
    case BlockStatus::Running: return "running";
    case BlockStatus::Done: return "done";
    case BlockStatus::Cached: return "cached";
    case BlockStatus::Failed: return "failed";
    case BlockStatus::Skipped: return "skipped";
    case BlockStatus::Cancelled: return "cancelled";
    case BlockStatus::Off: return "off";
  }
  return "?";
}

void EventLog::add(LogLevel level, int blockId, std::string blockName, std::string text) {
  Event e{std::chrono::system_clock::now(), level, blockId, std::move(blockName), std::move(text)};
  std::lock_guard lock(mutex_);
  for (auto& [id, l] : listeners_) l(e);
  events_.push_back(std::move(e));
  if (capacity_ && events_.size() > capacity_)
    events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(events_.size() - capacity_));
}

std::vector<Event> EventLog::events() const {
  std::lock_guard lock(mutex_);
  return events_;
}

std::size_t EventLog::size() const {
  std::lock_guard lock(mutex_);
  return events_.size();
}

void EventLog::clear() {
  std::lock_guard lock(mutex_);
  events_.clear();
}

int EventLog::subscribe(Listener l) {
  std::lock_guard lock(mutex_);
  listeners_.emplace_back(nextId_, std::move(l));
  return nextId_++;
}

void EventLog::unsubscribe(int id) {
  std::lock_guard lock(mutex_);
  listeners_.erase(std::remove_if(listeners_.begin(), listeners_.end(), [&](auto& p) { return p.first == id; }),
                   listeners_.end());
}

void EventLog::setCapacity(std::size_t n) {
  std::lock_guard lock(mutex_);
  capacity_ = n;
}

}  // namespace inet
