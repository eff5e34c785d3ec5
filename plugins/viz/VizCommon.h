#pragma once
// Helpers shared by the visualisation blocks: input checks, the drawing canvas, colours.

#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"

namespace inet::viz {

/// Declares a block class with the usual static describe() and process(). What follows the name
/// declares the class's port handles (logicnet/Ports.h), private:
///   INET_VIZ_BLOCK(Blur, static constexpr In kImage{0, "image"}; static constexpr Out kResult{0, "image"};);
#define INET_VIZ_BLOCK(Name, ...)               \
  class Name : public Block {                   \
    __VA_ARGS__                                 \
                                                \
   public:                                      \
    static BlockInfo describe();                \
    void process(ProcessContext& ctx) override; \
  }


/// The image at input `i`: not empty, 8-bit, 1, 3 or 4 channels; otherwise an Error naming the port.
const cv::Mat& input8u(const ProcessContext& ctx, int i);

/// A new image to draw on: a BGR copy of a gray input, a copy of a BGR or BGRA one. Never the
/// input's pixels.
cv::Mat canvas(const ProcessContext& ctx, int i);

/// The input image as 3-channel BGR: shared when it is BGR already, converted otherwise.
cv::Mat asBgr(const ProcessContext& ctx, int i);

/// "#rrggbb" as an OpenCV BGR(A) colour with alpha 255; throws an Error naming the parameter.
cv::Scalar parseColor(const std::string& text, const std::string& param);

/// The colour parameter `name` of `b`.
cv::Scalar colorParam(const Block& b, const std::string& name);

/// The usual colour parameter, "#rrggbb".
ParamSpec colorSpec(const std::string& name, const std::string& def, const std::string& what);
/// Line thickness in pixels, 1 to 100.
ParamSpec thicknessSpec(std::int64_t def = 2);
/// Anti-aliased (LINE_AA) or 8-connected lines.
ParamSpec antialiasSpec();
int lineType(const Block& b);

}  // namespace inet::viz
