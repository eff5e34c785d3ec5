#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <mutex>
#include <opencv2/core.hpp>
#include <set>
#include <thread>
#include <vector>

#include "logicnet/OpenCvThreads.h"

// (Each test runs in a process of its own: the backend is process-wide.)

// OpenCV's parallel loops run in the arena of the thread that calls them: a loop called from an
// arena of one thread more than the machine has cores (which OpenCV's own arena never has) sees
// that arena, covers its range once, and uses its threads.
TEST(OpenCvThreads, LoopsRunInTheCallersArenaAndCoverTheirRangeOnce) {
  ASSERT_TRUE(inet::shareOpenCvThreads());
  const int n = static_cast<int>(std::thread::hardware_concurrency()) + 1;
  tbb::task_arena arena(n);
  std::vector<std::atomic<int>> hits(1000);
  std::atomic<int> wrongArena{0};
  std::mutex m;
  std::set<int> slots;
  arena.execute([&] {
    cv::parallel_for_(cv::Range(0, 1000), [&](const cv::Range& r) {
      if (tbb::this_task_arena::max_concurrency() != n) ++wrongArena;
      {
        std::lock_guard lock(m);
        slots.insert(tbb::this_task_arena::current_thread_index());
      }
      for (int i = r.start; i < r.end; ++i) ++hits[static_cast<std::size_t>(i)];
    });
  });
  for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
  EXPECT_EQ(wrongArena.load(), 0) << "the loop ran outside the caller's arena";
  for (int s : slots) EXPECT_LT(s, n) << "a thread that is not one of the arena's";
}

// cv::setNumThreads(1) still makes OpenCV's loops serial: one call over the whole range.
TEST(OpenCvThreads, OneThreadMakesLoopsSerial) {
  ASSERT_TRUE(inet::shareOpenCvThreads());
  const int before = cv::getNumThreads();
  cv::setNumThreads(1);
  int calls = 0;
  cv::parallel_for_(cv::Range(0, 1000), [&](const cv::Range& r) {
    ++calls;
    EXPECT_EQ(r.start, 0);
    EXPECT_EQ(r.end, 1000);
  });
  EXPECT_EQ(calls, 1);
  cv::setNumThreads(before);
}
