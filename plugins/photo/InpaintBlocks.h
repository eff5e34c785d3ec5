#pragma once
#include "PhotoCommon.h"

namespace inet::photo {

/// Photo/Inpaint: cv::inpaint (Telea or Navier-Stokes).
INET_PHOTO_BLOCK(Inpaint, static constexpr In kImage{0, "image"}, kMask{1, "mask"};
                 static constexpr Out kResult{0, "image"};);
/// Photo/InpaintFSR: cv::xphoto::inpaint (frequency selective reconstruction or shift-map).
INET_PHOTO_BLOCK(InpaintFSR, static constexpr In kImage{0, "image"}, kMask{1, "mask"};
                 static constexpr Out kResult{0, "image"};);
/// Photo/SeamlessClone: cv::seamlessClone (Poisson image editing).
INET_PHOTO_BLOCK(SeamlessClone, static constexpr In kSource{0, "source"}, kDestination{1, "destination"},
                 kMask{2, "mask"};
                 static constexpr Out kResult{0, "image"};);

}  // namespace inet::photo
