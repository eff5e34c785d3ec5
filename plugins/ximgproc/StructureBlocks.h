#pragma once
#include "XimgprocCommon.h"

namespace inet::ximgproc {

/// Morphology/Thinning: cv::ximgproc::thinning (Zhang-Suen or Guo-Hall).
INET_XIMGPROC_BLOCK(Thinning, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Edges/FastLineDetector: cv::ximgproc::createFastLineDetector()->detect.
INET_XIMGPROC_BLOCK(FastLineDetector, static constexpr In kImage{0, "image"};
                    static constexpr Out kSegments{0, "segments"}, kCount{1, "count"};);

}  // namespace inet::ximgproc
