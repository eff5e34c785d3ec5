#pragma once
// Sources that make images: constant images and test patterns for demos and tests.

#include "logicnet/Block.h"

namespace inet::io {

/// IO/ConstantImage: an image of one colour.
class ConstantImage : public Block {
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// IO/TestPattern: checkerboard, noise or gradient images.
class TestPattern : public Block {
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::io
