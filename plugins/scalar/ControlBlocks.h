#pragma once
// Control: choosing between values, counting passes, recording histories, formatting text.

#include <cstdint>
#include <deque>

#include "ScalarBlocks.h"

namespace inet::scalar {

/// Scalar/Select: one of two inputs, chosen by a boolean.
class Select : public Block {
  static constexpr In kCondition{0, "condition"}, kIfTrue{1, "if_true"}, kIfFalse{2, "if_false"};
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/FormatText: a number as text through a printf-style pattern.
class FormatText : public Block {
  static constexpr In kValue{0, "value"};
  static constexpr Out kText{0, "text"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/Counter: start, start + step, ... one value per pass.
class Counter : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { n_ = 0; }

 private:
  std::int64_t n_ = 0;
};

/// Scalar/History: the last values of a number, one per pass.
class History : public Block {
  static constexpr In kValue{0, "value"};
  static constexpr Out kValues{0, "values"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override {
    values_.clear();
    lastPass_ = -1;
  }

 private:
  std::deque<double> values_;
  std::int64_t lastPass_ = -1;
};

/// Checks a printf pattern for exactly one conversion of a number; returns "" when valid,
/// otherwise why not. `at` receives the position of the conversion character.
std::string checkNumberPattern(const std::string& pattern, std::size_t& at);

}  // namespace inet::scalar
