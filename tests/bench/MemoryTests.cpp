// Allocation counts and resident-set growth, asserted (they do not depend on the machine's speed).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <new>

#include <sys/resource.h>

#include <thread>

#include "logicnet/Executor.h"
#include "logicnet/Memory.h"
#include "logicnet/Net.h"
#include "logicnet/PluginManager.h"

namespace {
std::atomic<long> g_allocs{0};
}

void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace inet;

namespace {
long residentKiB() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, rss = 0;
  in >> pages >> rss;
  return rss * 4;  // 4 KiB pages
}
}  // namespace

TEST(Memory, ARunAllocatesNothingPerBlock) {
  for (int threads : {1, 2}) {
    const int n = 10000;
    Net net;
    int prev = net.addBlock("Test/Constant", "src");
    for (int i = 1; i < n; ++i) {
      int b = net.addBlock("Test/Pass");
      ASSERT_EQ(net.connect({prev, i == 1 ? "value" : "out", b, "in"}), "");
      prev = b;
    }
    RunOptions o;
    o.incremental = false;
    o.threads = threads;
    Executor ex(net, o);
    ASSERT_EQ(ex.run().status, RunStatus::Done);  // compiles the plan
    long before = g_allocs.load();
    RunResult r = ex.run();
    long during = g_allocs.load() - before;
    ASSERT_EQ(r.status, RunStatus::Done);
    ASSERT_EQ(r.blocksRun, n);
    // The source's double is the only block output that needs memory; the rest is per run.
    EXPECT_LT(during, 20) << during << " allocations for " << n << " blocks, threads " << threads;
  }
}

TEST(Memory, AThousandPassesOfAStreamHoldTheResidentSetFlat) {
  Net net;
  int src = net.addBlock("Test/Frames", "frames");
  int thr = net.addBlock("Segmentation/Threshold", "t");
  int blur = net.addBlock("Filter/GaussianBlur", "blur");
  ASSERT_EQ(net.connect({src, "image", thr, "image"}), "");
  ASSERT_EQ(net.connect({thr, "image", blur, "image"}), "");
  Executor ex(net, {});
  long warm = 0;
  for (int pass = 0; pass < 1000; ++pass) {
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    if (pass == 99) warm = residentKiB();
  }
  long end = residentKiB();
  EXPECT_LE(end, warm * 105 / 100) << "resident set grew from " << warm << " KiB to " << end << " KiB";
  std::cout << "resident set after 100 passes " << warm << " KiB, after 1000 passes " << end << " KiB\n";
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  PluginManager::loadGlobalOnce();
  return RUN_ALL_TESTS();
}

namespace {
long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}
/// On a thread of its own (as a block on an executor thread): an 8 MiB buffer is written and
/// freed, then another one of the same size is written; returns the page faults of the second.
long faultsOfTheSecondBuffer() {
  long faults = 0;
  std::thread t([&] {
    const std::size_t n = 8u << 20;
    // volatile: the compiler must not drop the writes to memory that is freed afterwards
    volatile char* a = static_cast<volatile char*>(std::malloc(n));
    for (std::size_t i = 0; i < n; i += 4096) a[i] = 1;
    std::free(const_cast<char*>(a));
    long before = minorFaults();
    volatile char* b = static_cast<volatile char*>(std::malloc(n));
    for (std::size_t i = 0; i < n; i += 4096) b[i] = 2;
    faults = minorFaults() - before;
    std::free(const_cast<char*>(b));
  });
  t.join();
  return faults;
}
}  // namespace

// With keepFreedMemory() a buffer freed on a thread is reused there: the next one of the same
// size costs no fresh pages (2048 page faults of some 10 us each on a virtual machine otherwise).
TEST(Memory, KeepFreedMemoryReusesFreedBuffersWithoutPageFaults) {
  const long before = faultsOfTheSecondBuffer();
  std::cout << "page faults of a second 8 MiB buffer with the allocator's defaults: " << before << "\n";
  ASSERT_TRUE(inet::keepFreedMemory());
  faultsOfTheSecondBuffer();  // the thread's heap grows to its size once
  const long after = faultsOfTheSecondBuffer();
  std::cout << "with keepFreedMemory(): " << after << "\n";
  EXPECT_LT(after, 64) << "the freed buffer was not reused";
}
