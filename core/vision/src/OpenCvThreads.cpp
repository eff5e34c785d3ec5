#include "logicnet/OpenCvThreads.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/core/parallel/parallel_backend.hpp>

namespace inet {

namespace {

// cv::parallel_for_ as tbb::parallel_for in the caller's arena (oneTBB's default arena for a
// thread that is in none).
class CallerArenaBackend : public cv::parallel::ParallelForAPI {
 public:
  void parallel_for(int tasks, FN_parallel_for_body_cb_t body, void* data) override {
    // Isolated: while it waits for the loop, the calling thread takes only the loop's own
    // pieces, never another block of the net (which would hold this block until it ended).
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, tasks),
                        [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end(), data); });
    });
  }
  int getThreadNum() const override { return std::max(0, tbb::this_task_arena::current_thread_index()); }
  int getNumThreads() const override {
    const int here = tbb::this_task_arena::max_concurrency();
    return threads_ > 0 ? std::min(threads_, here) : here;
  }
  int setNumThreads(int n) override {
    const int old = threads_;
    threads_ = n;
    return old;
  }
  const char* getName() const override { return "imagenets-caller-arena"; }

 private:
  int threads_ = 0;  // 0: as many as the calling arena has
};

}  // namespace

bool shareOpenCvThreads() {
  try {
    cv::parallel::setParallelForBackend(std::make_shared<CallerArenaBackend>());
    return true;
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace inet
