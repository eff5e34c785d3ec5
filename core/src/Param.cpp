#include "logicnet/Param.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace inet {

const char* toString(ParamKind kind) {
  switch (kind) {
    case ParamKind::Int: return "int";
    case ParamKind::Double: return "double";
    case ParamKind::Bool: return "bool";
    case ParamKind::Enum: return "enum";
    case ParamKind::String: return "string";
    case ParamKind::Path: return "path";
  }
  return "?";
}

ParamSpec ParamSpec::integer(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                             std::int64_t step) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Int;
  p.defaultValue = def;
  p.min = static_cast<double>(min);
  p.max = static_cast<double>(max);
  p.step = static_cast<double>(step);
  return p;
}

ParamSpec ParamSpec::real(std::string name, double def, double min, double max, double step) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Double;
  p.defaultValue = def;
  p.min = min;
  p.max = max;
  p.step = step;
  return p;
}

ParamSpec ParamSpec::boolean(std::string name, bool def) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Bool;
  p.defaultValue = def;
  p.min = 0;
  p.max = 1;
  return p;
}

ParamSpec ParamSpec::choice(std::string name, std::vector<std::string> choices, std::string def) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::Enum;
  if (def.empty() && !choices.empty()) def = choices.front();
  p.defaultValue = std::move(def);
  p.choices = std::move(choices);
  p.max = static_cast<double>(p.choices.size()) - 1;
  return p;
}

ParamSpec ParamSpec::text(std::string name, std::string def) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::String;
  p.defaultValue = std::move(def);
  return p;
}

ParamSpec ParamSpec::path(std::string name, std::string def, std::string filter) {
  ParamSpec p = text(std::move(name), std::move(def));
  p.kind = ParamKind::Path;
  p.fileFilter = std::move(filter);
  return p;
}

namespace {
std::string num(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string formatParam(const ParamValue& v) {
  if (auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (auto* d = std::get_if<double>(&v)) return num(*d);
  if (auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

std::optional<double> paramAsNumber(const ParamValue& v) {
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  return std::nullopt;
}

std::string ParamSpec::rangeText() const {
  switch (kind) {
    case ParamKind::Int:
    case ParamKind::Double: return "[" + num(min) + ", " + num(max) + "]";
    case ParamKind::Bool: return "true or false";
    case ParamKind::Enum: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case ParamKind::String: return "any text";
    case ParamKind::Path: return "a file path";
  }
  return {};
}

std::string ParamSpec::check(const ParamValue& v) const {
  switch (kind) {
    case ParamKind::Int: {
      auto* i = std::get_if<std::int64_t>(&v);
      if (!i) return "expects an integer " + rangeText() + ", got '" + formatParam(v) + "'";
      if (static_cast<double>(*i) < min || static_cast<double>(*i) > max)
        return std::to_string(*i) + " is outside " + rangeText();
      // An integer step above 1 is part of the range: odd kernel sizes are 1, 3, 5, ...
      auto st = static_cast<std::int64_t>(step), lo = static_cast<std::int64_t>(min);
      if (st > 1 && (*i - lo) % st != 0)
        return std::to_string(*i) + " is not in " + rangeText() + " in steps of " + std::to_string(st) + " from " +
               std::to_string(lo);
      return {};
    }
    case ParamKind::Double: {
      auto* d = std::get_if<double>(&v);
      if (!d) return "expects a number " + rangeText() + ", got '" + formatParam(v) + "'";
      if (!std::isfinite(*d)) return formatParam(v) + " is not a finite number";
      if (*d < min || *d > max) return num(*d) + " is outside " + rangeText();
      return {};
    }
    case ParamKind::Bool:
      if (!std::holds_alternative<bool>(v)) return "expects true or false, got '" + formatParam(v) + "'";
      return {};
    case ParamKind::Enum: {
      auto* s = std::get_if<std::string>(&v);
      if (!s) return "expects " + rangeText() + ", got '" + formatParam(v) + "'";
      for (const auto& c : choices)
        if (c == *s) return {};
      return "'" + *s + "' is not " + rangeText();
    }
    case ParamKind::String:
    case ParamKind::Path:
      if (!std::holds_alternative<std::string>(v)) return "expects text, got '" + formatParam(v) + "'";
      return {};
  }
  return {};
}

std::optional<ParamValue> ParamSpec::parse(std::string_view text, std::string& error) const {
  auto trimmed = text;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.front()))) trimmed.remove_prefix(1);
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) trimmed.remove_suffix(1);
  switch (kind) {
    case ParamKind::Int: {
      std::int64_t i = 0;
      auto r = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), i);
      if (trimmed.empty() || r.ec != std::errc() || r.ptr != trimmed.data() + trimmed.size()) {
        error = "'" + std::string(text) + "' is not an integer";
        return std::nullopt;
      }
      return ParamValue{i};
    }
    case ParamKind::Double: {
      double d = 0;
      auto r = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), d);
      if (trimmed.empty() || r.ec != std::errc() || r.ptr != trimmed.data() + trimmed.size()) {
        error = "'" + std::string(text) + "' is not a number";
        return std::nullopt;
      }
      return ParamValue{d};
    }
    case ParamKind::Bool:
      if (trimmed == "true" || trimmed == "1" || trimmed == "yes" || trimmed == "on") return ParamValue{true};
      if (trimmed == "false" || trimmed == "0" || trimmed == "no" || trimmed == "off") return ParamValue{false};
      error = "'" + std::string(text) + "' is not true or false";
      return std::nullopt;
    case ParamKind::Enum: {
      for (const auto& c : choices)
        if (c == trimmed) return ParamValue{c};
      error = "'" + std::string(text) + "' is not " + rangeText();
      return std::nullopt;
    }
    case ParamKind::String:
    case ParamKind::Path: return ParamValue{std::string(text)};
  }
  return std::nullopt;
}

ParamValue ParamSpec::fromNumber(double x) const {
  switch (kind) {
    case ParamKind::Int: return static_cast<std::int64_t>(std::llround(x));
    case ParamKind::Bool: return x != 0.0;
    case ParamKind::Enum: {
      auto i = static_cast<long>(std::lround(x));
      if (i >= 0 && i < static_cast<long>(choices.size())) return choices[static_cast<std::size_t>(i)];
      return std::string("#") + std::to_string(i);
    }
    default: return x;
  }
}

}  // namespace inet
