#include "ControlBlocks.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "logicnet/Payloads.h"

namespace inet::scalar {

BlockInfo Select::describe() {
  return BlockInfo("Scalar/Select",
                   "Passes on 'if_true' when 'condition' is true and 'if_false' otherwise; values of any type. "
                   "Only the chosen input needs a value.")
      .in(kCondition, type::Bool, "Which input to pass on")
      .in(kIfTrue, type::Any, "Passed on when the condition is true", true)
      .in(kIfFalse, type::Any, "Passed on when the condition is false", true)
      .out(kValue, type::Any, "The chosen input's value, shared, not copied");
}

void Select::process(ProcessContext& ctx) {
  bool c = ctx.number(kCondition) != 0;
  In chosen = c ? kIfTrue : kIfFalse;
  if (!ctx.has(chosen))
    throw Error(std::string("input '") + (c ? "if_true" : "if_false") + "' has no value, and 'condition' is " +
                (c ? "true" : "false"));
  ctx.setOutput(kValue, ctx.value(chosen));
}

BlockInfo Counter::describe() {
  return BlockInfo("Scalar/Counter",
                   "A stream of integers: start, start + step, start + 2 step, ... one per pass. With a limit the "
                   "stream ends after that many values; reset starts again at 'start'.")
      .out(kValue, type::Int, "start + n x step in pass n (from 0)")
      .param(ParamSpec::integer("start", 0, -1000000000000, 1000000000000).withDoc("First value"))
      .param(ParamSpec::integer("step", 1, -1000000000, 1000000000).withDoc("Added each pass (may be negative or 0)"))
      .param(ParamSpec::integer("limit", 0, 0, 1000000000000)
                 .withDoc("Number of values before the stream ends; 0 = endless"))
      .flag(Source | Stream);
}

void Counter::process(ProcessContext& ctx) {
  ctx.out(kValue, param<std::int64_t>("start") + n_ * param<std::int64_t>("step"));
  ++n_;
  auto limit = param<std::int64_t>("limit");
  if (limit > 0 && n_ >= limit) ctx.endOfStream();
}

BlockInfo History::describe() {
  return BlockInfo("Scalar/History",
                   "Records a number once per pass and outputs the last 'length' values, oldest first, e.g. for a "
                   "plot of a criterion over frames. Re-runs within one pass (feedback iterations) replace the "
                   "pass's value instead of adding one; reset clears the record.")
      .in(kValue, type::Double, "The number to record (double, int or bool)")
      .out(kValues, type::Numbers, "The recorded values, oldest first, at most 'length'")
      .out(kCount, type::Int, "Number of recorded values")
      .param(ParamSpec::integer("length", 100, 1, 1000000).withDoc("Most values kept; older ones are dropped"));
}

void History::process(ProcessContext& ctx) {
  double v = ctx.number(kValue);
  auto pass = static_cast<std::int64_t>(ctx.pass());
  if (pass == lastPass_ && !values_.empty())
    values_.back() = v;
  else
    values_.push_back(v);
  lastPass_ = pass;
  auto length = static_cast<std::size_t>(param<std::int64_t>("length"));
  while (values_.size() > length) values_.pop_front();
  ctx.out(kValues, Numbers(values_.begin(), values_.end()));
  ctx.out(kCount, static_cast<std::int64_t>(values_.size()));
}

std::string checkNumberPattern(const std::string& p, std::size_t& at) {
  int conversions = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (i + 1 < p.size() && p[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < p.size() && std::strchr("-+ #0", p[j])) ++j;
    std::size_t digits = 0;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j, ++digits;
    if (digits > 2) return "the width at position " + std::to_string(i) + " has more than 2 digits";
    if (j < p.size() && p[j] == '.') {
      ++j;
      digits = 0;
      while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j, ++digits;
      if (digits > 2) return "the precision at position " + std::to_string(i) + " has more than 2 digits";
    }
    if (j >= p.size()) return "the conversion at position " + std::to_string(i) + " is incomplete";
    if (!std::strchr("diouxXeEfFgGaA", p[j]))
      return std::string("'") + p[j] + "' at position " + std::to_string(j) +
             " is not a number conversion (one of d i o u x X e E f F g G a A)";
    at = j;
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    return "it must contain exactly one conversion such as %.3f or %d, found " + std::to_string(conversions) +
           " (write %% for a percent sign)";
  return {};
}

BlockInfo FormatText::describe() {
  return BlockInfo("Scalar/FormatText",
                   "Formats a number as text with a printf-style pattern such as \"area %.1f px\" or \"#%04d\": "
                   "exactly one conversion (d i o u x X for integers, the number rounded; e E f F g G a A for "
                   "reals), with optional flags, width and precision; %% writes a percent sign.")
      .in(kValue, type::Double, "The number (double, int or bool)")
      .out(kText, type::String, "The formatted text")
      .param(ParamSpec::text("pattern", "%.3f").withDoc("printf-style pattern with one number conversion"));
}

void FormatText::process(ProcessContext& ctx) {
  std::string pattern = param<std::string>("pattern");
  std::size_t at = 0;
  if (std::string why = checkNumberPattern(pattern, at); !why.empty())
    throw Error("parameter 'pattern' \"" + pattern + "\" is not valid: " + why);
  const char conv = pattern[at];
  const std::string spec = std::string("%") + conv;
  double v = ctx.number(kValue);
  bool integer = std::strchr("diouxX", conv) != nullptr;
  if (integer) {
    if (!std::isfinite(v)) throw Error("input 'value' is not finite and cannot be formatted with " + spec);
    if (conv != 'd' && conv != 'i' && v < 0)
      throw Error("input 'value' is negative (" + std::to_string(v) + "); " + spec + " needs a value >= 0");
    if (std::fabs(v) > 9.2e18) throw Error("input 'value' is too large for " + spec);
    pattern.insert(at, "ll");  // the number is passed as a (unsigned) long long
  }
  std::vector<char> buf(256);
  for (;;) {
    int n = 0;
    if (!integer)
      n = std::snprintf(buf.data(), buf.size(), pattern.c_str(), v);
    else if (conv == 'd' || conv == 'i')
      n = std::snprintf(buf.data(), buf.size(), pattern.c_str(), static_cast<long long>(std::llround(v)));
    else
      n = std::snprintf(buf.data(), buf.size(), pattern.c_str(), static_cast<unsigned long long>(std::llround(v)));
    if (n < 0) throw Error("parameter 'pattern' \"" + param<std::string>("pattern") + "\" could not be applied");
    if (static_cast<std::size_t>(n) < buf.size()) {
      ctx.out(kText, std::string(buf.data(), static_cast<std::size_t>(n)));
      return;
    }
    buf.resize(static_cast<std::size_t>(n) + 1);
  }
}

}  // namespace inet::scalar
