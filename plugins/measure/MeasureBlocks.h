#pragma once
// Evaluators that summarise one image (or a list) in numbers: the sensors of feedback loops.

#include "logicnet/Block.h"

namespace inet::measure {

/// Measure/Histogram: cv::calcHist of one channel.
class Histogram : public Block {
  static constexpr In kImage{0, "image"}, kMask{1, "mask"};
  static constexpr Out kHistogram{0, "histogram"}, kMatrix{1, "matrix"}, kMode{2, "mode"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/Entropy: Shannon entropy of an 8-bit gray-level histogram.
class Entropy : public Block {
  static constexpr In kImage{0, "image"}, kMask{1, "mask"};
  static constexpr Out kEntropy{0, "entropy"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/HistogramEntropy: Shannon entropy of a histogram input.
class HistogramEntropy : public Block {
  static constexpr In kHistogram{0, "histogram"};
  static constexpr Out kEntropy{0, "entropy"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/MeanStdDev: cv::meanStdDev.
class MeanStdDev : public Block {
  static constexpr In kImage{0, "image"}, kMask{1, "mask"};
  static constexpr Out kMeans{0, "means"}, kStddevs{1, "stddevs"}, kMean{2, "mean"}, kStddev{3, "stddev"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/CountNonZero: cv::countNonZero and the area ratio.
class CountNonZero : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kCount{0, "count"}, kRatio{1, "ratio"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/Sharpness: variance of the Laplacian.
class Sharpness : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kSharpness{0, "sharpness"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/Contrast: RMS and Michelson contrast.
class Contrast : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kRms{0, "rms"}, kMichelson{1, "michelson"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Measure/CountItems: the number of elements of a list input.
class CountItems : public Block {
  static constexpr In kItems{0, "items"};
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::measure
