#pragma once
// Evaluators that summarise one image (or a list) in numbers: the sensors of feedback loops.

#include "logicnet/Block.h"

namespace inet::measure {

/// Declares a block class with the usual static describe() and process().
#define INET_MEASURE_BLOCK(Name)                \
  class Name : public Block {                   \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }

/// Measure/Histogram: cv::calcHist of one channel.
INET_MEASURE_BLOCK(Histogram);
/// Measure/Entropy: Shannon entropy of an 8-bit gray-level histogram.
INET_MEASURE_BLOCK(Entropy);
/// Measure/HistogramEntropy: Shannon entropy of a histogram input.
INET_MEASURE_BLOCK(HistogramEntropy);
/// Measure/MeanStdDev: cv::meanStdDev.
INET_MEASURE_BLOCK(MeanStdDev);
/// Measure/CountNonZero: cv::countNonZero and the area ratio.
INET_MEASURE_BLOCK(CountNonZero);
/// Measure/Sharpness: variance of the Laplacian.
INET_MEASURE_BLOCK(Sharpness);
/// Measure/Contrast: RMS and Michelson contrast.
INET_MEASURE_BLOCK(Contrast);
/// Measure/CountItems: the number of elements of a list input.
INET_MEASURE_BLOCK(CountItems);

}  // namespace inet::measure
