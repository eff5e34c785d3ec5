#pragma once
// Constants and arithmetic on single numbers.

#include "logicnet/Block.h"

namespace inet::scalar {

/// Scalar/Constant: a double parameter as an output.
class Constant : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/IntegerConstant: an integer parameter as an output.
class IntegerConstant : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/BoolConstant: a boolean parameter as an output.
class BoolConstant : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/Arithmetic: a op b.
class Arithmetic : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kResult{0, "result"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/UnaryMath: f(x).
class UnaryMath : public Block {
  static constexpr In kX{0, "x"};
  static constexpr Out kResult{0, "result"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/Compare: a op b as a boolean.
class Compare : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kResult{0, "result"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Scalar/Clamp: a value limited to [lo, hi].
class Clamp : public Block {
  static constexpr In kValueIn{0, "value"};
  static constexpr Out kValueOut{0, "value"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::scalar
