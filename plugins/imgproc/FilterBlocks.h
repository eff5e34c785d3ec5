#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Filter/GaussianBlur: cv::GaussianBlur.
class GaussianBlur : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kResult{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Filter/BoxFilter: cv::boxFilter.
INET_IMGPROC_BLOCK(BoxFilter, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Filter/MedianBlur: cv::medianBlur.
INET_IMGPROC_BLOCK(MedianBlur, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Filter/Bilateral: cv::bilateralFilter.
INET_IMGPROC_BLOCK(Bilateral, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Filter/Filter2D: cv::filter2D with a kernel input.
INET_IMGPROC_BLOCK(Filter2D, static constexpr In kImage{0, "image"}, kKernel{1, "kernel"};
                   static constexpr Out kResult{0, "image"};);
/// Filter/Sharpen: cv::filter2D with a 3x3 Laplacian sharpening kernel.
INET_IMGPROC_BLOCK(Sharpen, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Filter/UnsharpMask: unsharpMask().
INET_IMGPROC_BLOCK(UnsharpMask, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::imgproc
