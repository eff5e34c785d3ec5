#pragma once
#include "FeaturesCommon.h"

namespace inet::features {

/// Features/MatchDescriptors: brute-force descriptor matching with ratio test or cross check.
INET_FEATURES_BLOCK(MatchDescriptors);
/// Features/FindHomography: cv::findHomography over matched keypoints.
INET_FEATURES_BLOCK(FindHomography);
/// Features/MatchTemplate: cv::matchTemplate and the best match.
INET_FEATURES_BLOCK(MatchTemplate);
/// Features/TransformPoints: cv::perspectiveTransform of 2-D points by a 3x3 matrix.
INET_FEATURES_BLOCK(TransformPoints);

}  // namespace inet::features
