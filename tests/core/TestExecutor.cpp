#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <tbb/info.h>
#include <unistd.h>

#include <cerrno>
#include <functional>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>

#include "TestUtil.h"
#include "logicnet/Threads.h"

using namespace inet;
using namespace inet::test;
using namespace std::chrono_literals;

class Scheduler : public ::testing::TestWithParam<int> {
 protected:
  RunOptions opts() const {
    RunOptions o;
    o.threads = GetParam();
    return o;
  }
};

INSTANTIATE_TEST_SUITE_P(Threads, Scheduler, ::testing::Values(1, 2, 8),
                         [](const auto& p) { return "threads" + std::to_string(p.param); });

// A diamond with a long tail: every value is checked against the arithmetic done by hand.
TEST_P(Scheduler, ComputesTheRightValuesInDependencyOrder) {
  Net net;
  int c1 = net.addBlock("Test/Constant", "c1");
  int c2 = net.addBlock("Test/Constant", "c2");
  net.block(c1)->setParam("value", 2.0);
  net.block(c2)->setParam("value", 5.0);
  int s = net.addBlock("Test/Add", "s");  // 7
  link(net, c1, "value", s, "a");
  link(net, c2, "value", s, "b");
  int l = net.addBlock("Test/Add", "l");  // 7 + 1 = 8
  int r = net.addBlock("Test/Add", "r");  // 7 + 10 = 17
  net.block(l)->setParam("bias", 1.0);
  net.block(r)->setParam("bias", 10.0);
  link(net, s, "sum", l, "a");
  link(net, s, "sum", r, "a");
  int j = net.addBlock("Test/Add", "j");  // 25
  link(net, l, "sum", j, "a");
  link(net, r, "sum", j, "b");
  int prev = j;
  for (int i = 0; i < 50; ++i) {
    int n = net.addBlock("Test/Add");
    net.block(n)->setParam("bias", 1.0);
    link(net, prev, "sum", n, "a");
    prev = n;
  }
  for (int rep = 0; rep < 20; ++rep) {
    Executor ex(net, opts());
    RunResult res = ex.run();
    ASSERT_EQ(res.status, RunStatus::Done);
    EXPECT_EQ(number(*net.block(j), "sum"), 25);
    EXPECT_EQ(number(*net.block(prev), "sum"), 75);
    EXPECT_EQ(res.blocksRun, 56);
  }
}

TEST_P(Scheduler, WideFanOutAndFanInRunEveryBlockOnce) {
  Net net;
  int src = net.addBlock("Test/Constant", "src");
  net.block(src)->setParam("value", 1.0);
  std::vector<int> mids;
  for (int i = 0; i < 500; ++i) {
    int m = net.addBlock("Test/Add");
    net.block(m)->setParam("bias", static_cast<double>(i));
    link(net, src, "value", m, "a");
    mids.push_back(m);
  }
  // pairwise reduction tree
  std::vector<int> level = mids;
  while (level.size() > 1) {
    std::vector<int> next;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      int a = net.addBlock("Test/Add");
      link(net, level[i], "sum", a, "a");
      link(net, level[i + 1], "sum", a, "b");
      next.push_back(a);
    }
    if (level.size() % 2) next.push_back(level.back());
    level = next;
  }
  Executor ex(net, opts());
  for (int rep = 0; rep < 5; ++rep) {
    net.markAllDirty();
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    // sum over i of (1 + i) = 500 + 499*500/2
    EXPECT_EQ(number(*net.block(level[0]), "sum"), 500 + 499.0 * 500 / 2);
    for (int id : net.blockIds()) EXPECT_EQ(ex.runCount(id), 1);
  }
}

// The paper's Fig. 3 / Table 2: load (1) -> gray left (2), gray right (3) -> disparity (4) ->
// point cloud (5, also fed by 1). Observed waves: {1}, {2,3}, {4}, {5}.
TEST(Scheduler, Table2ExecutionWaves) {
  for (int threads : {2, 8}) {
    Net net;
    int b1 = net.addBlock("Test/Delay", "load", 1);
    int b2 = net.addBlock("Test/Delay", "grayL", 2);
    int b3 = net.addBlock("Test/Delay", "grayR", 3);
    int b4 = net.addBlock("Test/Delay", "disparity", 4);
    int b5 = net.addBlock("Test/Delay", "cloud", 5);
    // Long enough that a worker woken on a busy machine still overlaps its sibling.
    for (int id : net.blockIds()) net.block(id)->setParam("ms", std::int64_t{300});
    link(net, b1, "out", b2, "a");
    link(net, b1, "out", b3, "a");
    link(net, b2, "out", b4, "a");
    link(net, b3, "out", b4, "b");
    link(net, b4, "out", b5, "a");
    link(net, b1, "out", b5, "b");
    TraceObserver trace;
    RunOptions o;
    o.threads = threads;
    o.observer = &trace;
    Executor ex(net, o);
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    std::vector<std::vector<int>> want{{1}, {2, 3}, {4}, {5}};
    EXPECT_EQ(trace.waves(), want) << "threads " << threads;
  }
}

TEST(Scheduler, OneThreadRunsOneBlockAtATime) {
  Net net;
  int a = net.addBlock("Test/Delay", "a");
  int b = net.addBlock("Test/Delay", "b");
  (void)a;
  (void)b;
  TraceObserver trace;
  RunOptions o;
  o.threads = 1;
  o.observer = &trace;
  Executor ex(net, o);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(trace.waves().size(), 2u);
}

TEST_P(Scheduler, AThrowingBlockFailsItsDownstreamIsSkippedOthersFinish) {
  Net net;
  int src = net.addBlock("Test/Constant", "src");
  int bad = net.addBlock("Test/Throw", "bad");
  net.block(bad)->setParam("message", std::string("sensor unplugged"));
  int after = net.addBlock("Test/Pass", "after");
  int after2 = net.addBlock("Test/Pass", "after2");
  int good = net.addBlock("Test/Add", "good");
  int good2 = net.addBlock("Test/Add", "good2");
  link(net, src, "value", bad, "in");
  link(net, bad, "out", after, "in");
  link(net, after, "out", after2, "in");
  link(net, src, "value", good, "a");
  link(net, good, "sum", good2, "a");
  EventLog log;
  RunOptions o = opts();
  o.log = &log;
  Executor ex(net, o);
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Failed);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].blockId, bad);
  EXPECT_EQ(r.failures[0].text, "block 'bad' (Test/Throw) failed: sensor unplugged");
  EXPECT_EQ(ex.status(bad), BlockStatus::Failed);
  EXPECT_EQ(ex.status(after), BlockStatus::Skipped);
  EXPECT_EQ(ex.status(after2), BlockStatus::Skipped);
  EXPECT_EQ(ex.status(good2), BlockStatus::Done);
  EXPECT_EQ(ex.runCount(after), 0);
  auto events = log.events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().level, LogLevel::Error);
  EXPECT_EQ(events.back().blockId, bad);
  // Fix it and run again: only the failed part runs.
  net.removeBlock(bad);
  link(net, src, "value", after, "in");
  RunResult r2 = ex.run();
  EXPECT_EQ(r2.status, RunStatus::Done);
}

TEST(Scheduler, CancellationStopsALongRunWithinOneSecond) {
  Net net;
  int s = net.addBlock("Test/Sleep", "sleep");
  net.block(s)->setParam("ms", std::int64_t{60000});
  int after = net.addBlock("Test/Pass", "after");
  link(net, s, "out", after, "in");
  Executor ex(net, {});
  auto t0 = std::chrono::steady_clock::now();
  auto fut = ex.runAsync();
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(ex.isRunning());
  auto tc = std::chrono::steady_clock::now();
  ex.cancel();
  RunResult r = fut.get();
  auto stopped = std::chrono::steady_clock::now() - tc;
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  EXPECT_LT(stopped, 1s);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
  EXPECT_EQ(ex.status(after), BlockStatus::Cancelled);
  // The next run starts afresh.
  net.block(s)->setParam("ms", std::int64_t{1});
  EXPECT_EQ(ex.run().status, RunStatus::Done);
}

TEST(Scheduler, ASecondConcurrentRunIsRefused) {
  Net net;
  net.addBlock("Test/Sleep", "sleep");
  Executor ex(net, {});
  auto fut = ex.runAsync();
  std::this_thread::sleep_for(100ms);
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Invalid);
  EXPECT_TRUE(contains(allProblems(r.problems), "already running"));
  ex.cancel();
  fut.get();
}

TEST_P(Scheduler, IncrementalRunRecomputesOnlyDirtyBlocks) {
  Net net;
  int c = net.addBlock("Test/Constant", "c");
  int a = net.addBlock("Test/Add", "a");
  int b = net.addBlock("Test/Add", "b");
  int side = net.addBlock("Test/Add", "side");
  link(net, c, "value", a, "a");
  link(net, a, "sum", b, "a");
  link(net, c, "value", side, "a");
  Executor ex(net, opts());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  RunResult again = ex.run();
  EXPECT_EQ(again.blocksRun, 0) << "nothing changed, nothing runs";
  net.block(a)->setParam("bias", 4.0);
  RunResult r = ex.run();
  EXPECT_EQ(r.blocksRun, 2);
  EXPECT_EQ(ex.status(c), BlockStatus::Cached);
  EXPECT_EQ(ex.status(side), BlockStatus::Cached);
  EXPECT_EQ(ex.status(a), BlockStatus::Done);
  EXPECT_EQ(ex.status(b), BlockStatus::Done);
  EXPECT_EQ(number(*net.block(b), "sum"), 4);
  RunOptions full = opts();
  full.incremental = false;
  Executor ex2(net, full);
  EXPECT_EQ(ex2.run().blocksRun, 4);
}

TEST(Scheduler, DesignerOnlyBlocksAreOffInHeadlessRuns) {
  Net net;
  int c = net.addBlock("Test/Constant", "c");
  int show = net.addBlock("Test/Show", "show");
  link(net, c, "value", show, "in");
  Executor headless(net, {});
  ASSERT_EQ(headless.run().status, RunStatus::Done);
  EXPECT_EQ(headless.status(show), BlockStatus::Off);
  EXPECT_EQ(headless.runCount(show), 0);
  RunOptions o;
  o.designer = true;
  Executor designer(net, o);
  ASSERT_EQ(designer.run().status, RunStatus::Done);
  EXPECT_EQ(designer.runCount(show), 1);
}

TEST(Scheduler, StreamSourcesYieldOneValuePerPassUntilTheyEnd) {
  Net net;
  int n = net.addBlock("Test/Counter", "n");
  net.block(n)->setParam("limit", std::int64_t{5});
  int p = net.addBlock("Test/Pass", "p");
  link(net, n, "count", p, "in");
  Executor ex(net, {});
  std::vector<double> seen;
  for (int pass = 0; pass < 100; ++pass) {
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done);
    seen.push_back(number(*net.block(p), "out"));
    if (r.endOfStream) break;
  }
  EXPECT_EQ(seen, (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_EQ(ex.passes(), 5u);
}

TEST(Scheduler, ImagesPassThroughAHundredBlocksWithoutACopy) {
  Net net;
  int img = net.addBlock("Test/MakeImage", "img");
  int prev = img;
  const char* port = "image";
  for (int i = 0; i < 100; ++i) {
    int p = net.addBlock("Test/Pass");
    link(net, prev, port, p, "in");
    prev = p;
    port = "out";
  }
  Executor ex(net, {});
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  const uchar* src = net.block(img)->output("image").get<cv::Mat>().data;
  EXPECT_EQ(net.block(prev)->output("out").get<cv::Mat>().data, src);
  EXPECT_EQ(net.block(prev)->output("out").identity(), net.block(img)->output("image").identity());
}

TEST(Scheduler, ObserverSeesEveryBlockStartAndFinish) {
  Net net;
  int c = net.addBlock("Test/Constant", "c");
  int a = net.addBlock("Test/Add", "a");
  link(net, c, "value", a, "a");
  TraceObserver trace;
  RunOptions o;
  o.observer = &trace;
  Executor ex(net, o);
  ex.run();
  auto spans = trace.spans();
  ASSERT_EQ(spans.size(), 2u);
  for (const auto& s : spans) {
    EXPECT_EQ(s.status, BlockStatus::Done);
    EXPECT_LE(s.start, s.end);
  }
  EXPECT_GT(ex.duration(c).count(), 0);
}

// Many cheap sources into one block: each runs exactly once per pass, whichever worker runs
// it, and the consumer sees every value (a root must never run twice and clear its output
// while its consumer reads it).
TEST_P(Scheduler, EveryBlockRunsExactlyOncePerPass) {
  Net net;
  const int n = 40;
  int sink = net.addBlock("Test/Gather", "sink");
  net.block(sink)->setParam("count", std::int64_t{n});
  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    int c = net.addBlock("Test/Constant");
    link(net, c, "value", sink, ("in" + std::to_string(i)).c_str());
    roots.push_back(c);
  }
  RunOptions o = opts();
  o.incremental = false;
  Executor ex(net, o);
  for (int pass = 0; pass < 200; ++pass) {
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
    ASSERT_EQ(number(*net.block(sink), "count"), n) << "pass " << pass;
    for (int id : roots) ASSERT_EQ(ex.runCount(id), 1) << "pass " << pass;
    ASSERT_EQ(r.blocksRun, n + 1);
  }
}

namespace {
int threadNice() {
  errno = 0;
  return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
}
long threadId() { return static_cast<long>(syscall(SYS_gettid)); }

/// Runs eight 25 ms sleeps in parallel with `niceness`, pass after pass until one of them ran on
/// a worker thread (a new arena gets its workers only after a while, later still on a loaded
/// machine; at most 20 passes), and returns {thread, its niceness} for every block started.
std::vector<std::pair<long, int>> runsOnThreads(int niceness) {
  struct Seen : ExecutionObserver {
    std::mutex m;
    std::vector<std::pair<long, int>> runs;
    void blockStarted(const Block&) override {
      std::lock_guard lock(m);
      runs.emplace_back(threadId(), threadNice());
    }
  } seen;
  Net net;
  for (int k = 0; k < 8; ++k) net.block(net.addBlock("Test/Sleep"))->setParam("ms", std::int64_t{25});
  RunOptions o;
  o.observer = &seen;
  o.niceness = niceness;
  Executor ex(net, o);
  const long caller = threadId();
  for (int pass = 0; pass < 20; ++pass) {
    net.markAllDirty();
    EXPECT_EQ(ex.run().status, RunStatus::Done);
    if (std::any_of(seen.runs.begin(), seen.runs.end(), [&](const auto& r) { return r.first != caller; })) break;
  }
  return seen.runs;
}
}  // namespace

// Without the option the worker threads run at the process's niceness. (Before the test below:
// worker threads made nicer stay so for the rest of the process.)
TEST(Scheduler, WithoutNicenessWorkersKeepTheirPriority) {
  if (tbb::info::default_concurrency() < 2) GTEST_SKIP() << "one core: no worker threads";
  const int base = threadNice();
  int onWorkers = 0;
  for (auto [thread, nice] : runsOnThreads(0)) {
    EXPECT_EQ(nice, base) << "thread " << thread;
    onWorkers += thread != threadId();
  }
  EXPECT_GT(onWorkers, 0) << "every block ran on the caller's thread in 20 passes";
}

// RunOptions::niceness: every worker thread that runs a block of the run gets at least that
// niceness; the caller's thread keeps its own.
TEST(Scheduler, NicenessLowersTheWorkerThreadsOnly) {
  if (tbb::info::default_concurrency() < 2) GTEST_SKIP() << "one core: no worker threads";
  const int base = threadNice();
  ASSERT_LT(base, 12) << "the tests run too nice already";
  int onWorkers = 0;
  for (auto [thread, nice] : runsOnThreads(12)) {
    if (thread == threadId()) {
      EXPECT_EQ(nice, base) << "the caller's thread";
    } else {
      EXPECT_GE(nice, 12) << "worker thread " << thread;
      ++onWorkers;
    }
  }
  EXPECT_GT(onWorkers, 0) << "every block ran on the caller's thread in 20 passes";
  EXPECT_EQ(threadNice(), base);
}

// lowerThisThreadPriority() makes a thread nicer, never less nice, and only that thread.
TEST(Scheduler, LowerThisThreadPriorityTouchesOneThread) {
  const int base = threadNice();
  ASSERT_LT(base, 10);
  int inside = -100, after = -100;
  std::thread t([&] {
    EXPECT_TRUE(lowerThisThreadPriority(10));
    inside = threadNice();
    EXPECT_TRUE(lowerThisThreadPriority(3));  // less nice: refused quietly, stays at 10
    after = threadNice();
  });
  t.join();
  EXPECT_EQ(inside, 10);
  EXPECT_EQ(after, 10);
  EXPECT_EQ(threadNice(), base);
}

// Timing costs a clock read per block run only where it is worth it: a block that takes 5 µs or
// more is timed at every run, a shorter one at one run in 16, its last measured time standing
// for the others (in its total too).
TEST(Scheduler, ShortBlocksAreTimedOneRunInSixteenLongOnesEveryRun) {
  Net net;
  int nop = net.addBlock("Test/Nop", "nop");
  int slow = net.addBlock("Test/Sleep", "slow");
  net.block(slow)->setParam("ms", std::int64_t{1});
  RunOptions o;
  o.incremental = false;
  o.threads = 1;
  Executor ex(net, o);
  std::vector<std::chrono::nanoseconds> nops, slows;
  for (int pass = 0; pass < 48; ++pass) {
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    nops.push_back(ex.duration(nop));
    slows.push_back(ex.duration(slow));
    EXPECT_EQ(ex.totalDuration(nop), ex.duration(nop)) << "one run per pass: the total is its time";
  }
  // The no-op's time changes only where it was measured again: at most once in 16 passes. A run
  // that the machine stretched past 5 us (a preempted thread) is timed like a long block, and
  // so is the run after it: each such measurement allows two more changes.
  int changes = 0, stretched = 0;
  for (std::size_t i = 1; i < nops.size(); ++i) {
    changes += nops[i] != nops[i - 1];
    stretched += nops[i] != nops[i - 1] && nops[i] >= std::chrono::microseconds(5);
  }
  stretched += nops.front() >= std::chrono::microseconds(5);
  EXPECT_LE(changes, 3 + 2 * stretched);
  EXPECT_GT(nops.front().count(), 0) << "its first run is measured";
  // The sleeping block (1 ms) is measured every pass.
  for (auto d : slows) EXPECT_GE(d, std::chrono::microseconds(900));
  int slowChanges = 0;
  for (std::size_t i = 1; i < slows.size(); ++i) slowChanges += slows[i] != slows[i - 1];
  EXPECT_GE(slowChanges, 40);
  // Without timing no block is measured.
  RunOptions off = o;
  off.timing = false;
  Net net2;
  int n2 = net2.addBlock("Test/Nop", "nop");
  Executor ex2(net2, off);
  ASSERT_EQ(ex2.run().status, RunStatus::Done);
  EXPECT_EQ(ex2.duration(n2).count(), 0);
}
