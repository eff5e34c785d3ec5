#pragma once
// The static saliency detectors of OpenCV's saliency module.

#include "AnalysisCommon.h"

namespace inet::analysis {

#define INET_SALIENCY_PORTS                    \
  static constexpr In kImage{0, "image"};      \
  static constexpr Out kSaliency{0, "saliency"}; \
  static constexpr Out kBinary{1, "binary"};

/// Saliency/SpectralResidual: cv::saliency::StaticSaliencySpectralResidual (Hou and Zhang, 2007).
INET_ANALYSIS_BLOCK(SpectralResidual, INET_SALIENCY_PORTS);
/// Saliency/FineGrained: cv::saliency::StaticSaliencyFineGrained (Montabone and Soto, 2010).
INET_ANALYSIS_BLOCK(FineGrained, INET_SALIENCY_PORTS);

#undef INET_SALIENCY_PORTS

}  // namespace inet::analysis
