#pragma once
// Blocks that draw geometry on a copy of an image, for the Designer.

#include "VizCommon.h"

namespace inet::viz {

/// Draw/Points: a dot per 2-D point.
INET_VIZ_BLOCK(DrawPoints);
/// Draw/Keypoints: cv::drawKeypoints.
INET_VIZ_BLOCK(DrawKeypoints);
/// Draw/Lines: a line per segment.
INET_VIZ_BLOCK(DrawLines);
/// Draw/Circles: a circle per (x, y, r).
INET_VIZ_BLOCK(DrawCircles);
/// Draw/Rects: upright and rotated rectangles.
INET_VIZ_BLOCK(DrawRects);
/// Draw/Contours: cv::drawContours.
INET_VIZ_BLOCK(DrawContours);
/// Draw/Text: cv::putText.
INET_VIZ_BLOCK(DrawText);
/// Draw/Matches: cv::drawMatches.
INET_VIZ_BLOCK(DrawMatches);

}  // namespace inet::viz
