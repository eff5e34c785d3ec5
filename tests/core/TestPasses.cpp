// Executor::run(Passes): one pass, N passes, until the end of a stream, until cancelled, with
// an observer that may change the net between passes or end the loop.
#include <gtest/gtest.h>

#include <thread>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;
using namespace std::chrono_literals;

namespace {

// A counter stream (0, 1, 2, ... ending at `limit`) into a pass-through block.
struct CounterNet {
  Net net;
  int counter = 0, pass = 0;
  explicit CounterNet(std::int64_t limit) {
    counter = net.addBlock("Test/Counter", "n");
    net.block(counter)->setParam("limit", limit);
    pass = net.addBlock("Test/Pass", "p");
    link(net, counter, "count", pass, "in");
  }
};

// Records what each pass left at one output; may stop after `stopAfter` passes.
class Recorder : public PassObserver {
 public:
  Recorder(const Net& net, int block, std::string port) : net_(net), block_(block), port_(std::move(port)) {}
  bool beforePass(std::uint64_t pass) override {
    before.push_back(pass);
    return pass < stopBefore;
  }
  bool afterPass(std::uint64_t pass, const RunResult& r) override {
    after.push_back(pass);
    statuses.push_back(r.status);
    double d = 0;
    values.push_back(net_.block(block_)->output(port_).toDouble(d) ? d : -1);
    return pass + 1 < stopAfter;
  }
  std::vector<std::uint64_t> before, after;
  std::vector<RunStatus> statuses;
  std::vector<double> values;
  std::uint64_t stopBefore = ~0ull, stopAfter = ~0ull;

 private:
  const Net& net_;
  int block_;
  std::string port_;
};

}  // namespace

TEST(Passes, OnceIsOnePass) {
  CounterNet c(0);
  Executor ex(c.net);
  RunResult r = ex.run(Passes::once());
  EXPECT_EQ(r.status, RunStatus::Done);
  EXPECT_EQ(r.passes, 1u);
  EXPECT_EQ(number(*c.net.block(c.pass), "out"), 0);
}

TEST(Passes, CountMakesThatManyPassesAndTheObserverSeesEach) {
  CounterNet c(0);  // no end
  Executor ex(c.net);
  Recorder rec(c.net, c.pass, "out");
  RunResult r = ex.run(Passes::count(7), &rec);
  EXPECT_EQ(r.status, RunStatus::Done);
  EXPECT_EQ(r.passes, 7u);
  EXPECT_EQ(rec.before, (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(rec.after, rec.before);
  EXPECT_EQ(rec.values, (std::vector<double>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(ex.passes(), 7u);
}

TEST(Passes, CountEndsEarlierWhenTheStreamEnds) {
  CounterNet c(4);
  Executor ex(c.net);
  Recorder rec(c.net, c.pass, "out");
  RunResult r = ex.run(Passes::count(100), &rec);
  EXPECT_EQ(r.status, RunStatus::Done);
  EXPECT_TRUE(r.endOfStream);
  EXPECT_EQ(r.passes, 4u);
  EXPECT_EQ(rec.values, (std::vector<double>{0, 1, 2, 3}));
}

TEST(Passes, UntilEndOfStreamRunsTheWholeStream) {
  CounterNet c(25);
  Executor ex(c.net);
  Recorder rec(c.net, c.pass, "out");
  RunResult r = ex.run(Passes::untilEndOfStream(), &rec);
  EXPECT_TRUE(r.endOfStream);
  EXPECT_EQ(r.passes, 25u);
  ASSERT_EQ(rec.values.size(), 25u);
  for (std::size_t i = 0; i < rec.values.size(); ++i) EXPECT_EQ(rec.values[i], static_cast<double>(i));
}

TEST(Passes, UntilEndOfStreamRunsANetWithoutAStreamOnce) {
  Net net;
  int k = net.addBlock("Test/Constant", "k");
  net.block(k)->setParam("value", 3.5);
  Executor ex(net);
  RunResult r = ex.run(Passes::untilEndOfStream());
  EXPECT_EQ(r.status, RunStatus::Done);
  EXPECT_EQ(r.passes, 1u);
  EXPECT_FALSE(ex.hasStream());
  EXPECT_EQ(number(*net.block(k), "value"), 3.5);
}

TEST(Passes, UntilCancelledGoesOnUntilCancelAndHonoursTheMinimumPeriod) {
  Net net;
  int k = net.addBlock("Test/Constant", "k");
  Executor ex(net);
  Passes passes = Passes::untilCancelled();
  passes.minPeriod = 20ms;
  Recorder rec(net, k, "value");
  const auto t0 = std::chrono::steady_clock::now();
  std::future<RunResult> f = std::async(std::launch::async, [&] { return ex.run(passes, &rec); });
  std::this_thread::sleep_for(300ms);
  ex.cancel();
  ASSERT_EQ(f.wait_for(2s), std::future_status::ready) << "cancel() ends the loop";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RunResult r = f.get();
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  // At most one pass per period (the last may be a pass that was cut short).
  EXPECT_GE(r.passes, 2u);
  EXPECT_LE(static_cast<double>(r.passes), seconds / 0.020 + 2);
}

TEST(Passes, TheObserverCanChangeTheNetBetweenPassesAndStop) {
  Net net;
  int k = net.addBlock("Test/Constant", "k");
  int a = net.addBlock("Test/Add", "a");
  link(net, k, "value", a, "a");
  Executor ex(net);
  // Before each pass the bias takes the pass number: edits made there apply to that pass.
  struct Tuner : PassObserver {
    Net& net;
    int a;
    std::vector<double> sums;
    Tuner(Net& n, int b) : net(n), a(b) {}
    bool beforePass(std::uint64_t pass) override {
      net.block(a)->setParam("bias", static_cast<double>(pass) * 10);
      return true;
    }
    bool afterPass(std::uint64_t, const RunResult&) override {
      sums.push_back(number(*net.block(a), "sum"));
      return sums.size() < 4;
    }
  } tuner(net, a);
  RunResult r = ex.run(Passes::untilCancelled(), &tuner);
  EXPECT_EQ(r.status, RunStatus::Done);
  EXPECT_EQ(r.passes, 4u);
  EXPECT_EQ(tuner.sums, (std::vector<double>{0, 10, 20, 30}));
  // Only the edited block re-ran: the constant kept its first result.
  EXPECT_EQ(ex.runCount(k), 0);
  EXPECT_EQ(ex.status(k), BlockStatus::Cached);
}

TEST(Passes, BeforePassCanEndTheLoopBeforeAnyPass) {
  CounterNet c(0);
  Executor ex(c.net);
  Recorder rec(c.net, c.pass, "out");
  rec.stopBefore = 0;
  RunResult r = ex.run(Passes::count(5), &rec);
  EXPECT_EQ(r.passes, 0u);
  EXPECT_TRUE(rec.after.empty());
}

TEST(Passes, AFailedPassEndsTheLoopOnlyWhenAsked) {
  Net net;
  int n = net.addBlock("Test/Counter", "n");
  int t = net.addBlock("Test/Throw", "t");
  net.block(t)->setParam("above", 2.0);  // fails from the fourth frame on
  link(net, n, "count", t, "in");
  Executor ex(net);
  RunResult goOn = ex.run(Passes::count(6));
  EXPECT_EQ(goOn.status, RunStatus::Failed);
  EXPECT_EQ(goOn.passes, 6u) << "a failed frame does not stop a stream by default";
  net.resetAll();
  Passes stop = Passes::count(6);
  stop.stopOnFailure = true;
  RunResult stopped = ex.run(stop);
  EXPECT_EQ(stopped.status, RunStatus::Failed);
  EXPECT_EQ(stopped.passes, 4u);
  ASSERT_FALSE(stopped.failures.empty());
  EXPECT_TRUE(contains(stopped.failures.front().text, "'t'"));
}

TEST(Passes, AnInvalidNetMakesNoPass) {
  Net net;
  net.addBlock("Test/Pass", "p");  // its required input has no link
  Executor ex(net);
  Recorder rec(net, 1, "out");
  RunResult r = ex.run(Passes::count(3), &rec);
  EXPECT_EQ(r.status, RunStatus::Invalid);
  EXPECT_FALSE(r.problems.empty());
  EXPECT_EQ(rec.after.size(), 1u) << "the observer hears of the refused pass";
}

TEST(Passes, ASecondConcurrentLoopIsRefused) {
  Net net;
  net.addBlock("Test/Sleep", "sleep");
  Executor ex(net);
  auto f = std::async(std::launch::async, [&] { return ex.run(Passes::untilCancelled()); });
  std::this_thread::sleep_for(100ms);
  RunResult r = ex.run(Passes::count(2));
  EXPECT_EQ(r.status, RunStatus::Invalid);
  EXPECT_TRUE(contains(allProblems(r.problems), "already running"));
  ex.cancel();
  EXPECT_EQ(f.get().status, RunStatus::Cancelled);
}
