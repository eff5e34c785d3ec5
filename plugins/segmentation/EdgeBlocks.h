#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Edges/Canny: cv::Canny.
class Canny : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kEdges{0, "edges"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Sobel: cv::Sobel.
class Sobel : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Scharr: cv::Scharr.
class Scharr : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Edges/Laplacian: cv::Laplacian.
class Laplacian : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::segmentation
