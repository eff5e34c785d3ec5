#pragma once
#include "FeaturesCommon.h"

namespace inet::features {

/// Features/ORB: oriented FAST keypoints with rotated BRIEF descriptors (cv::ORB).
INET_FEATURES_BLOCK(Orb);
/// Features/AKAZE: accelerated KAZE keypoints and descriptors (cv::AKAZE).
INET_FEATURES_BLOCK(Akaze);
/// Features/SIFT: scale-invariant feature transform (cv::SIFT).
INET_FEATURES_BLOCK(Sift);
/// Features/BRISK: binary robust invariant scalable keypoints (cv::BRISK).
INET_FEATURES_BLOCK(Brisk);

}  // namespace inet::features
