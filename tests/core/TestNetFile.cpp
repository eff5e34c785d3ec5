#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(NetFile, EveryShippedNetRoundTripsByteForByte) {
  int n = 0;
  for (const char* dir : {"/nets", "/tests/nets"}) {
    for (const auto& e : fs::recursive_directory_iterator(sourceDir() + dir)) {
      if (e.path().extension() != ".inet") continue;
      ++n;
      std::string text = slurp(e.path());
      std::unique_ptr<Net> net;
      try {
        net = loadNet(e.path().string());
      } catch (const std::exception& ex) {
        ADD_FAILURE() << ex.what();
        continue;
      }
      EXPECT_EQ(saveNetToString(*net), text) << e.path() << " is not in canonical form";
    }
  }
  EXPECT_GE(n, 2);
}

TEST(NetFile, BuiltNetSavesAndLoadsTheSame) {
  Net net;
  net.setDescription("A <test> & \"quotes\"");
  int f = net.addBlock("Test/Function", "f");
  int add = net.addBlock("Test/Add", "add");
  net.block(f)->setParam("a", 3.25);
  net.block(add)->setParamText("bias", "0.1");
  net.setPosition(f, 10.5, -20);
  link(net, f, "y", add, "a");
  FeedbackRule r;
  r.block = f;
  r.objective = Objective::Goal;
  r.strategy = Strategy::Bisect;
  r.goalMin = 1;
  r.goalMax = 2;
  r.params = {{"x", -10, 10, 0.5, 2.0, 0}};
  r.maxIterations = 30;
  r.timeLimit = 1.5;
  r.ignore = {0, -1};
  ASSERT_EQ(net.setFeedback(r), "");
  link(net, add, "sum", f, FeedbackInput, true);
  net.setDesignerState("<view zoom=\"1.5\"/>");
  std::string text = saveNetToString(net);
  auto back = loadNetFromString(text, "mem.inet", "");
  EXPECT_EQ(saveNetToString(*back), text);
  ASSERT_TRUE(back->feedback(f));
  EXPECT_EQ(*back->feedback(f), r);
  EXPECT_EQ(back->description(), net.description());
  EXPECT_EQ(back->position(f), std::make_pair(10.5, -20.0));
  EXPECT_DOUBLE_EQ(back->block(add)->param<double>("bias"), 0.1);
  EXPECT_EQ(back->designerState(), "<view zoom=\"1.5\"/>");
  EXPECT_TRUE(back->validate().empty()) << allProblems(back->validate());
}

TEST(NetFile, UnknownTypesLoadAsPlaceholdersThatKeepTheirXml) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<inet version=\"1\">\n"
      "  <block id=\"1\" type=\"Test/Constant\" name=\"c\" x=\"0\" y=\"0\"/>\n"
      "  <block id=\"2\" type=\"Future/Magic\" name=\"magic\" x=\"5\" y=\"6\">\n"
      "    <param name=\"strength\">11</param>\n"
      "    <param name=\"mode\">wild &amp; free</param>\n"
      "  </block>\n"
      "  <link from=\"1\" out=\"value\" to=\"2\" in=\"in\"/>\n"
      "</inet>\n";
  auto net = loadNetFromString(text, "future.inet", "");
  EXPECT_TRUE(isPlaceholder(*net->block(2)));
  EXPECT_EQ(saveNetToString(*net), text);
  auto problems = net->validate();
  ASSERT_EQ(problems.size(), 1u) << allProblems(problems);
  EXPECT_TRUE(contains(problems[0].text, "unknown block type 'Future/Magic'"));
  Executor ex(*net);
  EXPECT_EQ(ex.run().status, RunStatus::Invalid);
}

TEST(NetFile, SaveIsAtomicAndReportsUnwritablePaths) {
  TempDir t;
  Net net;
  net.addBlock("Test/Constant", "c");
  std::string path = t.file("a.inet");
  saveNet(net, path);
  EXPECT_EQ(slurp(path), saveNetToString(net));
  EXPECT_FALSE(fs::exists(path + ".tmp-save"));
  EXPECT_THROW(saveNet(net, "/no/such/folder/a.inet"), Error);
}
