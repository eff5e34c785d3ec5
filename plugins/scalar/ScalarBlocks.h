#pragma once
// Constants and arithmetic on single numbers.

#include "logicnet/Block.h"

namespace inet::scalar {

/// Declares a block class with the usual static describe() and process().
#define INET_SCALAR_BLOCK(Name)                 \
  class Name : public Block {                   \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

/// Scalar/Constant: a double parameter as an output.
INET_SCALAR_BLOCK(Constant);
/// Scalar/IntegerConstant: an integer parameter as an output.
INET_SCALAR_BLOCK(IntegerConstant);
/// Scalar/BoolConstant: a boolean parameter as an output.
INET_SCALAR_BLOCK(BoolConstant);
/// Scalar/Arithmetic: a op b.
INET_SCALAR_BLOCK(Arithmetic);
/// Scalar/UnaryMath: f(x).
INET_SCALAR_BLOCK(UnaryMath);
/// Scalar/Compare: a op b as a boolean.
INET_SCALAR_BLOCK(Compare);
/// Scalar/Clamp: a value limited to [lo, hi].
INET_SCALAR_BLOCK(Clamp);

}  // namespace inet::scalar
