#include <gtest/gtest.h>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;

namespace {
std::string nets() { return sourceDir() + "/tests/nets/"; }
}

TEST(SubNet, ThreeLevelsDeepWithAnOverriddenParameter) {
  for (int threads : {1, 2, 8}) {
    auto net = loadNet(nets() + "subnets/top.inet");
    ASSERT_TRUE(net->validate().empty()) << allProblems(net->validate());
    RunOptions o;
    o.threads = threads;
    Executor ex(*net, o);
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
    EXPECT_DOUBLE_EQ(number(*net->blockByName("result"), "out"), 5 + 7 + 100);
    // Change the override: only the sub-net re-runs, with the new value all the way down.
    net->blockByName("outer")->setParam("bias", 20.0);
    RunResult r2 = ex.run();
    ASSERT_EQ(r2.status, RunStatus::Done);
    EXPECT_EQ(ex.status(net->blockByName("five")->id()), BlockStatus::Cached);
    EXPECT_DOUBLE_EQ(number(*net->blockByName("result"), "out"), 5 + 20 + 100);
  }
}

TEST(SubNet, PortsAndParametersComeFromTheInnerNet) {
  auto net = loadNet(nets() + "subnets/top.inet");
  Block& outer = *net->blockByName("outer");
  ASSERT_EQ(outer.inputs().size(), 1u);
  EXPECT_EQ(outer.inputs()[0].name, "x");
  EXPECT_EQ(outer.inputs()[0].type, "double");
  ASSERT_EQ(outer.outputs().size(), 1u);
  EXPECT_EQ(outer.outputs()[0].name, "y");
  const ParamSpec* bias = outer.findParam("bias");
  ASSERT_TRUE(bias);
  EXPECT_TRUE(contains(bias->doc, "Exposed from 'middle.bias'"));
  EXPECT_THROW(outer.setParam("bias", 1e12), ParamError) << "the inner range holds";
}

TEST(SubNet, StandAloneTheInnerNetRunsItsOwnSourceAndTail) {
  auto net = loadNet(nets() + "subnets/level3.inet");
  Executor ex(*net, {});
  RunResult r = ex.run();
  // On its own, the constant feeds the input and the block after the output runs (and fails).
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_DOUBLE_EQ(number(*net->blockByName("y"), "out"), 1001);
  EXPECT_EQ(ex.status(net->blockByName("show")->id()), BlockStatus::Off);
}

TEST(SubNet, ANetThatIncludesItselfIsRefused) {
  for (const char* f : {"selfref/a.inet", "selfref/self.inet"}) {
    auto net = loadNet(nets() + f);
    auto all = allProblems(net->validate());
    EXPECT_TRUE(contains(all, "includes itself as a sub-net")) << all;
    Executor ex(*net, {});
    EXPECT_EQ(ex.run().status, RunStatus::Invalid);
  }
  auto net = loadNet(nets() + "selfref/a.inet");
  EXPECT_TRUE(contains(allProblems(net->validate()), "a.inet -> b.inet -> a.inet")) << allProblems(net->validate());
}

TEST(SubNet, MissingSubNetFileIsNamed) {
  Net net;
  int s = net.addBlock("Net/SubNet", "sub");
  net.block(s)->setParam("net", std::string("/no/such/sub.inet"));
  auto all = allProblems(net.validate());
  EXPECT_TRUE(contains(all, "block 'sub': cannot load its sub-net: /no/such/sub.inet: no such file")) << all;
  Net empty;
  empty.addBlock("Net/SubNet", "sub");
  EXPECT_TRUE(contains(allProblems(empty.validate()), "names no .inet file"));
}

TEST(SubNet, NestingDeeperThanTheLimitIsRefused) {
  TempDir t;
  const int depth = 20;
  for (int i = 0; i < depth; ++i) {
    std::string body = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<inet version=\"1\">\n";
    if (i + 1 < depth)
      body += "  <block id=\"1\" type=\"Net/SubNet\" name=\"s\" x=\"0\" y=\"0\">\n    <param name=\"net\">n" +
              std::to_string(i + 1) + ".inet</param>\n  </block>\n";
    body += "</inet>\n";
    t.write("n" + std::to_string(i) + ".inet", body);
  }
  auto net = loadNet(t.file("n0.inet"));
  EXPECT_TRUE(contains(allProblems(net->validate()), "nested deeper than 16 levels")) << allProblems(net->validate());
}
