#pragma once
#include "XimgprocCommon.h"

namespace inet::ximgproc {

/// Filter/GuidedFilter: cv::ximgproc::guidedFilter, guided by the image or a guide input.
INET_XIMGPROC_BLOCK(GuidedFilter, static constexpr In kImage{0, "image"}, kGuide{1, "guide"};
                    static constexpr Out kResult{0, "image"};);
/// Filter/DomainTransform: cv::ximgproc::dtFilter (NC, IC or RF).
INET_XIMGPROC_BLOCK(DomainTransform, static constexpr In kImage{0, "image"}, kGuide{1, "guide"};
                    static constexpr Out kResult{0, "image"};);
/// Filter/RollingGuidance: cv::ximgproc::rollingGuidanceFilter.
INET_XIMGPROC_BLOCK(RollingGuidance, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Filter/FastGlobalSmoother: cv::ximgproc::fastGlobalSmootherFilter.
INET_XIMGPROC_BLOCK(FastGlobalSmoother, static constexpr In kImage{0, "image"}, kGuide{1, "guide"};
                    static constexpr Out kResult{0, "image"};);
/// Filter/JointBilateral: cv::ximgproc::jointBilateralFilter.
INET_XIMGPROC_BLOCK(JointBilateral, static constexpr In kImage{0, "image"}, kJoint{1, "joint"};
                    static constexpr Out kResult{0, "image"};);
/// Filter/WeightedMedian: cv::ximgproc::weightedMedianFilter.
INET_XIMGPROC_BLOCK(WeightedMedian, static constexpr In kImage{0, "image"}, kJoint{1, "joint"}, kMask{2, "mask"};
                    static constexpr Out kResult{0, "image"};);

}  // namespace inet::ximgproc
