#pragma once

#include <cstddef>
#include <string>
// Process-wide memory settings for programs that run nets again and again (video, cameras,
// benchmarks, feedback loops).

namespace inet {

/// Makes the C library's allocator keep freed memory for reuse instead of returning it to the
/// system. With the default settings of glibc, a large buffer (an image, a point cloud) freed
/// on one of the executor's threads is often given back to the system, and the next pass gets
/// fresh pages, which the kernel must fault in one by one (some 10 us per 4 KiB page on a
/// virtual machine: 14 ms for a 5.8 MB cloud). With this setting buffers up to 32 MiB come from
/// the allocator's own heaps and freed memory up to 1 GiB stays there. The cost: a process keeps
/// the memory of its largest pass. Call it once, early in main(), before threads start;
/// inet-run and the Designer do. Returns false where the allocator offers no such setting.
bool keepFreedMemory();

/// Limits the process's address space to `bytes` (setrlimit RLIMIT_AS): an allocation beyond it
/// fails, so a block that exhausts the memory fails with "ran out of memory (the memory limit of
/// N MiB)" instead of taking the machine's memory. inet-run --memory-limit and the Designer's
/// engine process use it. Returns false with the reason in `why` when the system refuses.
bool limitMemory(std::size_t bytes, std::string* why = nullptr);
/// The limit set by limitMemory(), 0 when none was.
std::size_t memoryLimit();

}  // namespace inet
