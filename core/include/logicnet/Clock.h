#pragma once
// The two clocks stream and hardware blocks read, as nanoseconds.

#include <chrono>
#include <cstdint>

namespace inet {

/// Now by the system clock, in nanoseconds from the Unix epoch: the stamp of a live capture.
inline std::int64_t wallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// Now by the monotonic clock, in nanoseconds: for time-outs, paces and durations.
inline std::int64_t steadyClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace inet
