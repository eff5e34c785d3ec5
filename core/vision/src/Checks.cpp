#include "logicnet/Checks.h"

#include <algorithm>
#include <cmath>

#include <algorithm>

namespace inet {

std::string describeMat(const cv::Mat& m) {
  if (m.empty()) return "an empty image";
  return std::to_string(m.cols) + "x" + std::to_string(m.rows) + " " + cv::typeToString(m.type());
}

std::string depthName(int depth) {
  static const char* names[] = {"8u", "8s", "16u", "16s", "32s", "32f", "64f", "16f"};
  return depth >= 0 && depth < 8 ? names[depth] : "depth " + std::to_string(depth);
}

std::string inputName(const ProcessContext& ctx, int i) {
  const auto& ins = ctx.block().inputs();
  return i >= 0 && static_cast<std::size_t>(i) < ins.size() ? ins[static_cast<std::size_t>(i)].name : "#" + std::to_string(i);
}

const cv::Mat& requireImage(const ProcessContext& ctx, int i) {
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.empty()) throw Error("input '" + inputName(ctx, i) + "' is empty");
  return m;
}

void requireDepth(const ProcessContext& ctx, int i, std::initializer_list<int> depths) {
  const cv::Mat& m = requireImage(ctx, i);
  if (std::find(depths.begin(), depths.end(), m.depth()) != depths.end()) return;
  std::string list;
  for (int d : depths) list += (list.empty() ? "" : ", ") + depthName(d);
  throw Error("input '" + inputName(ctx, i) + "' must have depth " + list + ", got " + describeMat(m));
}

void requireChannels(const ProcessContext& ctx, int i, std::initializer_list<int> channels) {
  const cv::Mat& m = requireImage(ctx, i);
  if (std::find(channels.begin(), channels.end(), m.channels()) != channels.end()) return;
  std::string list;
  for (int c : channels) list += (list.empty() ? "" : " or ") + std::to_string(c);
  throw Error("input '" + inputName(ctx, i) + "' must have " + list + " channel" +
              (channels.size() == 1 && *channels.begin() == 1 ? "" : "s") + ", got " + describeMat(m));
}

void requireDepth(const ProcessContext& ctx, int i, std::initializer_list<int> depths, const std::string& expected) {
  const cv::Mat& m = requireImage(ctx, i);
  if (std::find(depths.begin(), depths.end(), m.depth()) == depths.end())
    throw Error("input '" + inputName(ctx, i) + "' must be " + expected + ", got " + cv::typeToString(m.type()));
}

void requireChannels(const ProcessContext& ctx, int i, std::initializer_list<int> channels, const std::string& expected) {
  const cv::Mat& m = requireImage(ctx, i);
  if (std::find(channels.begin(), channels.end(), m.channels()) == channels.end())
    throw Error("input '" + inputName(ctx, i) + "' must be " + expected + ", got " + cv::typeToString(m.type()));
}

cv::Mat optionalMask(const ProcessContext& ctx, int i, const cv::Mat& image) {
  if (!ctx.has(i)) return {};
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.empty()) return {};
  if (m.type() != CV_8UC1)
    throw Error("input '" + inputName(ctx, i) + "' must be an 8-bit single-channel mask, got " + cv::typeToString(m.type()));
  if (m.size() != image.size())
    throw Error("input '" + inputName(ctx, i) + "' must have the size of the image (" + describeMat(image) + "), got " +
                describeMat(m));
  return m;
}

void requireType(const ProcessContext& ctx, int i, int type, const std::string& hint) {
  const cv::Mat& m = requireImage(ctx, i);
  if (m.type() == type) return;
  throw Error("input '" + inputName(ctx, i) + "' must be " + cv::typeToString(type) + ", got " + describeMat(m) +
              (hint.empty() ? "" : " (" + hint + ")"));
}

void requireSameSize(const ProcessContext& ctx, int a, int b) {
  const cv::Mat& ma = requireImage(ctx, a);
  const cv::Mat& mb = requireImage(ctx, b);
  if (ma.size() != mb.size())
    throw Error("inputs '" + inputName(ctx, a) + "' (" + describeMat(ma) + ") and '" + inputName(ctx, b) + "' (" +
                describeMat(mb) + ") must have the same size");
}

void requireSameSizeAndType(const ProcessContext& ctx, int a, int b) {
  requireSameSize(ctx, a, b);
  const cv::Mat& ma = ctx.in<cv::Mat>(a);
  const cv::Mat& mb = ctx.in<cv::Mat>(b);
  if (ma.type() != mb.type())
    throw Error("inputs '" + inputName(ctx, a) + "' (" + describeMat(ma) + ") and '" + inputName(ctx, b) + "' (" +
                describeMat(mb) + ") must have the same type");
}

cv::Mat tableToMat(const Table& t) {
  std::size_t cols = t.columns.size();
  for (const auto& r : t.rows) cols = std::max(cols, r.size());
  cv::Mat m(static_cast<int>(t.rows.size()), static_cast<int>(cols), CV_64F, cv::Scalar(std::nan("")));
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) m.at<double>(static_cast<int>(r), static_cast<int>(c)) = t.rows[r][c];
  return m;
}

cv::Mat matrixInput(const ProcessContext& ctx, int i) {
  const Value& v = ctx.value(i);
  if (v.is<Table>()) return tableToMat(v.get<Table>());
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.dims > 2 || m.channels() != 1)
    throw Error("input '" + inputName(ctx, i) + "' must be a single-channel matrix, got " + describeMat(m));
  return m;
}

}  // namespace inet
