// Capture stamps: sources stamp what they output, every block's outputs carry the latest stamp
// of its inputs, a block may set its own, and a pass a block skips skips its dependants quietly.
#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "logicnet/Session.h"

using namespace inet;
using namespace inet::test;

namespace {

Stamp at(double seconds, std::uint64_t seq) { return Stamp{static_cast<std::int64_t>(std::llround(seconds * 1e9)), seq}; }

}  // namespace

TEST(Stamps, TextAndValidity) {
  EXPECT_FALSE(Stamp().valid());
  EXPECT_EQ(Stamp().text(), "");
  EXPECT_EQ((Stamp{0, 0}).text(), "t=0.000000000 s #0");
  EXPECT_EQ((Stamp{1765972800123456789LL, 41}).text(), "t=1765972800.123456789 s #41");
  EXPECT_EQ((Stamp{-1500000000LL, 2}).text(), "t=-1.500000000 s #2");
  // A value's stamp belongs to the handle: copies keep it, the payload is not copied.
  Value v = Value::make<std::int64_t>(type::Int, 7);
  Value w = v;
  w.setStamp(at(2.5, 3));
  EXPECT_FALSE(v.stamp().valid());
  EXPECT_EQ(w.stamp(), at(2.5, 3));
  EXPECT_EQ(w.identity(), v.identity());
}

TEST(Stamps, OutputsCarryTheLatestStampOfTheirInputs) {
  Net net;
  const int early = net.addBlock("Test/Clock", "early");
  net.block(early)->setParam("period", 0.1);
  const int late = net.addBlock("Test/Clock", "late");
  net.block(late)->setParam("period", 0.1);
  net.block(late)->setParam("offset", 0.03);
  const int pass = net.addBlock("Test/Pass", "pass");
  const int add = net.addBlock("Test/Add", "add");
  const int constant = net.addBlock("Test/Constant", "constant");
  const int mixed = net.addBlock("Test/Add", "mixed");
  link(net, early, "count", pass, "in");
  link(net, pass, "out", add, "a");
  link(net, late, "count", add, "b");
  link(net, early, "count", mixed, "a");
  link(net, constant, "value", mixed, "b");
  Executor ex(net);
  for (std::uint64_t n = 0; n < 4; ++n) {
    ASSERT_EQ(ex.run().status, RunStatus::Done) << n;
    EXPECT_EQ(net.block(early)->output("count").stamp(), at(0.1 * static_cast<double>(n), n));
    EXPECT_EQ(net.block(pass)->output("out").stamp(), net.block(early)->output("count").stamp());
    // Two stamped inputs: the later one.
    EXPECT_EQ(net.block(add)->output("sum").stamp(), net.block(late)->output("count").stamp());
    // A constant has none: the stamped input's.
    EXPECT_EQ(net.block(mixed)->output("sum").stamp(), net.block(early)->output("count").stamp());
    EXPECT_FALSE(net.block(constant)->output("value").stamp().valid());
  }
}

TEST(Stamps, AnInjectedValueKeepsItsStampAndANewStampIsANewValue) {
  Net net;
  const int in = net.addBlock("Net/Input", "frame");
  net.block(in)->setParam("name", "frame");
  net.block(in)->setParam("type", std::string(type::Int));
  const int pass = net.addBlock("Test/Pass", "pass");
  link(net, in, "out", pass, "in");
  Executor ex(net);
  Value v = Value::make<std::int64_t>(type::Int, 5);
  v.setStamp(at(10, 1));
  injectInput(*net.block(in), v);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(net.block(pass)->output("out").stamp(), at(10, 1));
  // The same payload again with a later stamp reaches the blocks behind it.
  v.setStamp(at(10.5, 2));
  injectInput(*net.block(in), v);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(ex.status(pass), BlockStatus::Done);
  EXPECT_EQ(net.block(pass)->output("out").stamp(), at(10.5, 2));
}

TEST(Stamps, ASkippedPassSkipsTheDependantsWithoutAnError) {
  Net net;
  const int clock = net.addBlock("Test/Counter", "n");
  net.block(clock)->setParam("limit", std::int64_t{6});
  const int skip = net.addBlock("Test/SkipOdd", "even");
  const int pass = net.addBlock("Test/Pass", "after");
  const int other = net.addBlock("Test/Pass", "other");
  link(net, clock, "count", skip, "in");
  link(net, skip, "out", pass, "in");
  link(net, clock, "count", other, "in");
  Executor ex(net);
  for (int n = 0; n < 6; ++n) {
    const RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << "pass " << n;
    EXPECT_TRUE(r.failures.empty()) << "pass " << n;
    const BlockStatus want = n % 2 == 0 ? BlockStatus::Done : BlockStatus::Skipped;
    EXPECT_EQ(ex.status(skip), want) << "pass " << n;
    EXPECT_EQ(ex.status(pass), want) << "pass " << n;
    EXPECT_EQ(ex.status(other), BlockStatus::Done) << "pass " << n;
    EXPECT_EQ(net.block(pass)->output("out").empty(), n % 2 != 0) << "pass " << n;
  }
}
