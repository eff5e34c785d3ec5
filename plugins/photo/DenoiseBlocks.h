#pragma once
#include "PhotoCommon.h"

namespace inet::photo {

/// Photo/Denoise: cv::fastNlMeansDenoising on a gray image.
INET_PHOTO_BLOCK(Denoise, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Photo/DenoiseColor: cv::fastNlMeansDenoisingColored on a BGR image.
INET_PHOTO_BLOCK(DenoiseColor, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::photo
