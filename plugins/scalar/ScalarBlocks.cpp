#include "ScalarBlocks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inet::scalar {

namespace {

constexpr double kLimit = 1e15;                            // parameter range of real constants
constexpr std::int64_t kIntLimit = std::int64_t{1} << 53;  // integers a double holds exactly

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

BlockInfo Constant::describe() {
  return BlockInfo("Scalar/Constant", "Outputs a fixed real number, e.g. a level or a factor for other blocks.")
      .out(kValue, type::Double, "The parameter 'value'")
      .param(ParamSpec::real("value", 0, -kLimit, kLimit, 0.1).withDoc("The number, -1e15 to 1e15"))
      .flag(Source);
}

void Constant::process(ProcessContext& ctx) { ctx.out(kValue, param<double>("value")); }

BlockInfo IntegerConstant::describe() {
  return BlockInfo("Scalar/IntegerConstant", "Outputs a fixed integer, e.g. a count or an index for other blocks.")
      .out(kValue, type::Int, "The parameter 'value'")
      .param(ParamSpec::integer("value", 0, -kIntLimit, kIntLimit).withDoc("The integer, -2^53 to 2^53"))
      .flag(Source);
}

void IntegerConstant::process(ProcessContext& ctx) { ctx.out(kValue, param<std::int64_t>("value")); }

BlockInfo BoolConstant::describe() {
  return BlockInfo("Scalar/BoolConstant", "Outputs a fixed true or false, e.g. to switch a Scalar/Select.")
      .out(kValue, type::Bool, "The parameter 'value'")
      .param(ParamSpec::boolean("value", false).withDoc("true or false"))
      .flag(Source);
}

void BoolConstant::process(ProcessContext& ctx) { ctx.out(kValue, param<bool>("value")); }

namespace {
enum ArithOp { Add, Subtract, Multiply, Divide, Power, Min, Max, Modulo, Atan2 };
}

BlockInfo Arithmetic::describe() {
  return BlockInfo("Scalar/Arithmetic",
                   "Combines two numbers: a + b, a - b, a * b, a / b, a ^ b, min, max, the remainder of a / b or "
                   "atan2(a, b). Input 'b' may be left unlinked, then the parameter 'b' is used.")
      .in(kA, type::Double, "First operand (a number: double, int or bool)")
      .in(kB, type::Double, "Second operand; when unlinked the parameter 'b' is used", true)
      .out(kResult, type::Double, "The result; a non-finite result is an error")
      .param(
          ParamSpec::choice("op", {"add", "subtract", "multiply", "divide", "power", "min", "max", "modulo", "atan2"})
              .withDoc("The operation")
              .withChoiceDocs({"a + b", "a - b", "a * b", "a / b (b must not be 0)",
                               "a to the power b (a negative a needs an integer b)", "the smaller of a and b",
                               "the larger of a and b", "remainder of a / b with the sign of a (std::fmod; b != 0)",
                               "angle of the point (b, a) in radians, -pi to pi"}))
      .param(ParamSpec::real("b", 1, -kLimit, kLimit, 0.1).withDoc("Second operand when input 'b' is unlinked"));
}

void Arithmetic::process(ProcessContext& ctx) {
  double a = ctx.number(kA);
  bool linked = ctx.has(kB);
  double b = linked ? ctx.number(kB) : param<double>("b");
  std::string bName = linked ? "input 'b'" : "parameter 'b'";
  double r = 0;
  switch (param<int>("op")) {
    case Add:
      r = a + b;
      break;
    case Subtract:
      r = a - b;
      break;
    case Multiply:
      r = a * b;
      break;
    case Divide:
      if (b == 0) throw Error("division by zero: " + bName + " is 0");
      r = a / b;
      break;
    case Power:
      if (a < 0 && std::trunc(b) != b)
        throw Error("input 'a' is negative (" + num(a) + ") and " + bName + " is not an integer (" + num(b) +
                    "): no real power");
      if (a == 0 && b < 0) throw Error("input 'a' is 0 and " + bName + " is negative: division by zero");
      r = std::pow(a, b);
      break;
    case Min:
      r = std::min(a, b);
      break;
    case Max:
      r = std::max(a, b);
      break;
    case Modulo:
      if (b == 0) throw Error("modulo by zero: " + bName + " is 0");
      r = std::fmod(a, b);
      break;
    case Atan2:
      r = std::atan2(a, b);
      break;
  }
  if (!std::isfinite(r))
    throw Error("the result of " + num(a) + " " + param<std::string>("op") + " " + num(b) + " is not a finite number");
  ctx.out(kResult, r);
}

namespace {
enum UnaryOp { Abs, Neg, Sqrt, Log, Exp, Floor, Ceil, Round, Sin, Cos };
}

BlockInfo UnaryMath::describe() {
  return BlockInfo("Scalar/UnaryMath",
                   "Applies a function to one number: abs, negation, square root, natural "
                   "logarithm, exponential, rounding, sine or cosine.")
      .in(kX, type::Double, "The argument (a number: double, int or bool)")
      .out(kResult, type::Double, "f(x); a non-finite result is an error")
      .param(ParamSpec::choice("op", {"abs", "neg", "sqrt", "log", "exp", "floor", "ceil", "round", "sin", "cos"})
                 .withDoc("The function")
                 .withChoiceDocs({"|x|", "-x", "square root (x >= 0)", "natural logarithm (x > 0)", "e to the x",
                                  "largest integer <= x", "smallest integer >= x",
                                  "nearest integer, halves away from zero", "sine of x in radians",
                                  "cosine of x in radians"}));
}

void UnaryMath::process(ProcessContext& ctx) {
  double x = ctx.number(kX), r = 0;
  switch (param<int>("op")) {
    case Abs:
      r = std::fabs(x);
      break;
    case Neg:
      r = -x;
      break;
    case Sqrt:
      if (x < 0) throw Error("input 'x' is " + num(x) + ": sqrt needs x >= 0");
      r = std::sqrt(x);
      break;
    case Log:
      if (x <= 0) throw Error("input 'x' is " + num(x) + ": log needs x > 0");
      r = std::log(x);
      break;
    case Exp:
      r = std::exp(x);
      break;
    case Floor:
      r = std::floor(x);
      break;
    case Ceil:
      r = std::ceil(x);
      break;
    case Round:
      r = std::round(x);
      break;
    case Sin:
      r = std::sin(x);
      break;
    case Cos:
      r = std::cos(x);
      break;
  }
  if (!std::isfinite(r))
    throw Error(param<std::string>("op") + " of input 'x' (" + num(x) + ") is not a finite number");
  ctx.out(kResult, r);
}

namespace {
enum CompareOp { Lt, Le, Eq, Ne, Ge, Gt };
}

BlockInfo Compare::describe() {
  return BlockInfo("Scalar/Compare",
                   "Compares two numbers and outputs true or false, e.g. to drive a Scalar/Select. 'eq' and 'ne' "
                   "treat numbers closer than 'tolerance' as equal.")
      .in(kA, type::Double, "Left operand (a number: double, int or bool)")
      .in(kB, type::Double, "Right operand (a number: double, int or bool)")
      .out(kResult, type::Bool, "The comparison's outcome")
      .param(ParamSpec::choice("op", {"lt", "le", "eq", "ne", "ge", "gt"})
                 .withDoc("The comparison")
                 .withChoiceDocs({"a < b", "a <= b", "a == b (|a - b| <= tolerance)", "a != b (|a - b| > tolerance)",
                                  "a >= b", "a > b"}))
      .param(ParamSpec::real("tolerance", 0, 0, kLimit, 0.001)
                 .withDoc("Largest difference that still counts as equal, for 'eq' and 'ne'; >= 0"));
}

void Compare::process(ProcessContext& ctx) {
  double a = ctx.number(kA), b = ctx.number(kB), tol = param<double>("tolerance");
  bool r = false;
  switch (param<int>("op")) {
    case Lt:
      r = a < b;
      break;
    case Le:
      r = a <= b;
      break;
    case Eq:
      r = std::fabs(a - b) <= tol;
      break;
    case Ne:
      r = !(std::fabs(a - b) <= tol);
      break;
    case Ge:
      r = a >= b;
      break;
    case Gt:
      r = a > b;
      break;
  }
  ctx.out(kResult, r);
}

BlockInfo Clamp::describe() {
  return BlockInfo("Scalar/Clamp", "Limits a number to the interval [lo, hi].")
      .in(kValueIn, type::Double, "The number (double, int or bool)")
      .out(kValueOut, type::Double, "lo if value < lo, hi if value > hi, else value")
      .param(ParamSpec::real("lo", 0, -kLimit, kLimit, 0.1).withDoc("Lower bound; must not exceed 'hi'"))
      .param(ParamSpec::real("hi", 1, -kLimit, kLimit, 0.1).withDoc("Upper bound; must not be below 'lo'"));
}

void Clamp::process(ProcessContext& ctx) {
  double lo = param<double>("lo"), hi = param<double>("hi");
  if (lo > hi) throw Error("parameter 'lo' (" + num(lo) + ") is greater than parameter 'hi' (" + num(hi) + ")");
  double v = ctx.number(kValueIn);
  if (std::isnan(v)) throw Error("input 'value' is not a number");
  ctx.out(kValueOut, std::clamp(v, lo, hi));
}

}  // namespace inet::scalar
