#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Morphology/Erode: cv::erode.
INET_IMGPROC_BLOCK(Erode);
/// Morphology/Dilate: cv::dilate.
INET_IMGPROC_BLOCK(Dilate);
/// Morphology/Open: cv::morphologyEx MORPH_OPEN.
INET_IMGPROC_BLOCK(Open);
/// Morphology/Close: cv::morphologyEx MORPH_CLOSE.
INET_IMGPROC_BLOCK(Close);
/// Morphology/Gradient: cv::morphologyEx MORPH_GRADIENT.
INET_IMGPROC_BLOCK(Gradient);
/// Morphology/TopHat: cv::morphologyEx MORPH_TOPHAT.
INET_IMGPROC_BLOCK(TopHat);
/// Morphology/BlackHat: cv::morphologyEx MORPH_BLACKHAT.
INET_IMGPROC_BLOCK(BlackHat);
/// Morphology/Skeleton: morphologicalSkeleton().
INET_IMGPROC_BLOCK(Skeleton, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::imgproc
