#include "logicnet/Threads.h"

#include <algorithm>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace inet {

bool lowerThisThreadPriority(int niceness) {
#if defined(__linux__)
  // On Linux the niceness belongs to each thread: PRIO_PROCESS with a thread id sets that
  // thread's alone.
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  errno = 0;
  const int now = getpriority(PRIO_PROCESS, tid);
  if (errno != 0) return false;
  const int want = std::clamp(niceness, 0, 19);
  if (now >= want) return true;
  return setpriority(PRIO_PROCESS, tid, want) == 0;
#else
  (void)niceness;
  return false;
#endif
}

}  // namespace inet
