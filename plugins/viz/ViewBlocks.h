#pragma once
// Blocks that turn images into views for the Designer: colour maps, side by side, overlays.

#include "VizCommon.h"

namespace inet::viz {

/// View/ColorMap: cv::applyColorMap, with other depths normalised to 8 bits first.
INET_VIZ_BLOCK(ColorMap);
/// View/SideBySide: two images next to each other at one height.
INET_VIZ_BLOCK(SideBySide);
/// View/Overlay: a mask tinted over an image.
INET_VIZ_BLOCK(Overlay);

}  // namespace inet::viz
