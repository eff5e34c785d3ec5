#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Arithmetic/Add: cv::add (saturating).
INET_IMGPROC_BLOCK(Add);
/// Arithmetic/Subtract: cv::subtract (saturating).
INET_IMGPROC_BLOCK(Subtract);
/// Arithmetic/AbsDiff: cv::absdiff.
INET_IMGPROC_BLOCK(AbsDiff);
/// Arithmetic/Multiply: cv::multiply with a scale.
INET_IMGPROC_BLOCK(Multiply);
/// Arithmetic/AddWeighted: cv::addWeighted.
INET_IMGPROC_BLOCK(AddWeighted);
/// Arithmetic/Min: cv::min.
INET_IMGPROC_BLOCK(Min);
/// Arithmetic/Max: cv::max.
INET_IMGPROC_BLOCK(Max);
/// Arithmetic/Normalize: cv::normalize.
INET_IMGPROC_BLOCK(Normalize, static constexpr In kImage{0, "image"}, kMask{1, "mask"};
                   static constexpr Out kResult{0, "image"};);
/// Arithmetic/ConvertDepth: cv::Mat::convertTo.
INET_IMGPROC_BLOCK(ConvertDepth, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Arithmetic/ApplyMask: cv::Mat::copyTo with a mask onto a constant background.
INET_IMGPROC_BLOCK(ApplyMask, static constexpr In kImage{0, "image"}, kMask{1, "mask"};
                   static constexpr Out kResult{0, "image"};);
/// Arithmetic/BitwiseAnd: cv::bitwise_and.
INET_IMGPROC_BLOCK(BitwiseAnd);
/// Arithmetic/BitwiseOr: cv::bitwise_or.
INET_IMGPROC_BLOCK(BitwiseOr);
/// Arithmetic/BitwiseXor: cv::bitwise_xor.
INET_IMGPROC_BLOCK(BitwiseXor);
/// Arithmetic/BitwiseNot: cv::bitwise_not.
INET_IMGPROC_BLOCK(BitwiseNot, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::imgproc
