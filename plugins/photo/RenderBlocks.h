#pragma once
#include "PhotoCommon.h"

namespace inet::photo {

/// Photo/DetailEnhance: cv::detailEnhance.
INET_PHOTO_BLOCK(DetailEnhance, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Photo/EdgePreservingFilter: cv::edgePreservingFilter.
INET_PHOTO_BLOCK(EdgePreservingFilter, static constexpr In kImage{0, "image"};
                 static constexpr Out kResult{0, "image"};);
/// Photo/Stylization: cv::stylization.
INET_PHOTO_BLOCK(Stylization, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Photo/PencilSketch: cv::pencilSketch, a gray and a colour sketch.
INET_PHOTO_BLOCK(PencilSketch, static constexpr In kImage{0, "image"};
                 static constexpr Out kGray{0, "gray"}, kColor{1, "color"};);
/// Photo/Decolor: cv::decolor, contrast-preserving gray and colour boost.
INET_PHOTO_BLOCK(Decolor, static constexpr In kImage{0, "image"};
                 static constexpr Out kGray{0, "gray"}, kBoost{1, "color-boost"};);
/// Photo/OilPainting: cv::xphoto::oilPainting.
INET_PHOTO_BLOCK(OilPainting, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::photo
