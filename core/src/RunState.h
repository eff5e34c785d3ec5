#pragma once
// Internal: what a ProcessContext needs to know about the run it belongs to.
#include <atomic>
#include <cstdint>

#include "logicnet/Events.h"

namespace inet {

struct RunState {
  std::atomic<bool>* cancel = nullptr;
  std::atomic<bool> endOfStream{false};
  std::uint64_t pass = 0;
  EventLog* log = nullptr;
};

}  // namespace inet
