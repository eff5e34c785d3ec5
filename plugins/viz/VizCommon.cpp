#include "VizCommon.h"

#include "logicnet/Checks.h"

#include <cctype>
#include <opencv2/imgproc.hpp>

namespace inet::viz {

const cv::Mat& input8u(const ProcessContext& ctx, int i) {
  requireDepth(ctx, i, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, i, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
  return ctx.in<cv::Mat>(i);
}

cv::Mat canvas(const ProcessContext& ctx, int i) {
  const cv::Mat& in = input8u(ctx, i);
  cv::Mat out;
  if (in.channels() == 1)
    cv::cvtColor(in, out, cv::COLOR_GRAY2BGR);
  else
    out = in.clone();
  return out;
}

cv::Mat asBgr(const ProcessContext& ctx, int i) {
  const cv::Mat& in = input8u(ctx, i);
  if (in.channels() == 3) return in;
  cv::Mat out;
  cv::cvtColor(in, out, in.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
  return out;
}

cv::Scalar parseColor(const std::string& t, const std::string& param) {
  bool ok = t.size() == 7 && t[0] == '#';
  for (std::size_t i = 1; ok && i < 7; ++i) ok = std::isxdigit(static_cast<unsigned char>(t[i])) != 0;
  if (!ok)
    throw Error("parameter '" + param + "': '" + t + "' is not a colour; write #rrggbb in hex, e.g. #ff0000 for red");
  auto byte = [&](std::size_t at) { return static_cast<double>(std::stoi(t.substr(at, 2), nullptr, 16)); };
  return cv::Scalar(byte(5), byte(3), byte(1), 255);
}

cv::Scalar colorParam(const Block& b, const std::string& name) { return parseColor(b.param<std::string>(name), name); }

ParamSpec colorSpec(const std::string& name, const std::string& def, const std::string& what) {
  return ParamSpec::text(name, def).withDoc(what + ", as #rrggbb in hex (red, green, blue 00 to ff)");
}

ParamSpec thicknessSpec(std::int64_t def) {
  return ParamSpec::integer("thickness", def, 1, 100).withDoc("Line thickness in pixels, 1 to 100");
}

ParamSpec antialiasSpec() {
  return ParamSpec::boolean("antialias", false).withDoc("Smooth (anti-aliased) lines instead of 8-connected ones");
}

int lineType(const Block& b) { return b.param<bool>("antialias") ? cv::LINE_AA : cv::LINE_8; }

}  // namespace inet::viz
