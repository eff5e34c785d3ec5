#pragma once
#include "XimgprocCommon.h"

namespace inet::ximgproc {

/// Segmentation/NiblackThreshold: cv::ximgproc::niBlackThreshold (Niblack, Sauvola, Wolf, NICK).
INET_XIMGPROC_BLOCK(NiblackThreshold, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Segmentation/Superpixels: cv::ximgproc::createSuperpixelSLIC (SLIC, SLICO, MSLIC).
INET_XIMGPROC_BLOCK(Superpixels, static constexpr In kImage{0, "image"};
                    static constexpr Out kLabels{0, "labels"}, kCount{1, "count"}, kContours{2, "contours"};);
/// Segmentation/GraphSegmentation: cv::ximgproc::segmentation::createGraphSegmentation.
INET_XIMGPROC_BLOCK(GraphSegmentation, static constexpr In kImage{0, "image"};
                    static constexpr Out kLabels{0, "labels"}, kCount{1, "count"};);

}  // namespace inet::ximgproc
