// Net/ForEach and list types: a sub-net mapped over a list, in parallel, in order.

#include <gtest/gtest.h>

#include <thread>

#include "TestUtil.h"
#include "logicnet/Lists.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace inet::test;

namespace {

std::string foreachNet(const std::string& name) { return sourceDir() + "/tests/nets/foreach/" + name; }

std::vector<double> numbersOf(const Value& list) {
  std::vector<double> out;
  for (const Value& v : elementsOf(list)) {
    double d = 0;
    EXPECT_TRUE(v.toDouble(d)) << v.describe();
    out.push_back(d);
  }
  return out;
}

/// Test/Sequence (count, start) -> Net/ForEach(add-each.inet) <- Test/Constant (offset).
struct AddEach {
  Net net;
  int seq, offset, each;
  explicit AddEach(int count, double start = 0, double offsetValue = 0) {
    seq = net.addBlock("Test/Sequence", "seq");
    net.block(seq)->setParam("count", std::int64_t{count});
    net.block(seq)->setParam("start", start);
    offset = net.addBlock("Test/Constant", "offset");
    net.block(offset)->setParam("value", offsetValue);
    each = net.addBlock("Net/ForEach", "each");
    net.block(each)->setParam("net", foreachNet("add-each.inet"));
    link(net, seq, "values", each, "x");
    link(net, offset, "value", each, "offset");
  }
  Block& block() { return *net.block(each); }
};

}  // namespace

TEST(Lists, EveryTypeHasAListTypeAndListsAcceptWhatTheirElementsAccept) {
  auto& types = TypeRegistry::instance();
  ASSERT_TRUE(types.contains("image[]"));
  ASSERT_TRUE(types.contains("string[][]"));
  EXPECT_FALSE(types.contains("no-such-type[]"));
  EXPECT_EQ(types.info("image[]").name, "List of Image");
  EXPECT_EQ(types.info("image[]").color, types.info("image").color);
  EXPECT_TRUE(types.accepts("double[]", "double[]"));
  EXPECT_TRUE(types.accepts("double[]", "int[]")) << "double takes int, so double[] takes int[]";
  EXPECT_FALSE(types.accepts("int[]", "double[]"));
  EXPECT_FALSE(types.accepts("image[]", "double[]"));
  EXPECT_FALSE(types.accepts("image[]", "image")) << "one value is not a list";
  EXPECT_TRUE(types.accepts("double[]", type::Numbers)) << "numbers are a list of double";
  EXPECT_FALSE(types.accepts(type::Numbers, "double[]")) << "a numbers input reads a std::vector<double>";
  EXPECT_TRUE(types.accepts("any[]", "points2d[]"));
  EXPECT_TRUE(types.accepts("rect[]", type::Rects));
  EXPECT_EQ(elementTypeOf("image[]"), "image");
  EXPECT_EQ(elementTypeOf(type::Numbers), "double");
  EXPECT_EQ(elementTypeOf("image"), "");
}

TEST(Lists, ElementsOfAListAndOfATypeThatIsOne) {
  Value list = makeList(type::String, {Value::make<std::string>(type::String, "a"), Value::make<std::string>(type::String, "b")});
  EXPECT_STREQ(list.type(), "string[]");
  ASSERT_EQ(elementsOf(list).size(), 2u);
  EXPECT_EQ(elementsOf(list)[1].get<std::string>(), "b");
  EXPECT_EQ(list.describe(), "2 x string (first: a)");
  EXPECT_EQ(makeList(type::Image, {}).describe(), "empty list of image");
  Value numbers = Value::make<std::vector<double>>(type::Numbers, {1.5, -2});
  EXPECT_EQ(numbersOf(numbers), (std::vector<double>{1.5, -2}));
  try {
    elementsOf(Value::make<double>(type::Double, 1));
    ADD_FAILURE() << "a double is not a list";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "'double' is not a list")) << e.what();
  }
  // Shown as text, one element per line, and written so.
  EXPECT_EQ(viewAs(list, viewkind::Text).get<std::string>(), "0: a\n1: b\n");
  TempDir t;
  std::string warning;
  ASSERT_EQ(writeValue(list, t.file("list.txt"), warning), "");
  std::ifstream in(t.file("list.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "0: a\n1: b\n");
}

TEST(ForEach, PortsComeFromTheSubNetMappedInputsTakeLists) {
  AddEach a(3);
  Block& each = a.block();
  ASSERT_EQ(each.inputs().size(), 2u);
  EXPECT_EQ(each.inputs()[0].name, "x");
  EXPECT_EQ(each.inputs()[0].type, "double[]") << "mapped: the first input by default";
  EXPECT_EQ(each.inputs()[1].type, "double") << "not mapped: the same for every element";
  ASSERT_EQ(each.outputs().size(), 3u);
  EXPECT_EQ(each.outputs()[0].name, "y");
  EXPECT_EQ(each.outputs()[0].type, "double[]");
  EXPECT_EQ(each.outputs()[1].name, "indices");
  EXPECT_EQ(each.outputs()[2].name, "failed");
  ASSERT_TRUE(each.findParam("bias"));
  ASSERT_TRUE(each.findParam("fail-above"));
  EXPECT_TRUE(contains(each.findParam("bias")->doc, "Exposed from 'add.bias'"));
  EXPECT_TRUE(a.net.validate().empty()) << allProblems(a.net.validate());
}

TEST(ForEach, MapsEveryElementInInputOrderOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 8}) {
    AddEach a(40, 100, 0.5);
    a.block().setParam("bias", 10.0);
    RunOptions o;
    o.threads = threads;
    Executor ex(a.net, o);
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures) << allProblems(r.problems);
    std::vector<double> want, wantIdx;
    for (int i = 0; i < 40; ++i) {
      want.push_back(100 + i + 0.5 + 10);
      wantIdx.push_back(i);
    }
    EXPECT_EQ(numbersOf(a.block().output("y")), want) << threads << " threads";
    EXPECT_EQ(numbersOf(a.block().output("indices")), wantIdx);
    EXPECT_TRUE(elementsOf(a.block().output("failed")).empty());
    // An exposed parameter reaches every copy of the sub-net.
    a.block().setParam("bias", -1.0);
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    EXPECT_DOUBLE_EQ(numbersOf(a.block().output("y")).back(), 100 + 39 + 0.5 - 1);
    EXPECT_DOUBLE_EQ(numbersOf(a.block().output("y")).front(), 100 + 0.5 - 1);
  }
}

TEST(ForEach, AnEmptyListGivesEmptyLists) {
  AddEach a(0);
  Executor ex(a.net);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_TRUE(elementsOf(a.block().output("y")).empty());
  EXPECT_STREQ(a.block().output("y").type(), "double[]");
}

TEST(ForEach, AFailingElementIsNamedByIndexAndTheOthersComplete) {
  AddEach a(10);
  a.block().setParam("fail-above", 5.5);  // elements 6 .. 9 fail
  EventLog log;
  RunOptions o;
  o.threads = 2;
  o.log = &log;
  Executor ex(a.net, o);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  ASSERT_EQ(r.failures.size(), 1u);
  const std::string& text = r.failures[0].text;
  EXPECT_TRUE(contains(text, "4 of 10 elements")) << text;
  EXPECT_TRUE(contains(text, "element 6: ")) << text;
  EXPECT_TRUE(contains(text, "too large")) << text;
  EXPECT_FALSE(contains(text, "element 5:")) << text;

  a.block().setParamText("on-failure", "skip");
  r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << allProblems(r.failures);
  EXPECT_EQ(numbersOf(a.block().output("y")), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(numbersOf(a.block().output("indices")), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(numbersOf(a.block().output("failed")), (std::vector<double>{6, 7, 8, 9}));
  int warnings = 0;
  for (const auto& e : log.events())
    if (e.level == LogLevel::Warning && contains(e.text, "element ") && contains(e.text, "too large")) ++warnings;
  EXPECT_EQ(warnings, 4 + 4) << "each failed element, in both runs";
}

TEST(ForEach, ElementsRunAtTheSameTime) {
  Net net;
  const int seq = net.addBlock("Test/Sequence", "seq");
  net.block(seq)->setParam("count", std::int64_t{8});
  const int each = net.addBlock("Net/ForEach", "each");
  net.block(each)->setParam("net", foreachNet("overlap.inet"));
  link(net, seq, "values", each, "x");
  RunOptions o;
  o.threads = 2;
  o.incremental = false;
  // A busy machine may leave no second core free for a moment: up to five passes.
  double peak = 0;
  for (int pass = 0; pass < 5 && peak < 2; ++pass) {
    Executor ex(net, o);
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    for (double p : numbersOf(net.block(each)->output("peak"))) peak = std::max(peak, p);
  }
  EXPECT_GE(peak, 2) << "two elements ran at once on two threads";
  // Not parallel: one at a time.
  net.block(each)->setParam("parallel", false);
  Executor serial(net, o);
  ASSERT_EQ(serial.run().status, RunStatus::Done);
  for (double p : numbersOf(net.block(each)->output("peak"))) EXPECT_EQ(p, 1);
}

TEST(ForEach, ListsMappedTogetherMustBeAsLongAsEachOther) {
  AddEach a(5);
  a.block().setParam("map", std::string("x, offset"));
  ASSERT_EQ(a.block().inputs()[1].type, "double[]");
  a.net.removeBlock(a.offset);
  const int other = a.net.addBlock("Test/Sequence", "other");
  a.net.block(other)->setParam("count", std::int64_t{4});
  link(a.net, other, "values", a.each, "offset");
  Executor ex(a.net);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  EXPECT_TRUE(contains(r.failures[0].text, "input 'offset' has 4 elements but input 'x' has 5")) << r.failures[0].text;
  a.net.block(other)->setParam("count", std::int64_t{5});
  a.net.block(other)->setParam("start", 1000.0);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(numbersOf(a.block().output("y")), (std::vector<double>{1000, 1002, 1004, 1006, 1008}));
}

TEST(ForEach, BadSettingsAreProblemsThatNameThem) {
  AddEach a(3);
  a.block().setParam("map", std::string("x, z"));
  auto problems = allProblems(a.net.validate());
  EXPECT_TRUE(contains(problems, "parameter 'map' names 'z', which is no input of sub-net")) << problems;
  EXPECT_TRUE(contains(problems, "(its inputs: x, offset)")) << problems;

  Net net;
  const int each = net.addBlock("Net/ForEach", "each");
  EXPECT_TRUE(contains(allProblems(net.validate()), "parameter 'net' names no .inet file"));
  net.block(each)->setParam("net", foreachNet("no-such.inet"));
  problems = allProblems(net.validate());
  EXPECT_TRUE(contains(problems, "cannot load its sub-net")) << problems;
  EXPECT_TRUE(contains(problems, "no-such.inet")) << problems;
  // A sub-net without inputs has nothing to map over.
  TempDir t;
  const std::string none = t.write("none.inet", R"(<?xml version="1.0"?>
<inet version="1"><block id="1" type="Test/Constant" name="c"/></inet>)");
  net.block(each)->setParam("net", none);
  problems = allProblems(net.validate());
  EXPECT_TRUE(contains(problems, "has no Net/Input to map over")) << problems;
  // A value that is no list, fed where a list is mapped (an 'any' link).
  Net n2;
  const int c = n2.addBlock("Test/Constant", "c");
  const int e2 = n2.addBlock("Net/ForEach", "each");
  n2.block(e2)->setParam("net", foreachNet("overlap.inet"));
  EXPECT_EQ(n2.block(e2)->inputs()[0].type, "any[]");
  EXPECT_NE(n2.connect({c, "value", e2, "x", false}), "") << "a double is not a list";
}

TEST(ForEach, ListsFlowFromOneForEachIntoTheNext) {
  AddEach a(6, 1);
  const int second = a.net.addBlock("Net/ForEach", "second");
  a.net.block(second)->setParam("net", foreachNet("add-each.inet"));
  a.net.block(second)->setParam("bias", 100.0);
  link(a.net, a.each, "y", second, "x");
  link(a.net, a.offset, "value", second, "offset");
  Executor ex(a.net, {.threads = 2});
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(numbersOf(a.net.block(second)->output("y")), (std::vector<double>{101, 102, 103, 104, 105, 106}));
}

TEST(ForEach, CancelStopsEveryElement) {
  Net net;
  const int seq = net.addBlock("Test/Sequence", "seq");
  net.block(seq)->setParam("count", std::int64_t{6});
  const int each = net.addBlock("Net/ForEach", "each");
  net.block(each)->setParam("net", foreachNet("overlap.inet"));
  net.block(each)->setParam("ms", std::int64_t{60000});
  link(net, seq, "values", each, "x");
  Executor ex(net, {.threads = 2});
  auto f = ex.runAsync();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto start = std::chrono::steady_clock::now();
  ex.cancel();
  ASSERT_EQ(f.wait_for(std::chrono::seconds(20)), std::future_status::ready) << "the elements did not stop";
  EXPECT_EQ(f.get().status, RunStatus::Cancelled);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST(ForEach, SavedAndLoadedWithItsSettings) {
  AddEach a(4);
  a.block().setParam("bias", 2.0);
  a.block().setParamText("on-failure", "skip");
  a.block().setParam("parallel", false);
  const std::string text = saveNetToString(a.net);
  auto back = loadNetFromString(text, "foreach.inet", "");
  Block& each = *back->blockByName("each");
  EXPECT_EQ(each.param<double>("bias"), 2.0);
  EXPECT_EQ(each.param<int>("on-failure"), 1);
  EXPECT_FALSE(each.param<bool>("parallel"));
  Executor ex(*back);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(numbersOf(each.output("y")), (std::vector<double>{2, 3, 4, 5}));
}
