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

// An exposure taken back: the inner file no longer has it, a sub-net block that loads the file
// again has no such parameter, and a value set there is refused by name.
TEST(SubNet, AnUnexposedParameterLeavesTheSubNetBlock) {
  TempDir dir;
  auto inner = loadNet(nets() + "subnets/level3.inet");
  const int bias = inner->exposedParams().front().block;
  EXPECT_FALSE(inner->unexposeParam(bias, "no_such"));
  EXPECT_FALSE(inner->unexposeParam(bias + 1000, "bias"));
  ASSERT_EQ(inner->exposedParams().size(), 1u);
  const std::string innerFile = dir.file("inner.inet");
  saveNet(*inner, innerFile);
  Net outer;
  const int sub = outer.addBlock("Net/SubNet", "sub");
  outer.block(sub)->setParam("net", innerFile);
  ASSERT_TRUE(outer.block(sub)->findParam("bias"));
  outer.block(sub)->setParam("bias", 3.0);
  const std::string written = saveNetToString(outer);  // names sub.bias

  const std::uint64_t before = inner->structureVersion();
  EXPECT_TRUE(inner->unexposeParam(bias, "bias"));
  EXPECT_TRUE(inner->exposedParams().empty());
  EXPECT_GT(inner->structureVersion(), before);
  EXPECT_FALSE(inner->unexposeParam(bias, "bias"));  // once only
  saveNet(*inner, innerFile);
  EXPECT_FALSE(contains(saveNetToString(*inner), "<expose"));
  outer.block(sub)->setParam("net", innerFile);  // loads it again
  EXPECT_FALSE(outer.block(sub)->findParam("bias"));
  try {
    outer.block(sub)->setParam("bias", 3.0);
    ADD_FAILURE() << "a parameter that is gone was set";
  } catch (const ParamError& e) {
    EXPECT_TRUE(contains(e.what(), "bias")) << e.what();
  }
  // The text written before: a plain load fails naming the parameter; the load that keeps what
  // fits leaves it out and says so; any other problem still fails.
  try {
    loadNetFromString(written, "outer.inet", dir.path.string());
    ADD_FAILURE() << "a parameter the sub-net no longer has was loaded";
  } catch (const LoadError& e) {
    EXPECT_TRUE(contains(e.what(), "outer.inet:") && contains(e.what(), "bias")) << e.what();
  }
  std::vector<std::string> leftOut;
  auto kept = loadNetFromStringKeepingWhatFits(written, "outer.inet", dir.path.string(), leftOut);
  ASSERT_TRUE(kept);
  ASSERT_EQ(leftOut.size(), 1u);
  EXPECT_TRUE(contains(leftOut[0], "bias") && contains(leftOut[0], "(left out)")) << leftOut[0];
  EXPECT_FALSE(kept->blockByName("sub")->findParam("bias"));
  std::string broken = written;
  broken.replace(broken.find("<inet version=\"1\">"), 19, "<inet version=\"1\">\n  <block id=\"9\" type=\"Test/Constant\" name=\"c\" x=\"0\" y=\"0\"><param name=\"nope\">1</param></block>");
  EXPECT_THROW(loadNetFromStringKeepingWhatFits(broken, "outer.inet", dir.path.string(), leftOut), LoadError);
}

// After the outer net ran, a sub-net block's inner net holds the values of that run; a fresh
// copy of the sub-net file takes them over block by block (same id and type), stays dirty,
// and its own run computes them again.
TEST(SubNet, TheInnerNetsValuesOfTheOuterRunCanBeAdopted) {
  auto net = loadNet(nets() + "subnets/top.inet");
  Executor ex(*net, {});
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  const Net* ran = subNetInner(*net->blockByName("outer"));
  ASSERT_TRUE(ran);
  EXPECT_FALSE(subNetInner(*net->blockByName("five")));
  EXPECT_DOUBLE_EQ(number(*ran->blockByName("y"), "out"), 5 + 7 + 100);

  auto fresh = loadNet(nets() + "subnets/level1.inet");
  EXPECT_TRUE(fresh->blockByName("y")->output("out").empty());
  EXPECT_EQ(fresh->adoptOutputs(*ran), 3);
  for (const char* name : {"x", "middle", "y"})
    for (const PortSpec& p : fresh->blockByName(name)->outputs())
      EXPECT_EQ(fresh->blockByName(name)->output(p.name).identity(), ran->blockByName(name)->output(p.name).identity())
          << name << "." << p.name << " is not the outer run's value";
  EXPECT_DOUBLE_EQ(number(*fresh->blockByName("x"), "out"), 5);
  EXPECT_DOUBLE_EQ(number(*fresh->blockByName("y"), "out"), 112);
  for (int id : fresh->blockIds()) EXPECT_TRUE(fresh->block(id)->isDirty());

  // A block whose type differs (the file was edited) takes nothing.
  std::string text = saveNetToString(*fresh);
  text.replace(text.find("type=\"Net/Output\""), 17, "type=\"Test/Pass\" ");
  text.replace(text.find("<param name=\"name\">y</param>"), 27, "");
  text.replace(text.find("<param name=\"type\">double</param>", text.find("Test/Pass")), 33, "");
  auto edited = loadNetFromString(text, "edited.inet", sourceDir() + "/tests/nets/subnets");
  EXPECT_EQ(edited->adoptOutputs(*ran), 2);
  EXPECT_TRUE(edited->blockByName("y")->output("out").empty());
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

TEST(SubNet, ALinkToAPortOfABrokenSubNetSaysWhyTheSubNetHasNoPorts) {
  TempDir t;
  // Two blocks of one name: the sub-net cannot be loaded, so its block has no ports.
  t.write("broken.inet", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<inet version=\"1\">\n"
                         "  <block id=\"1\" type=\"Net/Input\" name=\"x\" x=\"0\" y=\"0\"/>\n"
                         "  <block id=\"2\" type=\"Net/Output\" name=\"x\" x=\"0\" y=\"0\"/>\n</inet>\n");
  Net net;
  int src = net.addBlock("Test/Constant", "c");
  int s = net.addBlock("Net/SubNet", "sub");
  net.block(s)->setParam("net", t.file("broken.inet"));
  std::string why = net.connect({src, "value", s, "x"});
  EXPECT_TRUE(contains(why, "block 'sub' (Net/SubNet) has no input 'x' (")) << "[" << why << "]";
  EXPECT_TRUE(contains(why, "broken.inet")) << why;
  EXPECT_TRUE(contains(why, "block name 'x' is used twice")) << why;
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
