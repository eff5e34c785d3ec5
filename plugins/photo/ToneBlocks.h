#pragma once
#include "PhotoCommon.h"

namespace inet::photo {

/// Photo/ExposureFusion: cv::createMergeMertens()->process on a list of exposures.
INET_PHOTO_BLOCK(ExposureFusion, static constexpr In kImages{0, "images"};
                 static constexpr Out kResult{0, "image"}, kResult8{1, "image8"};);
/// Photo/Tonemap: cv::createTonemap / Drago / Reinhard / Mantiuk.
INET_PHOTO_BLOCK(Tonemap, static constexpr In kImage{0, "image"};
                 static constexpr Out kResult{0, "image"}, kResult8{1, "image8"};);
/// Photo/WhiteBalance: cv::xphoto's SimpleWB, GrayworldWB and LearningBasedWB.
INET_PHOTO_BLOCK(WhiteBalance, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::photo
