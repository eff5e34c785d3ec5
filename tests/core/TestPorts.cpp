// Port handles and repeated inputs (logicnet/Ports.h): the registry checks a handle's place, a
// group's ports follow their parameter, a run reads the group, a file keeps its links.
#include <gtest/gtest.h>

#include "TestUtil.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"

using namespace inet;

namespace {

// Sums the numbers at its inputs 'term0' .. 'termN-1' (N = 'terms') plus the fixed 'base'.
class Sum : public Block {
  static constexpr In kBase{0, "base"};
  static constexpr InGroup kTerms{0, "term"};
  static constexpr Out kSum{0, "sum"}, kLinked{1, "linked"};

 public:
  static BlockInfo describe() {
    return BlockInfo("T/Sum", "base + the terms with a value.")
        .in(kBase, type::Double, "Start value")
        .repeatedIn(kTerms, type::Double, "Term {}", "terms", true)
        .out(kSum, type::Double, "The sum")
        .out(kLinked, type::Int, "Terms with a value")
        .param(ParamSpec::integer("terms", 2, 0, 100).withDoc("Number of terms"));
  }
  void process(ProcessContext& c) override {
    double s = c.number(kBase);
    std::int64_t n = 0;
    for (int k = 0; k < c.count(kTerms); ++k)
      if (c.has(kTerms[k])) s += c.number(kTerms[k]), ++n;
    c.out(kSum, s);
    c.out<std::int64_t>(kLinked, n);
  }
};

// One input per name in 'names', "value" first.
class Named : public Block {
  static constexpr In kValue{0, "value"};
  static constexpr InGroup kColumns{0, "column"};
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe() {
    return BlockInfo("T/Named", "Counts the named inputs with a value.")
        .in(kValue, type::Double, "A fixed input", true)
        .repeatedIn(kColumns, type::Double, "Column {}", "names", true)
        .out(kCount, type::Int, "Named inputs with a value")
        .param(ParamSpec::text("names", "a, b").withDoc("Input names"));
  }
  void process(ProcessContext& c) override {
    std::int64_t n = 0;
    for (int k = 0; k < c.count(kColumns); ++k) n += c.has(kColumns[k]);
    c.out<std::int64_t>(kCount, n);
  }
};

// Reads a member of its group that is not there.
class OutOfRange : public Block {
  static constexpr InGroup kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("T/OutOfRange", "Reads in5 of two.")
        .repeatedIn(kIn, type::Double, "In {}", "count", true)
        .out(kOut, type::Double, "Never")
        .param(ParamSpec::integer("count", 2, 0, 10));
  }
  void process(ProcessContext& c) override { c.out(kOut, c.number(kIn[5])); }
};

class Source : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe() {
    return BlockInfo("T/Source", "Its parameter.")
        .out(kValue, type::Double, "The value")
        .param(ParamSpec::real("value", 1, -1e6, 1e6))
        .flag(inet::Source);
  }
  void process(ProcessContext& c) override { c.out(kValue, param<double>("value")); }
};

std::string refusal(BlockRegistry& r, auto add) {
  try {
    add(r);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

struct Ports : ::testing::Test {
  BlockRegistry reg;
  void SetUp() override {
    reg.add<Sum>();
    reg.add<Named>();
    reg.add<OutOfRange>();
    reg.add<Source>();
  }
  static std::vector<std::string> names(const Block& b) {
    std::vector<std::string> v;
    for (const PortSpec& p : b.inputs()) v.push_back(p.name);
    return v;
  }
};

}  // namespace

namespace {
// Descriptions the registry refuses.
struct WrongPlace : Block {
  static constexpr In kA{0, "a"}, kB{2, "b"};
  static BlockInfo describe() { return BlockInfo("T/WrongPlace", "x").in(kA, type::Int, "").in(kB, type::Int, ""); }
  void process(ProcessContext&) override {}
};
struct WrongOutput : Block {
  static constexpr Out kX{1, "x"};
  static BlockInfo describe() { return BlockInfo("T/WrongOutput", "x").out(kX, type::Int, ""); }
  void process(ProcessContext&) override {}
};
struct FixedAfterGroup : Block {
  static constexpr InGroup kG{0, "g"};
  static constexpr In kA{0, "a"};
  static BlockInfo describe() {
    return BlockInfo("T/FixedAfterGroup", "x")
        .repeatedIn(kG, type::Int, "", "n")
        .in(kA, type::Int, "")
        .param(ParamSpec::integer("n", 1, 0, 5));
  }
  void process(ProcessContext&) override {}
};
struct NoCount : Block {
  static constexpr InGroup kG{0, "g"};
  static BlockInfo describe() { return BlockInfo("T/NoCount", "x").repeatedIn(kG, type::Int, "", "n"); }
  void process(ProcessContext&) override {}
};
struct Clash : Block {
  static constexpr In kA{0, "g1"};
  static constexpr InGroup kG{0, "g"};
  static BlockInfo describe() {
    return BlockInfo("T/Clash", "x")
        .in(kA, type::Int, "")
        .repeatedIn(kG, type::Int, "", "n")
        .param(ParamSpec::integer("n", 1, 0, 5));
  }
  void process(ProcessContext&) override {}
};
}  // namespace

TEST_F(Ports, RegistryChecksTheHandlesPlaces) {
  std::string why = refusal(reg, [](BlockRegistry& r) { r.add<WrongPlace>(); });
  EXPECT_NE(why.find("T/WrongPlace"), std::string::npos) << why;
  EXPECT_NE(why.find("\"b\""), std::string::npos) << why;
  EXPECT_NE(why.find("declared as input 1"), std::string::npos) << why;
  why = refusal(reg, [](BlockRegistry& r) { r.add<WrongOutput>(); });
  EXPECT_NE(why.find("output handle {1, \"x\"} is declared as output 0"), std::string::npos) << why;
  why = refusal(reg, [](BlockRegistry& r) { r.add<FixedAfterGroup>(); });
  EXPECT_NE(why.find("fixed inputs come first"), std::string::npos) << why;
  why = refusal(reg, [](BlockRegistry& r) { r.add<NoCount>(); });
  EXPECT_NE(why.find("need an integer or text parameter 'n'"), std::string::npos) << why;
  why = refusal(reg, [](BlockRegistry& r) { r.add<Clash>(); });
  EXPECT_NE(why.find("input 'g1' clashes with the repeated inputs 'g'"), std::string::npos) << why;
  EXPECT_EQ(reg.find("T/WrongPlace"), nullptr);
}

TEST_F(Ports, GroupFollowsItsParameter) {
  Net net(reg);
  int sum = net.addBlock("T/Sum", "sum");
  Block& b = *net.block(sum);
  EXPECT_EQ(names(b), (std::vector<std::string>{"base", "term0", "term1"}));
  EXPECT_EQ(b.inputs()[2].doc, "Term 1");
  const unsigned shape = b.shapeVersion();
  b.setParam("terms", std::int64_t{4});
  EXPECT_EQ(names(b), (std::vector<std::string>{"base", "term0", "term1", "term2", "term3"}));
  EXPECT_NE(b.shapeVersion(), shape);
  EXPECT_EQ(b.groupStart(0), 1);
  EXPECT_EQ(b.groupCount(0), 4);
  b.setParam("terms", std::int64_t{0});
  EXPECT_EQ(names(b), (std::vector<std::string>{"base"}));
  // The description lists the group once.
  const std::vector<PortSpec> doc = reg.find("T/Sum")->documentedInputs();
  ASSERT_EQ(doc.size(), 2u);
  EXPECT_EQ(doc[1].name, "term0 .. termN-1");
  EXPECT_EQ(doc[1].doc, "Term k (N = parameter 'terms')");
}

TEST_F(Ports, RunReadsTheGroupAndAFileKeepsItsLinks) {
  Net net(reg);
  int base = net.addBlock("T/Source", "base");
  int sum = net.addBlock("T/Sum", "sum");
  net.block(sum)->setParam("terms", std::int64_t{3});
  int a = net.addBlock("T/Source", "a"), c = net.addBlock("T/Source", "c");
  net.block(a)->setParam("value", 10.0);
  net.block(c)->setParam("value", 100.0);
  ASSERT_EQ(net.connect({base, "value", sum, "base"}), "");
  ASSERT_EQ(net.connect({a, "value", sum, "term0"}), "");
  ASSERT_EQ(net.connect({c, "value", sum, "term2"}), "");
  {
    Executor ex(net);
    ASSERT_EQ(ex.run().status, RunStatus::Done);
  }
  EXPECT_EQ(net.block(sum)->output("sum").get<double>(), 111.0);
  EXPECT_EQ(net.block(sum)->output("linked").get<std::int64_t>(), 2);

  const std::string text = saveNetToString(net);
  std::unique_ptr<Net> again = loadNetFromString(text, "sum.inet", "", reg);
  EXPECT_EQ(saveNetToString(*again), text);
  Executor ex(*again);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(again->blockByName("sum")->output("sum").get<double>(), 111.0);

  // Fewer terms: the link into term2 has no port any more, and validation says so.
  net.block(sum)->setParam("terms", std::int64_t{2});
  bool named = false;
  for (const Problem& p : net.validate()) named |= p.text.find("term2") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST_F(Ports, NamedGroupRefusesBadNamesAndKeepsItsPorts) {
  Net net(reg);
  int id = net.addBlock("T/Named", "named");
  Block& b = *net.block(id);
  EXPECT_EQ(names(b), (std::vector<std::string>{"value", "a", "b"}));
  EXPECT_EQ(b.inputs()[2].doc, "Column b");
  b.setParam("names", std::string("x, y ,z"));
  EXPECT_EQ(names(b), (std::vector<std::string>{"value", "x", "y", "z"}));
  EXPECT_TRUE(b.portsProblem().empty());
  for (const char* bad : {"x, x", "x,,y", "value", "bad name"}) {
    b.setParam("names", std::string(bad));
    EXPECT_EQ(names(b), (std::vector<std::string>{"value", "x", "y", "z"})) << bad;
    EXPECT_FALSE(b.portsProblem().empty()) << bad;
    bool reported = false;
    for (const Problem& p : net.validate())
      reported |= p.text.find("block 'named'") != std::string::npos && p.text.find("parameter 'names'") != std::string::npos;
    EXPECT_TRUE(reported) << bad;
  }
  b.setParam("names", std::string("q"));
  EXPECT_EQ(names(b), (std::vector<std::string>{"value", "q"}));
  EXPECT_TRUE(b.portsProblem().empty());
  EXPECT_EQ(reg.find("T/Named")->documentedInputs()[1].name, "(one per name in 'names')");
}

TEST_F(Ports, AMemberOutsideTheGroupFailsWithItsName) {
  Net net(reg);
  int id = net.addBlock("T/OutOfRange", "reader");
  Executor ex(net);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].blockId, id);
  EXPECT_NE(r.failures[0].text.find("has no input 'in5' (it has in0 .. in1)"), std::string::npos) << r.failures[0].text;
}
