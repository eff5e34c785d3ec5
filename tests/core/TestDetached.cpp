// Detached executors run a copy of the net: the net is edited while a pass runs, the edits
// apply from the next pass (update()), and the results come back to the net (publish()).
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <cstdio>
#include <random>
#include <thread>

#include "TestUtil.h"
#include "logicnet/NetFile.h"

using namespace inet;
using namespace inet::test;
using namespace std::chrono_literals;

namespace {

RunOptions detached(int threads = 2) {
  RunOptions o;
  o.detached = true;
  o.threads = threads;
  return o;
}

// k -> a (+bias) -> slow (sleeps ms, then 1) ; a -> tail
struct SlowNet {
  Net net;
  int k, a, slow, tail;
  SlowNet() {
    k = net.addBlock("Test/Constant", "k");
    net.block(k)->setParam("value", 2.0);
    a = net.addBlock("Test/Add", "a");
    slow = net.addBlock("Test/Sleep", "slow");
    net.block(slow)->setParam("ms", std::int64_t{300});
    tail = net.addBlock("Test/Pass", "tail");
    link(net, k, "value", a, "a");
    link(net, a, "sum", slow, "in");
    link(net, a, "sum", tail, "in");
  }
};

}  // namespace

TEST(Detached, RunsNothingOfTheNetUntilUpdatedAndPublished) {
  SlowNet s;
  s.net.block(s.slow)->setParam("ms", std::int64_t{0});
  Executor ex(s.net, detached());
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_TRUE(s.net.block(s.tail)->output("out").empty()) << "the net's own blocks did not run";
  ex.publish();
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 2);
  EXPECT_EQ(ex.status(s.tail), BlockStatus::Done);
}

TEST(Detached, AParameterEditedDuringAPassAppliesFromTheNextPass) {
  SlowNet s;
  Executor ex(s.net, detached());
  ASSERT_TRUE(ex.update().empty());
  auto f = ex.runAsync();
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(ex.isRunning());
  s.net.block(s.a)->setParam("bias", 5.0);  // while the pass runs
  ASSERT_EQ(f.get().status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 2) << "the pass ran with the values it started with";
  EXPECT_EQ(s.net.block(s.a)->param<double>("bias"), 5.0) << "the edit is kept";
  ASSERT_TRUE(ex.update().empty());
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 7);
  EXPECT_EQ(ex.status(s.k), BlockStatus::Cached) << "only what the edit touched ran";
}

TEST(Detached, BlocksAndLinksAddedAndRemovedDuringAPassApplyWhenItEnds) {
  SlowNet s;
  Executor ex(s.net, detached());
  ASSERT_TRUE(ex.update().empty());
  auto f = ex.runAsync();
  std::this_thread::sleep_for(50ms);
  // Edit the structure while the pass runs: a new block after 'a', the tail removed.
  const int twice = s.net.addBlock("Test/Add", "twice");
  link(s.net, s.a, "sum", twice, "a");
  link(s.net, s.a, "sum", twice, "b");
  s.net.removeBlock(s.tail);
  ASSERT_EQ(f.get().status, RunStatus::Done);
  ex.publish();  // the tail is gone from the net: its result goes nowhere
  EXPECT_TRUE(s.net.block(twice)->output("sum").empty());
  ASSERT_TRUE(ex.update().empty());
  s.net.block(s.slow)->setParam("ms", std::int64_t{0});
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(number(*s.net.block(twice), "sum"), 4);
  EXPECT_EQ(ex.status(s.tail), BlockStatus::Idle) << "no longer in the plan";
}

TEST(Detached, AStreamKeepsItsPlaceAcrossStructuralEdits) {
  Net net;
  const int n = net.addBlock("Test/Counter", "n");
  const int p = net.addBlock("Test/Pass", "p");
  link(net, n, "count", p, "in");
  Executor ex(net, detached());
  for (int pass = 0; pass < 3; ++pass) {
    ASSERT_TRUE(ex.update().empty());
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    ex.publish();
  }
  EXPECT_EQ(number(*net.block(p), "out"), 2);
  // A new block and a renamed one: the counter's copy is kept, so it goes on at 3.
  const int q = net.addBlock("Test/Pass", "q");
  link(net, p, "out", q, "in");
  net.renameBlock(p, "middle");
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(number(*net.block(q), "out"), 3);
  EXPECT_EQ(number(*net.block(p), "out"), 3);
}

TEST(Detached, AnEditThatBreaksTheNetIsReportedAndTheNextFixesIt) {
  SlowNet s;
  s.net.block(s.slow)->setParam("ms", std::int64_t{0});
  Executor ex(s.net, detached());
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  s.net.disconnect(s.tail, "in");  // a required input without a link
  std::vector<Problem> problems = ex.update();
  ASSERT_FALSE(problems.empty());
  EXPECT_TRUE(contains(allProblems(problems), "tail"));
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Invalid);
  EXPECT_TRUE(contains(allProblems(r.problems), "tail"));
  link(s.net, s.k, "value", s.tail, "in");
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 2);
}

TEST(Detached, TheValuesALoopChoseComeBackUnlessEditedMeanwhile) {
  const std::string text = R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Function" name="f">
    <param name="a">3.5</param>
    <param name="b">2</param>
  </block>
  <block id="2" type="Test/Add" name="eval"/>
  <feedback block="1" objective="minimize" strategy="sweep" max-iterations="100">
    <param name="x" from="-10" to="10" step="0.5"/>
  </feedback>
  <link from="1" out="y" to="2" in="a"/>
  <link from="2" out="sum" to="1" in="feedback" feedback="true"/>
</inet>
)";
  std::unique_ptr<Net> net = loadNetFromString(text, "loop.inet", "");
  Executor ex(*net, detached());
  ASSERT_TRUE(ex.update().empty());
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
  ASSERT_EQ(r.feedback.size(), 1u);
  EXPECT_DOUBLE_EQ(r.feedback[0].chosen[0], 3.5);
  ex.publish();
  EXPECT_DOUBLE_EQ(net->block(1)->param<double>("x"), 3.5) << "the chosen value is the net's";
  EXPECT_DOUBLE_EQ(number(*net->block(1), "y"), 2);
  EXPECT_FALSE(net->block(1)->isDirty()) << "handing the value back is no edit";
  // A value set by hand during a pass wins over the loop's.
  net->block(1)->setParam("a", -2.0);
  ASSERT_TRUE(ex.update().empty());
  auto f = ex.runAsync();
  net->block(1)->setParam("x", 9.0);
  ASSERT_EQ(f.get().status, RunStatus::Done);
  ex.publish();
  EXPECT_DOUBLE_EQ(net->block(1)->param<double>("x"), 9.0);
}

TEST(Detached, RandomEditsWhilePassesRunEndWhereTheSameEditsEndWithoutARun) {
  // A chain of adders fed by two constants. One thread runs pass after pass; this one edits
  // the net at random meanwhile, and takes over between two passes (update, publish), as a GUI
  // does. At the end, the net and its outputs are those of the same edits made with no run.
  auto build = [](Net& net) {
    net.addBlock("Test/Constant", "c1", 1);
    net.addBlock("Test/Constant", "c2", 2);
    for (int i = 3; i <= 12; ++i) net.addBlock("Test/Add", "add" + std::to_string(i), i);
    for (int i = 3; i <= 12; ++i) net.connect({i == 3 ? 1 : i - 1, i == 3 ? "value" : "sum", i, "a", false});
  };
  Net live, plain;
  build(live);
  build(plain);
  std::mt19937 rng(12345);
  // One random edit, made the same way on both nets; returns false when it was refused.
  auto edit = [&](Net& net, std::uint32_t roll, std::uint32_t arg, int serial) {
    std::vector<int> adders;
    for (int id : net.blockIds())
      if (net.block(id)->type() == "Test/Add") adders.push_back(id);
    switch (roll % 4) {
      case 0:  // a parameter
        if (!adders.empty()) net.block(adders[arg % adders.size()])->setParam("bias", static_cast<double>(arg % 100));
        break;
      case 1: {  // the optional input b of an adder from a constant, or cut
        if (adders.empty()) break;
        const int to = adders[arg % adders.size()];
        if (net.linkInto(to, "b"))
          net.disconnect(to, "b");
        else
          net.connect({arg % 2 ? 1 : 2, "value", to, "b", false});
        break;
      }
      case 2: {  // a new adder after the last one
        const int last = adders.empty() ? 2 : adders.back();
        const int id = net.addBlock("Test/Add", "x" + std::to_string(serial), 0);
        net.connect({last, last <= 2 ? "value" : "sum", id, "a", false});
        break;
      }
      case 3:  // remove the last adder
        if (adders.size() > 3) net.removeBlock(adders.back());
        break;
    }
  };
  Executor ex(live, detached());
  ASSERT_TRUE(ex.update().empty());
  std::mutex m;
  std::condition_variable cv;
  bool passEnded = false, goOn = false;
  struct Handshake : PassObserver {
    std::mutex& m;
    std::condition_variable& cv;
    bool &ended, &go;
    Handshake(std::mutex& mm, std::condition_variable& c, bool& e, bool& g) : m(mm), cv(c), ended(e), go(g) {}
    bool afterPass(std::uint64_t, const RunResult&) override {
      std::unique_lock lock(m);
      ended = true;
      cv.notify_all();
      cv.wait(lock, [&] { return go; });
      go = false;
      return true;
    }
  } handshake(m, cv, passEnded, goOn);
  auto runner = std::async(std::launch::async, [&] { return ex.run(Passes::untilCancelled(), &handshake); });
  int edits = 0, boundaries = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (edits < 1000 && std::chrono::steady_clock::now() - t0 < 10s) {
    const std::uint32_t roll = rng(), arg = rng();
    edit(live, roll, arg, edits);  // while a pass may be running
    edit(plain, roll, arg, edits);
    ++edits;
    std::this_thread::sleep_for(std::chrono::microseconds(500));  // passes come between the edits
    std::unique_lock lock(m);
    if (passEnded) {  // between two passes: take the edits, hand the results back
      ex.publish();
      const std::vector<Problem> problems = ex.update();
      EXPECT_TRUE(problems.empty()) << allProblems(problems);
      passEnded = false;
      goOn = true;
      ++boundaries;
      cv.notify_all();
    }
  }
  {
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return passEnded; });
    ex.cancel();
    goOn = true;
    cv.notify_all();
  }
  runner.get();
  EXPECT_EQ(edits, 1000);
  EXPECT_GT(boundaries, 50) << "passes ran between the edits";
  std::printf("1000 edits, %d passes between them\n", boundaries);
  // The last edits: taken, run, handed back.
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  ex.publish();
  EXPECT_EQ(saveNetToString(live), saveNetToString(plain)) << "no edit was lost";
  Executor reference(plain);
  ASSERT_EQ(reference.run().status, RunStatus::Done);
  for (int id : plain.blockIds())
    if (plain.block(id)->type() == "Test/Add") {
      EXPECT_EQ(number(*live.block(id), "sum"), number(*plain.block(id), "sum")) << plain.block(id)->name();
    }
}

TEST(Detached, RenamesAndSwappedNamesReachTheRun) {
  Net net;
  const int c = net.addBlock("Test/Constant", "c");
  const int t = net.addBlock("Test/Throw", "p");
  const int q = net.addBlock("Test/Pass", "q");
  link(net, c, "value", t, "in");
  link(net, c, "value", q, "in");
  net.addBlock("Test/Constant", "mirror2");  // a name like the copy's own temporary ones
  Executor ex(net, detached());
  ASSERT_TRUE(ex.update().empty());
  RunResult r = ex.run();
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_TRUE(contains(r.failures[0].text, "block 'p'")) << r.failures[0].text;
  // Swap the two names (through a third), then run again: the failure names the new name.
  net.renameBlock(t, "tmp");
  net.renameBlock(q, "p");
  net.renameBlock(t, "q");
  ASSERT_TRUE(ex.update().empty());
  net.block(t)->setParam("message", std::string("again"));
  ASSERT_TRUE(ex.update().empty());
  r = ex.run();
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_TRUE(contains(r.failures[0].text, "block 'q'")) << r.failures[0].text;
  EXPECT_TRUE(contains(r.failures[0].text, "again")) << r.failures[0].text;
}

TEST(Detached, AnAssignedNetKeepsTheResultsOfTheBlocksItDidNotChange) {
  SlowNet s;
  s.net.block(s.slow)->setParam("ms", std::int64_t{0});
  Executor ex(s.net, detached());
  ASSERT_TRUE(ex.update().empty());
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  ex.publish();
  const std::string before = saveNetToString(s.net);
  s.net.block(s.a)->setParam("bias", 3.0);
  s.net.setPosition(s.k, 500, 40);
  // An undo: the text from before, loaded and assigned in place.
  s.net.assign(std::move(*loadNetFromString(before, "undo.inet", "")));
  EXPECT_EQ(saveNetToString(s.net), before);
  EXPECT_EQ(s.net.block(s.a)->param<double>("bias"), 0.0);
  // Unchanged blocks kept their outputs and are not dirty; the executor reuses them.
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 2);
  EXPECT_FALSE(s.net.block(s.tail)->isDirty());
  ASSERT_TRUE(ex.update().empty());
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done);
  EXPECT_EQ(ex.status(s.k), BlockStatus::Cached);
  EXPECT_EQ(r.blocksRun, 3) << "the bias went back to 0: 'a' and what follows it ran";
  ex.publish();
  EXPECT_EQ(number(*s.net.block(s.tail), "out"), 2);
}
