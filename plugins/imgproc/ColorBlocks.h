#pragma once
#include "logicnet/Block.h"

namespace inet::imgproc {

/// Color/ConvertColor: cv::cvtColor between the usual colour spaces.
class ConvertColor : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::imgproc
