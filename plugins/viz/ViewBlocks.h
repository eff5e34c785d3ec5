#pragma once
// Blocks that turn images into views for the Designer: colour maps, side by side, overlays.

#include "VizCommon.h"

namespace inet::viz {

/// View/ColorMap: cv::applyColorMap, with other depths normalised to 8 bits first.
INET_VIZ_BLOCK(ColorMap, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// View/SideBySide: two images next to each other at one height.
INET_VIZ_BLOCK(SideBySide, static constexpr In kLeft{0, "left"}, kRight{1, "right"};
               static constexpr Out kImage{0, "image"};);
/// View/Overlay: a mask tinted over an image.
INET_VIZ_BLOCK(Overlay, static constexpr In kImage{0, "image"}, kMask{1, "mask"};
               static constexpr Out kResult{0, "image"};);

}  // namespace inet::viz
