#pragma once
#include "FeaturesCommon.h"

namespace inet::features {

/// Features/HarrisCorners: cv::cornerHarris and the pixels whose response passes a relative level.
INET_FEATURES_BLOCK(HarrisCorners);
/// Features/ShiTomasiCorners: cv::goodFeaturesToTrack.
INET_FEATURES_BLOCK(ShiTomasiCorners);
/// Features/FAST: FAST corner keypoints (cv::FastFeatureDetector).
INET_FEATURES_BLOCK(Fast);

}  // namespace inet::features
