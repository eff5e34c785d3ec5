#pragma once
#include "logicnet/Block.h"

namespace inet::segmentation {

/// Segmentation/ConnectedComponents: cv::connectedComponentsWithStats.
class ConnectedComponents : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kLabels{0, "labels"}, kCount{1, "count"}, kAreas{2, "areas"}, kBoxes{3, "boxes"},
      kCentroids{4, "centroids"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/DistanceTransform: cv::distanceTransform.
class DistanceTransform : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/Watershed: cv::watershed on a copy of the markers.
class Watershed : public Block {
  static constexpr In kImage{0, "image"}, kMarkersIn{1, "markers"};
  static constexpr Out kMarkersOut{0, "markers"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/FloodFill: cv::floodFill on a copy of the image.
class FloodFill : public Block {
  static constexpr In kImageIn{0, "image"};
  static constexpr Out kImageOut{0, "image"}, kMask{1, "mask"}, kArea{2, "area"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Segmentation/GrabCut: cv::grabCut initialised with a rectangle.
class GrabCut : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kMask{0, "mask"}, kLabels{1, "labels"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::segmentation
