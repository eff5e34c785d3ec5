#pragma once
// Control: choosing between values, counting passes, recording histories, formatting text.

#include <cstdint>
#include <deque>

#include "ScalarBlocks.h"

namespace inet::scalar {

/// Scalar/Select: one of two inputs, chosen by a boolean.
INET_SCALAR_BLOCK(Select);
/// Scalar/FormatText: a number as text through a printf-style pattern.
INET_SCALAR_BLOCK(FormatText);

/// Scalar/Counter: start, start + step, ... one value per pass.
class Counter : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { n_ = 0; }

 private:
  std::int64_t n_ = 0;
};

/// Scalar/History: the last values of a number, one per pass.
class History : public Block {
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
