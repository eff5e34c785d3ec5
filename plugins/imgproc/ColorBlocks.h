#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Color/ConvertColor: cv::cvtColor between the usual colour spaces.
class ConvertColor : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kResult{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Color/SplitChannels: cv::split into outputs c0..c3.
INET_IMGPROC_BLOCK(SplitChannels, static constexpr In kImage{0, "image"};
                   static constexpr Out kC0{0, "c0"}, kC1{1, "c1"}, kC2{2, "c2"}, kC3{3, "c3"};);
/// Color/MergeChannels: cv::merge of inputs c0..c3.
INET_IMGPROC_BLOCK(MergeChannels, static constexpr In kC0{0, "c0"}, kC1{1, "c1"}, kC2{2, "c2"}, kC3{3, "c3"};
                   static constexpr Out kImage{0, "image"};);
/// Color/InRange: cv::inRange with a lower and upper bound per channel.
INET_IMGPROC_BLOCK(InRange, static constexpr In kImage{0, "image"}; static constexpr Out kMask{0, "mask"};);
/// Color/EqualizeHist: cv::equalizeHist.
INET_IMGPROC_BLOCK(EqualizeHist, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Color/CLAHE: cv::createCLAHE()->apply().
INET_IMGPROC_BLOCK(Clahe, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Color/GammaLUT: cv::LUT with a gamma curve.
INET_IMGPROC_BLOCK(GammaLut, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
/// Color/WhiteBalance: gray-world white balance (grayWorld()).
INET_IMGPROC_BLOCK(WhiteBalance, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);

}  // namespace inet::imgproc
