#pragma once
// Blocks that draw geometry on a copy of an image, for the Designer.

#include "VizCommon.h"

namespace inet::viz {

/// Draw/Points: a dot per 2-D point.
INET_VIZ_BLOCK(DrawPoints, static constexpr In kImage{0, "image"}, kPoints{1, "points"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Keypoints: cv::drawKeypoints.
INET_VIZ_BLOCK(DrawKeypoints, static constexpr In kImage{0, "image"}, kKeypoints{1, "keypoints"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Lines: a line per segment.
INET_VIZ_BLOCK(DrawLines, static constexpr In kImage{0, "image"}, kSegments{1, "segments"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Circles: a circle per (x, y, r).
INET_VIZ_BLOCK(DrawCircles, static constexpr In kImage{0, "image"}, kCircles{1, "circles"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Rects: upright and rotated rectangles.
INET_VIZ_BLOCK(DrawRects, static constexpr In kImage{0, "image"}, kRects{1, "rects"}, kRotatedRects{2, "rotatedrects"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Contours: cv::drawContours.
INET_VIZ_BLOCK(DrawContours, static constexpr In kImage{0, "image"}, kContours{1, "contours"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Text: cv::putText.
INET_VIZ_BLOCK(DrawText, static constexpr In kImage{0, "image"}, kText{1, "text"};
               static constexpr Out kResult{0, "image"};);
/// Draw/Matches: cv::drawMatches.
class DrawMatches : public Block {
  static constexpr In kImage1{0, "image1"}, kKeypoints1{1, "keypoints1"}, kImage2{2, "image2"},
      kKeypoints2{3, "keypoints2"}, kMatches{4, "matches"};
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::viz
