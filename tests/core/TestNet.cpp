#include <gtest/gtest.h>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;

TEST(Net, NamesAreUniqueAndGenerated) {
  Net net;
  int a = net.addBlock("Test/Pass");
  int b = net.addBlock("Test/Pass");
  EXPECT_EQ(net.block(a)->name(), "pass");
  EXPECT_EQ(net.block(b)->name(), "pass2");
  EXPECT_THROW(net.addBlock("Test/Pass", "pass"), Error);
  EXPECT_THROW(net.addBlock("Test/Pass", "has space"), Error);
  EXPECT_THROW(net.addBlock("Test/Pass", "x", a), Error) << "id taken";
  EXPECT_THROW(net.addBlock("No/Such"), Error);
  net.renameBlock(a, "first");
  EXPECT_EQ(net.blockByName("first"), net.block(a));
  EXPECT_THROW(net.renameBlock(b, "first"), Error);
}

TEST(Net, LinksAreTypedAndEachInputTakesOne) {
  Net net;
  int img = net.addBlock("Test/MakeImage", "img");
  int c = net.addBlock("Test/Constant", "c");
  int thr = net.addBlock("Segmentation/Threshold", "thr");
  int add = net.addBlock("Test/Add", "add");
  link(net, img, "image", thr, "image");
  int img2 = net.addBlock("Test/MakeImage", "img2");
  std::string why = net.connect({img2, "image", thr, "image"});
  EXPECT_TRUE(contains(why, "already linked from 'img.image'")) << why;
  why = net.connect({c, "value", thr, "image"});
  EXPECT_EQ(why, "'c.value' is double, but 'thr.image' accepts image");
  why = net.connect({img, "image", add, "a"});
  EXPECT_EQ(why, "'img.image' is image, but 'add.a' accepts double");
  why = net.connect({c, "nope", add, "a"});
  EXPECT_TRUE(contains(why, "has no output 'nope'")) << why;
  why = net.connect({c, "value", add, "zz"});
  EXPECT_TRUE(contains(why, "has no input 'zz'")) << why;
  link(net, thr, "threshold", add, "a");  // double -> double
  // replacing is one step
  EXPECT_EQ(net.replaceLink({c, "value", add, "a"}), "");
  ASSERT_TRUE(net.linkInto(add, "a"));
  EXPECT_EQ(net.linkInto(add, "a")->fromBlock, c);
  EXPECT_EQ(net.links().size(), 2u);
  EXPECT_TRUE(net.disconnect(add, "a"));
  EXPECT_FALSE(net.disconnect(add, "a"));
}

TEST(Net, ValidationListsEveryProblemAtOnce) {
  Net net;
  int thr = net.addBlock("Segmentation/Threshold", "thr");  // required input missing
  int a = net.addBlock("Test/Add", "a");
  int b = net.addBlock("Test/Add", "b");
  link(net, a, "sum", b, "a");
  link(net, b, "sum", a, "a");  // plain cycle
  auto problems = net.validate();
  std::string all = allProblems(problems);
  EXPECT_TRUE(contains(all, "block 'thr': required input 'image' (image) is not linked")) << all;
  EXPECT_TRUE(contains(all, "cycle without a feedback link")) << all;
  EXPECT_TRUE(contains(all, "a -> b -> a") || contains(all, "b -> a -> b")) << all;
  EXPECT_GE(problems.size(), 2u);
  (void)thr;
}

TEST(Net, PlainCycleIsRefusedBeforeRunning) {
  Net net;
  int a = net.addBlock("Test/Add", "a");
  int b = net.addBlock("Test/Add", "b");
  int c = net.addBlock("Test/Add", "c");
  link(net, a, "sum", b, "a");
  link(net, b, "sum", c, "a");
  link(net, c, "sum", a, "a");
  Executor ex(net);
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Invalid);
  EXPECT_TRUE(contains(allProblems(r.problems), "cycle without a feedback link")) << allProblems(r.problems);
  EXPECT_EQ(ex.runCount(a), 0);
}

TEST(Net, FeedbackRulesAreChecked) {
  Net net;
  int f = net.addBlock("Test/Function", "f");
  int add = net.addBlock("Test/Add", "add");
  link(net, f, "y", add, "a");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Minimize;
  r.params = {{"x", -10, 10, 0.5, {}, 0}};
  r.maxIterations = 0;
  EXPECT_TRUE(contains(net.setFeedback(r), "no iteration bound"));
  r.maxIterations = 100;
  r.params[0].name = "nope";
  EXPECT_TRUE(contains(net.setFeedback(r), "has no parameter 'nope'"));
  r.params[0].name = "linear";  // bool: allowed (0/1)
  EXPECT_EQ(net.setFeedback(r), "");
  r.params[0] = {"x", -2000, 10, 0.5, {}, 0};
  EXPECT_EQ(net.setFeedback(r), "");
  auto all = allProblems(net.validate());
  EXPECT_TRUE(contains(all, "leaves the parameter's range [-1000, 1000]")) << all;
  EXPECT_TRUE(contains(all, "needs a feedback link")) << all;
  // A feedback link must come from downstream.
  int c = net.addBlock("Test/Constant", "c");
  EXPECT_EQ(net.connect({c, "value", f, FeedbackInput, true}), "");
  all = allProblems(net.validate());
  EXPECT_TRUE(contains(all, "not downstream of 'f'")) << all;
  // Only the feedback input takes feedback links.
  EXPECT_TRUE(contains(net.connect({add, "sum", f, "offset", true}), "must end at the 'feedback' input"));
  EXPECT_TRUE(contains(net.connect({add, "sum", add, FeedbackInput, true}), "has no feedback rule"));
}

TEST(Net, DownstreamIsTopologicalAndStartsAtTheBlock) {
  Net net;
  int a = net.addBlock("Test/Constant", "a");
  int b = net.addBlock("Test/Add", "b");
  int c = net.addBlock("Test/Add", "c");
  int d = net.addBlock("Test/Add", "d");
  link(net, a, "value", b, "a");
  link(net, b, "sum", c, "a");
  link(net, b, "sum", d, "a");
  link(net, c, "sum", d, "b");
  auto down = net.downstream(b);
  ASSERT_EQ(down.size(), 3u);
  EXPECT_EQ(down[0], b);
  EXPECT_EQ(down[2], d);
}

// Observers hear of every change, once the net is consistent, and a removed block's links are
// reported before the block. A link's target becomes dirty: its outputs are not the net's now.
TEST(Net, ChangesSayWhatTheyReplaced) {
  // What an undo needs: each change carries the state it replaced, and a removed block can be
  // kept, results and all, and put back. (What the observers fill outlives the net, which tells
  // them when it goes.)
  std::vector<NetChange> seen;
  std::unique_ptr<Block> kept;
  Net net;
  const int c = net.addBlock("Test/Constant", "c");
  const int add = net.addBlock("Test/Add", "add");
  link(net, c, "value", add, "a");
  net.setPosition(add, 5, 6);
  ASSERT_EQ(Executor(net).run().status, RunStatus::Done);
  const void* result = net.block(add)->outputValues()[0].identity();
  ASSERT_NE(result, nullptr);
  FeedbackRule rule;
  rule.block = c;
  rule.params = {{"value", 0, 3, 1, {}, 0}, {"bias", 0, 1, 1, {}, add}};
  rule.maxIterations = 5;
  ASSERT_EQ(net.setFeedback(rule), "");
  ASSERT_EQ(net.exposeParam({add, "bias", "offset"}), "");
  const int h = net.observe([&](const NetChange& ch) {
    seen.push_back(ch);
    if (ch.kind == NetChange::Kind::BlockRemoved && ch.taken) kept = std::move(*ch.taken);
  });
  using K = NetChange::Kind;
  net.block(add)->setParam("bias", 2.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_FALSE(seen[0].beforeSet);
  EXPECT_EQ(std::get<double>(seen[0].before), 0.0);
  net.block(add)->resetParam("bias");
  EXPECT_TRUE(seen.back().beforeSet);
  EXPECT_EQ(std::get<double>(seen.back().before), 2.0);
  EXPECT_FALSE(net.block(add)->isParamSet("bias"));
  net.setPosition(add, 7, 8);
  EXPECT_EQ(seen.back().kind, K::BlockMoved);
  EXPECT_EQ(std::make_pair(seen.back().x, seen.back().y), std::make_pair(5.0, 6.0));
  net.renameBlock(add, "sum");
  EXPECT_EQ(seen.back().oldName, "add");
  seen.clear();
  // Removing 'add': the rule of 'c' drove one of its parameters (so it changes), its link
  // and its exposure go, then the block, handed to the observer that keeps it.
  net.removeBlock(add);
  std::vector<K> kinds;
  for (const NetChange& ch : seen) kinds.push_back(ch.kind);
  EXPECT_EQ(kinds, (std::vector<K>{K::FeedbackChanged, K::LinkRemoved, K::ExposedChanged, K::BlockRemoved}));
  ASSERT_TRUE(seen[0].rule);
  EXPECT_EQ(*seen[0].rule, rule) << "the rule as it was";
  EXPECT_EQ(net.feedback(c)->params.size(), 1u);
  EXPECT_EQ(seen[2].exposed.size(), 1u);
  EXPECT_EQ(std::make_pair(seen[3].x, seen[3].y), std::make_pair(7.0, 8.0));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->outputValues()[0].identity(), result);
  // Put back under its id and name: the same object, its result with it.
  const Block* raw = kept.get();
  EXPECT_EQ(net.addBlock(std::move(kept), "sum", add), add);
  EXPECT_EQ(net.block(add), raw);
  EXPECT_EQ(net.block(add)->outputValues()[0].identity(), result);
  net.block(add)->setParam("bias", 1.0);  // it belongs to the net again: the change is heard
  EXPECT_EQ(seen.back().kind, K::ParamChanged);
  EXPECT_EQ(seen.back().block, add);
  // takeBlock hands the block to the caller when no observer keeps it.
  net.unobserve(h);
  auto taken = net.takeBlock(add);
  ASSERT_TRUE(taken);
  EXPECT_EQ(taken.get(), raw);
  EXPECT_EQ(net.takeBlock(add), nullptr);
  // setFeedback and removeFeedback say which rule there was; a kept feedback link stays.
  net.observe([&](const NetChange& ch) { seen.push_back(ch); });
  seen.clear();
  FeedbackRule other = *net.feedback(c);
  other.maxIterations = 9;
  ASSERT_EQ(net.setFeedback(other), "");
  ASSERT_TRUE(seen.back().rule);
  EXPECT_EQ(seen.back().rule->maxIterations, 5);
  net.removeFeedback(c, true);
  ASSERT_TRUE(seen.back().rule);
  EXPECT_EQ(seen.back().rule->maxIterations, 9);
  EXPECT_EQ(net.feedback(c), nullptr);
}

TEST(Net, ObserversHearEachChange) {
  Net net;
  std::vector<NetChange> seen;
  const int h = net.observe([&](const NetChange& c) {
    if (c.kind == NetChange::Kind::LinkRemoved) {
      EXPECT_EQ(net.linkInto(c.link.toBlock, c.link.toPort), nullptr);
    }
    seen.push_back(c);
  });
  using K = NetChange::Kind;
  auto kinds = [&] {
    std::vector<K> k;
    for (const NetChange& c : seen) k.push_back(c.kind);
    seen.clear();
    return k;
  };
  const int c = net.addBlock("Test/Constant", "c");
  const int add = net.addBlock("Test/Add", "add");
  EXPECT_EQ(kinds(), (std::vector<K>{K::BlockAdded, K::BlockAdded}));
  link(net, c, "value", add, "a");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].kind, K::LinkAdded);
  EXPECT_EQ(seen[0].link, (Link{c, "value", add, "a"}));
  seen.clear();
  net.block(add)->setParam("bias", 2.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].kind, K::ParamChanged);
  EXPECT_EQ(seen[0].block, add);
  EXPECT_EQ(seen[0].param, "bias");
  seen.clear();
  net.setPosition(add, 10, 20);
  net.setPosition(add, 10, 20);  // not a change
  net.renameBlock(add, "sum");
  EXPECT_EQ(kinds(), (std::vector<K>{K::BlockMoved, K::BlockRenamed}));
  Executor(net).run();
  EXPECT_FALSE(net.block(add)->isDirty());
  EXPECT_TRUE(net.disconnect(add, "a"));
  EXPECT_TRUE(net.block(add)->isDirty());
  EXPECT_EQ(kinds(), (std::vector<K>{K::LinkRemoved}));
  link(net, c, "value", add, "a");
  seen.clear();
  net.removeBlock(c);
  EXPECT_EQ(kinds(), (std::vector<K>{K::LinkRemoved, K::BlockRemoved}));
  // A group's count: its ports change, then the parameter.
  const int g = net.addBlock("Test/Gather", "g");
  seen.clear();
  net.block(g)->setParam("count", std::int64_t{5});
  EXPECT_EQ(kinds(), (std::vector<K>{K::PortsChanged, K::ParamChanged}));
  net.unobserve(h);
  net.addBlock("Test/Pass");
  EXPECT_TRUE(seen.empty());
  // A net destroyed says so.
  bool destroyed = false;
  {
    Net other;
    other.observe([&](const NetChange& ch) { destroyed = ch.kind == K::Destroyed; });
  }
  EXPECT_TRUE(destroyed);
}
