#pragma once
#include "logicnet/Block.h"

namespace inet::io {

/// IO/LoadImage: reads one image file (colour, gray or unchanged).
class LoadImage : public Block {
  static constexpr In kPath{0, "path"};
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// IO/SaveImage: writes its input to an image file, losslessly unless the format is lossy.
class SaveImage : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kPath{0, "path"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::io
