#pragma once
// Helpers shared by the blocks of the ximgproc plug-in, beside the input checks of
// logicnet/Checks.h: the base class that reports OpenCV's errors with the function that
// refused, and the checks of the optional guide images most ximgproc filters take.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::ximgproc {

/// A block whose run() calls OpenCV. The blocks check their inputs first, so that a
/// configurator reads what to change; an OpenCV error that still gets through is reported
/// with the function that refused, instead of a bare exception text.
class XimgprocBlock : public Block {
 public:
  void process(ProcessContext& ctx) final;

 protected:
  virtual void run(ProcessContext& ctx) = 0;
};

/// Declares an XimgprocBlock class with the usual static describe() and run(). What follows
/// the name declares the class's port handles (logicnet/Ports.h), private:
///   INET_XIMGPROC_BLOCK(Thinning, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
#define INET_XIMGPROC_BLOCK(Name, ...)      \
  class Name : public XimgprocBlock {       \
    __VA_ARGS__                             \
                                            \
   public:                                  \
    static BlockInfo describe();            \
                                            \
   protected:                               \
    void run(ProcessContext& ctx) override; \
  }

/// The image at input `i`, which must be 8-bit or 32-bit float with one of `channels` channels
/// (the depths most ximgproc filters take): "input 'image' must be 8-bit or 32-bit float, got ...".
const cv::Mat& require8uOr32f(const ProcessContext& ctx, int i, std::initializer_list<int> channels);

/// The port the filters take their guide from: the optional input `guide` when it is linked and
/// holds a non-empty image (checked to have the size of the image at input `image`), else
/// `image` itself, so that the image guides its own filtering.
int guidePort(const ProcessContext& ctx, int guide, int image);

/// True when the optional input `i` is linked and holds a non-empty image.
bool hasImage(const ProcessContext& ctx, int i);

}  // namespace inet::ximgproc
