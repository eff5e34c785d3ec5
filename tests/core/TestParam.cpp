#include <gtest/gtest.h>

#include "TestUtil.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Param.h"

using namespace inet;
using inet::test::contains;

TEST(Param, IntegerRangeIsEnforcedWithAClearMessage) {
  auto p = ParamSpec::integer("value", 128, 0, 255);
  EXPECT_EQ(p.check(std::int64_t{255}), "");
  EXPECT_EQ(p.check(std::int64_t{300}), "300 is outside [0, 255]");
  EXPECT_EQ(p.check(std::int64_t{-1}), "-1 is outside [0, 255]");
  EXPECT_TRUE(contains(p.check(2.5), "expects an integer"));
  auto odd = ParamSpec::integer("ksize", 5, 1, 255, 2);
  EXPECT_EQ(odd.check(std::int64_t{7}), "");
  EXPECT_EQ(odd.check(std::int64_t{4}), "4 is not in [1, 255] in steps of 2 from 1");
}

TEST(Param, ParseRejectsTrailingGarbageAndWrongKinds) {
  std::string err;
  auto i = ParamSpec::integer("n", 0, -10, 10);
  EXPECT_EQ(std::get<std::int64_t>(*i.parse(" 7 ", err)), 7);
  EXPECT_FALSE(i.parse("7x", err));
  EXPECT_EQ(err, "'7x' is not an integer");
  EXPECT_FALSE(i.parse("", err));
  auto d = ParamSpec::real("d", 0, -1, 1);
  EXPECT_DOUBLE_EQ(std::get<double>(*d.parse("0.25", err)), 0.25);
  EXPECT_FALSE(d.parse("abc", err));
  auto b = ParamSpec::boolean("b", false);
  EXPECT_TRUE(std::get<bool>(*b.parse("true", err)));
  EXPECT_FALSE(std::get<bool>(*b.parse("0", err)));
  EXPECT_FALSE(b.parse("maybe", err));
  auto e = ParamSpec::choice("t", {"binary", "otsu"});
  EXPECT_EQ(std::get<std::string>(*e.parse("otsu", err)), "otsu");
  EXPECT_FALSE(e.parse("triangle", err));
  EXPECT_EQ(err, "'triangle' is not one of binary, otsu");
}

TEST(Param, DoublesFormatInShortestRoundTripForm) {
  EXPECT_EQ(formatParam(ParamValue{97.0}), "97");
  EXPECT_EQ(formatParam(ParamValue{0.1}), "0.1");
  EXPECT_EQ(formatParam(ParamValue{1.0 / 3}), "0.3333333333333333");
  EXPECT_EQ(formatParam(ParamValue{std::int64_t{-5}}), "-5");
  EXPECT_EQ(formatParam(ParamValue{true}), "true");
}

TEST(Param, BlockRefusesInvalidValuesNamingBlockParameterAndRange) {
  auto b = BlockRegistry::global().create("Segmentation/Threshold");
  ASSERT_TRUE(b);
  Net net;
  int id = net.addBlock(std::move(b), "threshold");
  Block& t = *net.block(id);
  try {
    t.setParam("value", 300.0);
    FAIL() << "300 was accepted";
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "threshold.value: 300 is outside [0, 255]");
  }
  EXPECT_DOUBLE_EQ(t.param<double>("value"), 128) << "a refused value must not change the parameter";
  EXPECT_THROW(t.setParamText("value", "ninety"), ParamError);
  try {
    t.setParam("level", 1.0);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_TRUE(contains(e.what(), "has no parameter 'level'"));
    EXPECT_TRUE(contains(e.what(), "value")) << "lists the parameters it does have";
  }
  t.setParamText("type", "binary_inv");
  EXPECT_EQ(t.param<int>("type"), 1);
  EXPECT_EQ(t.param<std::string>("type"), "binary_inv");
  t.setParam("value", std::int64_t{97});  // an integer for a double parameter is fine
  EXPECT_DOUBLE_EQ(t.param<double>("value"), 97);
}

TEST(Param, RegistryRefusesInconsistentDescriptions) {
  BlockRegistry r;
  struct NoCategory : Block {
    static BlockInfo describe() { return BlockInfo("Plain", "no category"); }
    void process(ProcessContext&) override {}
  };
  struct BadDefault : Block {
    static BlockInfo describe() {
      return BlockInfo("T/BadDefault", "x").param(ParamSpec::integer("n", 500, 0, 255));
    }
    void process(ProcessContext&) override {}
  };
  struct UnknownType : Block {
    static BlockInfo describe() { return BlockInfo("T/UnknownType", "x").in("a", "no-such-type", ""); }
    void process(ProcessContext&) override {}
  };
  struct DupPort : Block {
    static BlockInfo describe() {
      return BlockInfo("T/DupPort", "x").in("a", type::Int, "").in("a", type::Int, "");
    }
    void process(ProcessContext&) override {}
  };
  EXPECT_THROW(r.add<NoCategory>(), Error);
  EXPECT_THROW(r.add<BadDefault>(), Error);
  EXPECT_THROW(r.add<UnknownType>(), Error);
  EXPECT_THROW(r.add<DupPort>(), Error);
  struct Reserved : Block {
    static BlockInfo describe() { return BlockInfo("T/Reserved", "x").in("feedback", type::Double, ""); }
    void process(ProcessContext&) override {}
  };
  EXPECT_THROW(r.add<Reserved>(), Error);
  struct Fine : Block {
    static BlockInfo describe() { return BlockInfo("T/Fine", "x"); }
    void process(ProcessContext&) override {}
  };
  r.add<Fine>();
  EXPECT_THROW(r.add<Fine>(), Error) << "the same type twice";
}
