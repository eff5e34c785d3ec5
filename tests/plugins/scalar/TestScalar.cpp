// The scalar and control blocks, each checked against the same computation in plain C++.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

using namespace inet;
using namespace inet::test;

TEST(Scalar, ConstantsOutputTheirParameter) {
  Harness d("Scalar/Constant");
  d.set("value", -2.75);
  ASSERT_TRUE(d.run()) << d.error();
  EXPECT_EQ(d.out<double>("value"), -2.75);
  Harness i("Scalar/IntegerConstant");
  i.set("value", std::int64_t{123456789012});
  ASSERT_TRUE(i.run()) << i.error();
  EXPECT_EQ(i.out<std::int64_t>("value"), 123456789012);
  Harness b("Scalar/BoolConstant");
  b.set("value", true);
  ASSERT_TRUE(b.run()) << b.error();
  EXPECT_EQ(b.out<bool>("value"), true);
  EXPECT_TRUE(b.block().info().has(Source));
  EXPECT_THROW(d.set("value", 1e16), ParamError);
}

TEST(Scalar, ArithmeticMatchesTheStandardLibrary) {
  struct Case {
    const char* op;
    double a, b, want;
  };
  const Case cases[] = {
      {"add", 2.5, 4, 6.5},
      {"subtract", 2.5, 4, -1.5},
      {"multiply", -3, 0.5, -1.5},
      {"divide", 7, 2, 3.5},
      {"power", 2, 10, 1024},
      {"power", -2, 3, -8},
      {"power", 9, 0.5, 3},
      {"min", 3, -1, -1},
      {"max", 3, -1, 3},
      {"modulo", 7.5, 2, std::fmod(7.5, 2)},
      {"modulo", -7, 3, std::fmod(-7.0, 3.0)},
      {"atan2", 1, -1, std::atan2(1.0, -1.0)},
  };
  for (const auto& c : cases) {
    Harness h("Scalar/Arithmetic");
    h.setText("op", c.op).input("a", c.a).input("b", c.b);
    ASSERT_TRUE(h.run()) << c.op << ": " << h.error();
    EXPECT_EQ(h.number("result"), c.want) << c.op << " " << c.a << " " << c.b;
  }
  // Integers and booleans are numbers too; an unlinked b falls back to the parameter.
  Harness h("Scalar/Arithmetic");
  h.setText("op", "multiply").set("b", 0.25).input("a", std::int64_t{6}, type::Int);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("result"), 1.5);
}

TEST(Scalar, ArithmeticRefusesUndefinedResultsNamingThePort) {
  struct Case {
    const char* op;
    double a, b;
    bool linkB;
    const char* message;
  };
  const Case cases[] = {
      {"divide", 1, 0, true, "division by zero: input 'b' is 0"},
      {"divide", 1, 0, false, "division by zero: parameter 'b' is 0"},
      {"modulo", 1, 0, true, "modulo by zero: input 'b' is 0"},
      {"power", -8, 0.5, true, "input 'a' is negative (-8) and input 'b' is not an integer (0.5)"},
      {"power", 0, -1, true, "input 'a' is 0 and input 'b' is negative"},
      {"multiply", 1e300, 1e300, true, "is not a finite number"},
  };
  for (const auto& c : cases) {
    Harness h("Scalar/Arithmetic");
    h.setText("op", c.op).input("a", c.a);
    if (c.linkB)
      h.input("b", c.b);
    else
      h.set("b", c.b);
    EXPECT_FALSE(h.run()) << c.op;
    EXPECT_TRUE(contains(h.error(), c.message)) << h.error();
  }
}

TEST(Scalar, UnaryMathMatchesTheStandardLibrary) {
  struct Case {
    const char* op;
    double x, want;
  };
  const Case cases[] = {
      {"abs", -2.5, 2.5},          {"neg", 4, -4},
      {"sqrt", 2, std::sqrt(2.0)}, {"log", 10, std::log(10.0)},
      {"exp", 1.5, std::exp(1.5)}, {"floor", -1.5, -2},
      {"ceil", -1.5, -1},          {"round", 2.5, 3},
      {"round", -2.5, -3},         {"sin", 0.7, std::sin(0.7)},
      {"cos", 0.7, std::cos(0.7)},
  };
  for (const auto& c : cases) {
    Harness h("Scalar/UnaryMath");
    h.setText("op", c.op).input("x", c.x);
    ASSERT_TRUE(h.run()) << c.op << ": " << h.error();
    EXPECT_EQ(h.number("result"), c.want) << c.op << " " << c.x;
  }
  for (auto [op, x, msg] : {std::tuple{"sqrt", -1.0, "input 'x' is -1: sqrt needs x >= 0"},
                            {"log", 0.0, "input 'x' is 0: log needs x > 0"},
                            {"exp", 1000.0, "exp of input 'x' (1000) is not a finite number"}}) {
    Harness h("Scalar/UnaryMath");
    h.setText("op", op).input("x", x);
    EXPECT_FALSE(h.run()) << op;
    EXPECT_TRUE(contains(h.error(), msg)) << h.error();
  }
}

TEST(Scalar, CompareMatchesTheOperators) {
  const double pairs[][2] = {{1, 2}, {2, 2}, {3, 2}, {-0.0, 0.0}};
  for (const auto& p : pairs) {
    double a = p[0], b = p[1];
    std::pair<const char*, bool> ops[] = {{"lt", a < b},  {"le", a <= b}, {"eq", a == b},
                                          {"ne", a != b}, {"ge", a >= b}, {"gt", a > b}};
    for (auto [op, want] : ops) {
      Harness h("Scalar/Compare");
      h.setText("op", op).input("a", a).input("b", b);
      ASSERT_TRUE(h.run()) << h.error();
      EXPECT_EQ(h.out<bool>("result"), want) << a << " " << op << " " << b;
    }
  }
  Harness h("Scalar/Compare");
  h.setText("op", "eq").set("tolerance", 0.01).input("a", 1.0).input("b", 1.005);
  ASSERT_TRUE(h.run());
  EXPECT_TRUE(h.out<bool>("result")) << "within the tolerance";
  h.setText("op", "ne");
  ASSERT_TRUE(h.run());
  EXPECT_FALSE(h.out<bool>("result"));
  EXPECT_THROW(h.set("tolerance", -1.0), ParamError);
}

TEST(Scalar, ClampMatchesStdClamp) {
  for (double v : {-5.0, 0.0, 0.3, 1.0, 7.0}) {
    Harness h("Scalar/Clamp");
    h.set("lo", 0.0).set("hi", 1.0).input("value", v);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.number("value"), std::clamp(v, 0.0, 1.0));
  }
  Harness h("Scalar/Clamp");
  h.set("lo", 2.0).set("hi", 1.0).input("value", 1.5);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "parameter 'lo' (2) is greater than parameter 'hi' (1)")) << h.error();
}

TEST(Scalar, SelectPassesTheChosenValueOnly) {
  cv::Mat a(4, 4, CV_8UC1, cv::Scalar(1)), b(4, 4, CV_8UC1, cv::Scalar(2));
  for (bool c : {true, false}) {
    Harness h("Scalar/Select");
    h.input("condition", c).input("if_true", a, type::Image).input("if_false", b, type::Image);
    ASSERT_TRUE(h.run()) << h.error();
    const cv::Mat& got = h.out<cv::Mat>("value");
    EXPECT_EQ(got.data, (c ? a : b).data) << "shared, not copied";
    EXPECT_STREQ(h.output("value").type(), type::Image);
  }
  // Only the chosen input needs a value.
  Harness one("Scalar/Select");
  one.input("condition", false).input("if_false", std::string("no"), type::String);
  ASSERT_TRUE(one.run()) << one.error();
  EXPECT_EQ(one.out<std::string>("value"), "no");
  Harness missing("Scalar/Select");
  missing.input("condition", true).input("if_false", 3.0, type::Double);
  EXPECT_FALSE(missing.run());
  EXPECT_TRUE(contains(missing.error(), "input 'if_true' has no value, and 'condition' is true")) << missing.error();
}

TEST(Scalar, CounterCountsPassesAndEndsAtItsLimit) {
  Harness h("Scalar/Counter");
  h.set("start", std::int64_t{10}).set("step", std::int64_t{-3}).set("limit", std::int64_t{4});
  EXPECT_TRUE(h.block().info().has(Source | Stream));
  for (int n = 0; n < 4; ++n) {
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_EQ(h.out<std::int64_t>("value"), 10 - 3 * n);
    EXPECT_EQ(h.result().endOfStream, n == 3) << n;
  }
  h.block().reset();
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.out<std::int64_t>("value"), 10) << "reset starts again";
  EXPECT_FALSE(h.result().endOfStream);
  Harness endless("Scalar/Counter");
  for (int n = 0; n < 50; ++n) {
    ASSERT_TRUE(endless.run());
    EXPECT_FALSE(endless.result().endOfStream);
  }
  EXPECT_EQ(endless.out<std::int64_t>("value"), 49);
}

TEST(Scalar, HistoryKeepsTheLastValuesOncePerPass) {
  Harness h("Scalar/History");
  h.set("length", std::int64_t{3});
  Numbers want;
  for (int n = 0; n < 5; ++n) {
    h.input("value", n * 1.5);
    ASSERT_TRUE(h.run()) << h.error();
    want.push_back(n * 1.5);
    if (want.size() > 3) want.erase(want.begin());
    EXPECT_EQ(h.out<Numbers>("values"), want) << n;
    EXPECT_EQ(h.number("count"), static_cast<double>(want.size()));
  }
  h.block().reset();
  h.input("value", std::int64_t{7}, type::Int);
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.out<Numbers>("values"), Numbers{7.0}) << "reset clears";
}

TEST(Scalar, FormatTextMatchesSnprintf) {
  auto printf1 = [](const char* f, auto v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, f, v);
    return std::string(buf);
  };
  struct Case {
    const char* pattern;
    double v;
    std::string want;
  };
  const Case cases[] = {
      {"%.3f", 3.14159, printf1("%.3f", 3.14159)},
      {"area %8.2e px", 12345.678, printf1("area %8.2e px", 12345.678)},
      {"#%04d", 41.6, printf1("#%04lld", 42LL)},
      {"%x", 255, printf1("%llx", 255ULL)},
      {"100%% at %+g", 0.5, printf1("100%% at %+g", 0.5)},
      {"%-6i|", -3.2, printf1("%-6lli|", -3LL)},
  };
  for (const auto& c : cases) {
    Harness h("Scalar/FormatText");
    h.set("pattern", std::string(c.pattern)).input("value", c.v);
    ASSERT_TRUE(h.run()) << c.pattern << ": " << h.error();
    EXPECT_EQ(h.out<std::string>("text"), c.want) << c.pattern;
  }
  Harness big("Scalar/FormatText");
  big.set("pattern", std::string("%99.90f")).input("value", 1.0);
  ASSERT_TRUE(big.run()) << big.error();
  EXPECT_EQ(big.out<std::string>("text"), printf1("%99.90f", 1.0)) << "longer than the first buffer";
}

TEST(Scalar, FormatTextRefusesPatternsAndValuesItCannotFormat) {
  for (auto [pattern, msg] : {std::pair{"%s", "'s' at position 1 is not a number conversion"},
                              {"%d and %f", "exactly one conversion such as %.3f or %d, found 2"},
                              {"plain", "found 0"},
                              {"%5", "is incomplete"},
                              {"%*d", "'*' at position 1 is not a number conversion"},
                              {"%lf", "'l' at position 1"},
                              {"%123f", "width at position 0 has more than 2 digits"}}) {
    Harness h("Scalar/FormatText");
    h.set("pattern", std::string(pattern)).input("value", 1.0);
    EXPECT_FALSE(h.run()) << pattern;
    EXPECT_TRUE(contains(h.error(), "parameter 'pattern' \"" + std::string(pattern) + "\" is not valid")) << h.error();
    EXPECT_TRUE(contains(h.error(), msg)) << h.error();
  }
  Harness neg("Scalar/FormatText");
  neg.set("pattern", std::string("%x")).input("value", -1.0);
  EXPECT_FALSE(neg.run());
  EXPECT_TRUE(contains(neg.error(), "input 'value' is negative")) << neg.error();
  Harness inf("Scalar/FormatText");
  inf.set("pattern", std::string("%d")).input("value", HUGE_VAL);
  EXPECT_FALSE(inf.run());
  EXPECT_TRUE(contains(inf.error(), "input 'value' is not finite")) << inf.error();
}

TEST(Scalar, NumericInputsRefuseOtherTypes) {
  for (auto [type, port] : {std::pair{"Scalar/Arithmetic", "a"},
                            {"Scalar/UnaryMath", "x"},
                            {"Scalar/Compare", "a"},
                            {"Scalar/Clamp", "value"},
                            {"Scalar/History", "value"},
                            {"Scalar/FormatText", "value"}}) {
    Harness h(type);
    h.input(port, std::string("abc"), inet::type::String);
    if (std::string(type) == "Scalar/Compare") h.input("b", 1.0);
    EXPECT_FALSE(h.run()) << type;
    EXPECT_TRUE(contains(h.error(), std::string("input '") + port + "' expects double, got string")) << h.error();
  }
}

TEST(Scalar, ParametersOutsideTheirRangeAreRefused) {
  auto refuses = [](const char* type, const char* param, const ParamValue& v) {
    auto b = BlockRegistry::global().create(type);
    EXPECT_THROW(b->setParam(param, v), ParamError) << type << "." << param;
  };
  refuses("Scalar/IntegerConstant", "value", std::int64_t{1} << 60);
  refuses("Scalar/Counter", "limit", std::int64_t{-1});
  refuses("Scalar/History", "length", std::int64_t{0});
  refuses("Scalar/Compare", "op", std::string("<"));
  refuses("Scalar/Arithmetic", "op", std::string("root"));
}
