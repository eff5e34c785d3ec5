// Grouping blocks into a sub-net as data (splitSubNet + applySubNetSplit): the grouped net must
// compute what the net computed before, checked against the ungrouped run and plain OpenCV.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestUtil.h"
#include "logicnet/SubNetSplit.h"

using namespace inet;
using namespace inet::test;

namespace {

const Block* onlyOfType(const Net& net, const std::string& type) {
  const Block* found = nullptr;
  int n = 0;
  for (int id : net.blockIds())
    if (net.block(id)->type() == type) {
      found = net.block(id);
      ++n;
    }
  return n == 1 ? found : nullptr;
}

/// Splits `ids` off `net` (saved in `dir` as NAME.inet), saves the inner net to
/// dir/subnets/INNER.inet and applies the split; returns the new block's id.
int group(Net& net, const TempDir& dir, const std::vector<int>& ids, const std::string& inner) {
  const std::string innerDir = dir.file("subnets");
  std::filesystem::create_directories(innerDir);
  SubNetSplit s = splitSubNet(net, ids, dir.path.string(), innerDir);
  saveNet(*s.inner, innerDir + "/" + inner + ".inet");
  return applySubNetSplit(net, s, "subnets/" + inner + ".inet", inner, dir.path.string());
}

// load -> gray -> blur -> sharpen, with the image's path relative to the net's folder.
std::string imageNet() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0">
    <param name="path">data/fruits.jpg</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray" x="250" y="0"/>
  <block id="3" type="Filter/GaussianBlur" name="blur" x="500" y="0">
    <param name="ksize">7</param>
  </block>
  <block id="4" type="Filter/GaussianBlur" name="again" x="750" y="0">
    <param name="ksize">3</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
  <link from="3" out="image" to="4" in="image"/>
</inet>
)";
}

}  // namespace

TEST(SubNetSplit, GroupedImageChainGivesTheSamePixels) {
  TempDir dir;
  std::filesystem::create_directories(dir.path / "data");
  std::filesystem::copy_file(kData + "/fruits.jpg", dir.path / "data/fruits.jpg");
  const std::string file = dir.write("chain.inet", imageNet());

  auto before = loadNet(file);
  Executor exBefore(*before, {});
  ASSERT_EQ(exBefore.run().status, RunStatus::Done);
  cv::Mat want = before->blockByName("again")->output("image").get<cv::Mat>();
  // Independent reference: plain OpenCV.
  cv::Mat gray, b7, ref;
  cv::cvtColor(cv::imread(kData + "/fruits.jpg"), gray, cv::COLOR_BGR2GRAY);
  cv::GaussianBlur(gray, b7, cv::Size(7, 7), 0);
  cv::GaussianBlur(b7, ref, cv::Size(3, 3), 0);
  ASSERT_EQ(cv::norm(want, ref, cv::NORM_INF), 0.0);

  auto net = loadNet(file);
  const int load = net->blockByName("load")->id(), gray2 = net->blockByName("gray")->id();
  const int sub = group(*net, dir, {load, gray2}, "source");
  EXPECT_TRUE(net->validate().empty()) << allProblems(net->validate());
  EXPECT_EQ(net->blockCount(), 3u);
  EXPECT_FALSE(net->blockByName("load"));
  EXPECT_EQ(net->block(sub)->name(), "source");
  EXPECT_EQ(net->block(sub)->param<std::string>("net"), "subnets/source.inet");
  EXPECT_EQ(net->position(sub), std::make_pair(0.0, 0.0)) << "where the group's top-left block was";
  // Nothing comes in; the gray image goes out to the blur.
  EXPECT_TRUE(net->block(sub)->inputs().empty());
  ASSERT_EQ(net->block(sub)->outputs().size(), 1u);
  EXPECT_EQ(net->block(sub)->outputs()[0].name, "image");
  EXPECT_EQ(net->block(sub)->outputs()[0].type, "image");
  const Link* l = net->linkInto(net->blockByName("blur")->id(), "image");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->fromBlock, sub);
  EXPECT_EQ(l->fromPort, "image");

  // The inner file: the two blocks, their link, one Net/Output; the image path now from subnets/.
  auto inner = loadNet(dir.file("subnets/source.inet"));
  EXPECT_EQ(inner->blockCount(), 3u);
  EXPECT_EQ(inner->blockByName("load")->param<std::string>("path"), "../data/fruits.jpg");
  const Block* out = onlyOfType(*inner, "Net/Output");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->param<std::string>("name"), "image");
  EXPECT_EQ(out->param<std::string>("type"), "image");
  EXPECT_EQ(inner->links().size(), 2u);
  EXPECT_FALSE(onlyOfType(*inner, "Net/Input"));

  Executor ex(*net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures) << allProblems(r.problems);
  cv::Mat got = net->blockByName("again")->output("image").get<cv::Mat>();
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0);

  // The middle of the chain: one input, one output, the same pixels again.
  auto net2 = loadNet(file);
  const int sub2 = group(*net2, dir, {net2->blockByName("gray")->id(), net2->blockByName("blur")->id()}, "middle");
  ASSERT_EQ(net2->block(sub2)->inputs().size(), 1u);
  EXPECT_EQ(net2->block(sub2)->inputs()[0].name, "image");
  EXPECT_EQ(net2->block(sub2)->inputs()[0].type, "image");
  Executor ex2(*net2, {});
  ASSERT_EQ(ex2.run().status, RunStatus::Done);
  EXPECT_EQ(cv::norm(net2->blockByName("again")->output("image").get<cv::Mat>(), want, cv::NORM_INF), 0.0);
}

namespace {
// up -> f (feedback: sweep x, criterion eval = f.y) -> tail; the minimum of (x - 3.5)^2 + 2 + up.
struct Loop {
  Net net;
  int up, f, eval, tail;
  Loop() {
    up = net.addBlock("Test/Constant", "up");
    f = net.addBlock("Test/Function", "f");
    eval = net.addBlock("Test/Add", "eval");
    tail = net.addBlock("Test/Pass", "tail");
    net.block(up)->setParam("value", 10.0);
    net.block(f)->setParam("a", 3.5);
    net.block(f)->setParam("b", 2.0);
    link(net, up, "value", f, "offset");
    link(net, f, "y", eval, "a");
    link(net, f, "y", tail, "in");
    FeedbackRule r;
    r.block = f;
    r.objective = Objective::Minimize;
    r.strategy = Strategy::Sweep;
    r.params = {{"x", -10, 10, 0.5, {}, 0}};
    r.maxIterations = 1000;
    EXPECT_EQ(net.setFeedback(r), "");
    link(net, eval, "sum", f, FeedbackInput, true);
  }
};
}  // namespace

TEST(SubNetSplit, AWholeFeedbackLoopGoesInsideAndStillConverges) {
  TempDir dir;
  Loop l;
  Executor ex0(l.net, {});
  ASSERT_EQ(ex0.run().status, RunStatus::Done);
  const double want = number(*l.net.block(l.tail), "out");
  EXPECT_DOUBLE_EQ(want, 2.0 + 10.0);  // the known minimum plus the offset

  Loop g;
  const int sub = group(g.net, dir, {g.f, g.eval}, "loop");
  EXPECT_TRUE(g.net.feedbackRules().empty()) << "the rule went inside";
  auto inner = loadNet(dir.file("subnets/loop.inet"));
  ASSERT_EQ(inner->feedbackRules().size(), 1u);
  EXPECT_EQ(inner->feedbackRules()[0].block, inner->blockByName("f")->id());
  const Link* back = inner->linkInto(inner->blockByName("f")->id(), FeedbackInput);
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->feedback);
  const Block* in = onlyOfType(*inner, "Net/Input");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->param<std::string>("name"), "offset");  // named after the inner port it feeds
  EXPECT_EQ(in->param<std::string>("type"), "double");  // typed as the outer output
  ASSERT_EQ(g.net.block(sub)->outputs().size(), 1u);
  EXPECT_EQ(g.net.block(sub)->outputs()[0].name, "y");

  Executor ex(g.net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures) << allProblems(r.problems);
  EXPECT_DOUBLE_EQ(number(*g.net.block(g.tail), "out"), want);
}

TEST(SubNetSplit, ARuleThatCrossesTheBorderIsRefused) {
  TempDir dir;
  Loop l;
  const std::string text = saveNetToString(l.net);
  try {
    splitSubNet(l.net, {l.f}, dir.path.string(), dir.file("subnets"));
    FAIL() << "grouping half of a feedback loop was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, "feedback loop of 'f' crosses the border")) << m;
    EXPECT_TRUE(contains(m, "'eval' (not selected)")) << m;
  }
  // The evaluator alone: the feedback link crosses.
  EXPECT_THROW(splitSubNet(l.net, {l.eval}, dir.path.string(), dir.file("subnets")), Error);
  EXPECT_EQ(saveNetToString(l.net), text) << "the net is untouched";
}

TEST(SubNetSplit, BadSelectionsAreRefusedWithTheirReason) {
  TempDir dir;
  Net net;
  int c = net.addBlock("Test/Constant", "c");
  int p = net.addBlock("Test/Pass", "p");
  int add = net.addBlock("Test/Add", "add");
  link(net, c, "value", p, "in");
  link(net, p, "out", add, "a");
  link(net, c, "value", add, "b");
  auto message = [&](const std::vector<int>& ids) {
    try {
      splitSubNet(net, ids, dir.path.string(), dir.file("subnets"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(message({}), "select the blocks")) << message({});
  EXPECT_TRUE(contains(message({c, 99}), "no such block")) << message({c, 99});
  // c -> p (outside) -> add: the sub-net block would feed itself.
  std::string m = message({c, add});
  EXPECT_TRUE(contains(m, "leaves the selection and comes back")) << m;
  EXPECT_TRUE(contains(m, "'p'")) << m;
  // An exposed parameter of a selected block.
  ASSERT_EQ(net.exposeParam({c, "value", "v"}), "");
  m = message({c});
  EXPECT_TRUE(contains(m, "exposes 'c.value' as 'v'")) << m;
  // Fine: one source feeding two inner inputs becomes one Net/Input.
  Net net2;
  int c2 = net2.addBlock("Test/Constant", "c");
  int a2 = net2.addBlock("Test/Add", "add");
  link(net2, c2, "value", a2, "a");
  link(net2, c2, "value", a2, "b");
  SubNetSplit s = splitSubNet(net2, {a2}, dir.path.string(), dir.file("subnets"));
  ASSERT_EQ(s.inputs.size(), 1u);
  EXPECT_EQ(s.inputs[0].name, "a");
  // Two outer sources into inputs of the same name: the second is named after its block too.
  Net net3;
  int k1 = net3.addBlock("Test/Constant", "k1");
  int k2 = net3.addBlock("Test/Constant", "k2");
  int f1 = net3.addBlock("Test/Function", "f1");
  int f2 = net3.addBlock("Test/Function", "f2");
  link(net3, k1, "value", f1, "offset");
  link(net3, k2, "value", f2, "offset");
  SubNetSplit s3 = splitSubNet(net3, {f1, f2}, dir.path.string(), dir.file("subnets"));
  ASSERT_EQ(s3.inputs.size(), 2u);
  EXPECT_EQ(s3.inputs[0].name, "offset");
  EXPECT_EQ(s3.inputs[1].name, "f2_offset");
  EXPECT_TRUE(s3.inner->blockByName("offset") && s3.inner->blockByName("f2_offset"));
  EXPECT_EQ(s.inputs[0].outside.size(), 1u);
  EXPECT_EQ(s.inner->links().size(), 2u);
  EXPECT_TRUE(s.outputs.empty());
}

TEST(SubNetSplit, ANestedSubNetKeepsItsFileAndItsOverriddenParameter) {
  TempDir dir;
  for (const char* f : {"top.inet", "level1.inet", "level2.inet", "level3.inet"})
    std::filesystem::copy_file(sourceDir() + "/tests/nets/subnets/" + f, dir.path / f);
  auto net = loadNet(dir.file("top.inet"));
  const int sub = group(*net, dir, {net->blockByName("outer")->id()}, "wrap");
  auto inner = loadNet(dir.file("subnets/wrap.inet"));
  const Block* nested = inner->blockByName("outer");
  ASSERT_TRUE(nested);
  EXPECT_EQ(nested->param<std::string>("net"), "../level1.inet") << "the same file, seen from subnets/";
  EXPECT_DOUBLE_EQ(nested->param<double>("bias"), 7.0);
  EXPECT_TRUE(inner->validate().empty()) << allProblems(inner->validate());
  ASSERT_EQ(net->block(sub)->inputs().size(), 1u);
  EXPECT_EQ(net->block(sub)->inputs()[0].name, "x");
  Executor ex(*net, {});
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures) << allProblems(r.problems);
  EXPECT_DOUBLE_EQ(number(*net->blockByName("result"), "out"), 5 + 7 + 100);  // as top.inet's description says
}
