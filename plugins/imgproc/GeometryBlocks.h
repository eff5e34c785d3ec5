#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Geometry/Resize: cv::resize to a size or by a factor.
INET_IMGPROC_BLOCK(Resize);
/// Geometry/Crop: a rectangle of the input, sharing its pixels.
INET_IMGPROC_BLOCK(Crop);
/// Geometry/Flip: cv::flip.
INET_IMGPROC_BLOCK(Flip);
/// Geometry/Rotate: cv::rotate by a multiple of 90 degrees.
INET_IMGPROC_BLOCK(Rotate);
/// Geometry/RotateAngle: cv::warpAffine with cv::getRotationMatrix2D.
INET_IMGPROC_BLOCK(RotateAngle);
/// Geometry/Pad: cv::copyMakeBorder.
INET_IMGPROC_BLOCK(Pad);
/// Geometry/WarpAffine: cv::warpAffine with a 2x3 matrix input.
INET_IMGPROC_BLOCK(WarpAffine);
/// Geometry/WarpPerspective: cv::warpPerspective with a 3x3 matrix input.
INET_IMGPROC_BLOCK(WarpPerspective);
/// Geometry/Remap: cv::remap with map inputs.
INET_IMGPROC_BLOCK(Remap);
/// Geometry/PyrDown: cv::pyrDown.
INET_IMGPROC_BLOCK(PyrDown);
/// Geometry/PyrUp: cv::pyrUp.
INET_IMGPROC_BLOCK(PyrUp);

}  // namespace inet::imgproc
