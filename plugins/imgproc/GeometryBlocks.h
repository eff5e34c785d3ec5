#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Geometry/Resize: cv::resize to a size or by a factor.
INET_IMGPROC_BLOCK(Resize, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Geometry/Crop: a rectangle of the input, sharing its pixels.
INET_IMGPROC_BLOCK(Crop, static constexpr In kImage{0, "image"}; static constexpr In kRect{1, "rect"};
                   static constexpr Out kResult{0, "image"};);
/// Geometry/Flip: cv::flip.
INET_IMGPROC_BLOCK(Flip, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Geometry/Rotate: cv::rotate by a multiple of 90 degrees.
INET_IMGPROC_BLOCK(Rotate, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Geometry/RotateAngle: cv::warpAffine with cv::getRotationMatrix2D.
INET_IMGPROC_BLOCK(RotateAngle, static constexpr In kImage{0, "image"};
                   static constexpr Out kResult{0, "image"}, kMatrix{1, "matrix"};);
/// Geometry/Pad: cv::copyMakeBorder.
INET_IMGPROC_BLOCK(Pad, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Geometry/WarpAffine: cv::warpAffine with a 2x3 matrix input.
INET_IMGPROC_BLOCK(WarpAffine);
/// Geometry/WarpPerspective: cv::warpPerspective with a 3x3 matrix input.
INET_IMGPROC_BLOCK(WarpPerspective);
/// Geometry/Remap: cv::remap with map inputs.
INET_IMGPROC_BLOCK(Remap, static constexpr In kImage{0, "image"}, kMap1{1, "map1"}, kMap2{2, "map2"};
                   static constexpr Out kResult{0, "image"};);
/// Geometry/PyrDown: cv::pyrDown.
INET_IMGPROC_BLOCK(PyrDown, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Geometry/PyrUp: cv::pyrUp.
INET_IMGPROC_BLOCK(PyrUp, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::imgproc
