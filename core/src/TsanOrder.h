#pragma once
// Internal: oneTBB is not built with ThreadSanitizer, so TSan cannot see the ordering its task
// queues give. These annotations state it: everything before a spawn (or a wait) happens before
// the spawned task (or what follows the wait). They compile to nothing in other builds.

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
namespace inet::tsan {
inline char& order() {
  static char c;
  return c;
}
inline void handOver() { __tsan_release(&order()); }
inline void takeOver() { __tsan_acquire(&order()); }
}  // namespace inet::tsan
#else
namespace inet::tsan {
inline void handOver() {}
inline void takeOver() {}
}  // namespace inet::tsan
#endif
