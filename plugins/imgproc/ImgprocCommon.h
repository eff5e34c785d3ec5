#pragma once
// Helpers shared by the blocks of the imgproc plug-in, beside the input checks of
// logicnet/Checks.h: the depths OpenCV's filters take, an output size limit, and the
// enumerations several blocks offer (borders, interpolation, depths).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::imgproc {

/// A block whose run() calls OpenCV. The blocks check their inputs first, so that a
/// configurator reads what to change; an OpenCV error that still gets through is reported
/// with the function that refused, instead of a bare exception text.
class CvBlock : public Block {
 public:
  void process(ProcessContext& ctx) final;

 protected:
  virtual void run(ProcessContext& ctx) = 0;
};

/// Declares a CvBlock class with the usual static describe() and run(). What follows the name
/// declares the class's port handles (logicnet/Ports.h), private:
///   INET_IMGPROC_BLOCK(Crop, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
#define INET_IMGPROC_BLOCK(Name, ...)       \
  class Name : public CvBlock {             \
    __VA_ARGS__                             \
                                            \
   public:                                  \
    static BlockInfo describe();            \
                                            \
   protected:                               \
    void run(ProcessContext& ctx) override; \
  }

/// The depths the resampling, pyramid, Gaussian and morphology functions of OpenCV take:
/// 8U, 16U, 16S, 32F and 64F (not 8S or 32S).
void requireFilterDepth(const ProcessContext& ctx, int i);

/// Throws an Error unless an output of `size` has at most 2^28 pixels (a gigabyte at four
/// channels): a typo in a size parameter is reported instead of exhausting the memory.
void requireOutputSize(cv::Size size);

/// Border extrapolation: the parameter and the OpenCV flag of its value. `constantFirst` puts
/// "constant" first (the default) instead of "reflect101"; `withWrap` offers "wrap", which the
/// filters do not support.
ParamSpec borderParam(bool constantFirst, bool withWrap);
int borderFlag(const Block& b);

/// Interpolation: the parameter and the OpenCV flag of its value. Without `withArea` it leaves
/// out "area", "linear_exact" and "nearest_exact", which only cv::resize offers.
ParamSpec interpolationParam(bool withArea, const std::string& def = "linear");
int interpolationFlag(const Block& b);

/// Output depth choices: "same", "8u", "8s", "16u", "16s", "32s", "32f", "64f" (or without
/// "same"); depthFlag() gives -1 for "same".
ParamSpec depthParam(const std::string& name, bool withSame, const std::string& def);
int depthFlag(const Block& b, const std::string& name);

}  // namespace inet::imgproc
