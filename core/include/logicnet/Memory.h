#pragma once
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

}  // namespace inet
