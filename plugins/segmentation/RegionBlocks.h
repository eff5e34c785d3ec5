#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Segmentation/ConnectedComponents: cv::connectedComponentsWithStats.
class ConnectedComponents : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/DistanceTransform: cv::distanceTransform.
class DistanceTransform : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/Watershed: cv::watershed on a copy of the markers.
class Watershed : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/FloodFill: cv::floodFill on a copy of the image.
class FloodFill : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/GrabCut: cv::grabCut initialised with a rectangle.
class GrabCut : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::segmentation
