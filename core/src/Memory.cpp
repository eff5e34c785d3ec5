#include "logicnet/Memory.h"

#include <sys/resource.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>  // defines __GLIBC__ on glibc systems
#include <cstring>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace inet {

bool keepFreedMemory() {
#if defined(__GLIBC__)
  // 32 MiB is glibc's largest mmap threshold on 64-bit systems (HEAP_MAX_SIZE / 2). Setting the
  // thresholds also stops glibc from moving them on its own.
  bool ok = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  ok = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1 && ok;
  return ok;
#else
  return false;
#endif
}

namespace {
std::atomic<std::size_t> g_memoryLimit{0};
}

bool limitMemory(std::size_t bytes, std::string* why) {
  rlimit r{};
  if (::getrlimit(RLIMIT_AS, &r) != 0) {
    if (why) *why = std::strerror(errno);
    return false;
  }
  r.rlim_cur = static_cast<rlim_t>(bytes);
  if (r.rlim_max != RLIM_INFINITY && r.rlim_cur > r.rlim_max) r.rlim_cur = r.rlim_max;
  if (::setrlimit(RLIMIT_AS, &r) != 0) {
    if (why) *why = std::strerror(errno);
    return false;
  }
  g_memoryLimit.store(static_cast<std::size_t>(r.rlim_cur));
  return true;
}

std::size_t memoryLimit() { return g_memoryLimit.load(); }

}  // namespace inet
