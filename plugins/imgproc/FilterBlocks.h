#pragma once
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Filter/GaussianBlur: cv::GaussianBlur.
class GaussianBlur : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::imgproc
