#pragma once
#include "ImgprocCommon.h"
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Color/ConvertColor: cv::cvtColor between the usual colour spaces.
class ConvertColor : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Color/SplitChannels: cv::split into outputs c0..c3.
INET_IMGPROC_BLOCK(SplitChannels);
/// Color/MergeChannels: cv::merge of inputs c0..c3.
INET_IMGPROC_BLOCK(MergeChannels);
/// Color/InRange: cv::inRange with a lower and upper bound per channel.
INET_IMGPROC_BLOCK(InRange);
/// Color/EqualizeHist: cv::equalizeHist.
INET_IMGPROC_BLOCK(EqualizeHist);
/// Color/CLAHE: cv::createCLAHE()->apply().
INET_IMGPROC_BLOCK(Clahe);
/// Color/GammaLUT: cv::LUT with a gamma curve.
INET_IMGPROC_BLOCK(GammaLut);
/// Color/WhiteBalance: gray-world white balance (grayWorld()).
INET_IMGPROC_BLOCK(WhiteBalance);

}  // namespace inet::imgproc
