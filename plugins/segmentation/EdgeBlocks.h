#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Edges/Canny: cv::Canny.
class Canny : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Sobel: cv::Sobel.
class Sobel : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Scharr: cv::Scharr.
class Scharr : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Laplacian: cv::Laplacian.
class Laplacian : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::segmentation
