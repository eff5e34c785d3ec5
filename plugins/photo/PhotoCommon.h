#pragma once
// Helpers shared by the blocks of the photo plug-in, beside the input checks of
// logicnet/Checks.h: the base class that reports OpenCV's errors with the function that
// refused, and the checks of the masks and the 8-bit colour images most photo calls take.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"

namespace inet::photo {

/// A block whose run() calls OpenCV. The blocks check their inputs first, so that a
/// configurator reads what to change; an OpenCV error that still gets through is reported
/// with the function that refused, instead of a bare exception text.
class PhotoBlock : public Block {
 public:
  void process(ProcessContext& ctx) final;

 protected:
  virtual void run(ProcessContext& ctx) = 0;
};

/// Declares a PhotoBlock class with the usual static describe() and run(). What follows the
/// name declares the class's port handles (logicnet/Ports.h), private:
///   INET_PHOTO_BLOCK(Stylization, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
#define INET_PHOTO_BLOCK(Name, ...)         \
  class Name : public PhotoBlock {          \
    __VA_ARGS__                             \
                                            \
   public:                                  \
    static BlockInfo describe();            \
                                            \
   protected:                               \
    void run(ProcessContext& ctx) override; \
  }

/// The image at input `i`, which must be 8-bit with 3 channels (BGR): "input 'image' must be an
/// 8-bit BGR image (CV_8UC3), got CV_32FC3".
const cv::Mat& requireBgr8(const ProcessContext& ctx, int i);

/// The mask at input `mask`: 8-bit, one channel, the size of the image at input `image`.
/// Throws, naming the ports, otherwise.
const cv::Mat& requireMask(const ProcessContext& ctx, int mask, int image);

/// Throws, naming the port, when the mask at input `mask` has no non-zero pixel (there is
/// nothing to fill) or only non-zero pixels (nothing is known to fill from).
void requireSomeToFill(const ProcessContext& ctx, int mask, const cv::Mat& m);

}  // namespace inet::photo
