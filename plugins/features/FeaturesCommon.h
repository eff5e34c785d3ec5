#pragma once
// Shared by the blocks of the features plug-in.

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"  // the input checks: requireImage, requireDepth, optionalMask, ...

namespace inet::features {

/// Declares a block class with the usual static describe() and process().
#define INET_FEATURES_BLOCK(Name)               \
  class Name : public Block {                   \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

}  // namespace inet::features
