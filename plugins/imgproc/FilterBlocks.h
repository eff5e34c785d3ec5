#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Filter/GaussianBlur: cv::GaussianBlur.
class GaussianBlur : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Filter/BoxFilter: cv::boxFilter.
INET_IMGPROC_BLOCK(BoxFilter);
/// Filter/MedianBlur: cv::medianBlur.
INET_IMGPROC_BLOCK(MedianBlur);
/// Filter/Bilateral: cv::bilateralFilter.
INET_IMGPROC_BLOCK(Bilateral);
/// Filter/Filter2D: cv::filter2D with a kernel input.
INET_IMGPROC_BLOCK(Filter2D);
/// Filter/Sharpen: cv::filter2D with a 3x3 Laplacian sharpening kernel.
INET_IMGPROC_BLOCK(Sharpen);
/// Filter/UnsharpMask: unsharpMask().
INET_IMGPROC_BLOCK(UnsharpMask);

}  // namespace inet::imgproc
