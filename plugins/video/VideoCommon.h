#pragma once
// Shared by the blocks of the video plug-in.

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"  // the input checks: requireImage, requireDepth, optionalMask, ...

namespace inet::video {

/// Declares a block class with the usual static describe() and process(). What follows the name
/// declares the class's port handles (logicnet/Ports.h), private:
///   INET_VIDEO_BLOCK(Blur, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
#define INET_VIDEO_BLOCK(Name, ...)             \
  class Name : public Block {                   \
    __VA_ARGS__                                 \
                                                \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

}  // namespace inet::video
