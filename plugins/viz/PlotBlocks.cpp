#include "PlotBlocks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"

namespace inet::viz {

namespace {
std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

BlockInfo Plot::describe() {
  return BlockInfo("View/Plot",
                   "Draws a line plot of one column of a matrix against another: a feedback loop's history (the "
                   "parameter in column 0, the criterion in the last column) gives the criterion curve, as the "
                   "entropy curve of a threshold sweep. Rows whose values are not finite are left out. An optional "
                   "marker draws a vertical line at an x value, e.g. the value the loop chose.")
      .in(kData, type::Matrix, "Matrix with one row per point, at least 1 column, any numeric depth")
      .in(kMarker, type::Double, "Optional x value marked by a vertical line", true)
      .out(kImage, type::Image, "BGR plot image")
      .param(ParamSpec::integer("x-column", 0, -1, 1000)
                 .withDoc("Column of the x values; -1 uses the row number"))
      .param(ParamSpec::integer("y-column", -1, -1, 1000).withDoc("Column of the y values; -1 is the last column"))
      .param(ParamSpec::integer("width", 640, 160, 4096).withDoc("Image width in pixels"))
      .param(ParamSpec::integer("height", 360, 120, 4096).withDoc("Image height in pixels"))
      .param(colorSpec("color", "#1f77b4", "Colour of the curve"))
      .param(ParamSpec::boolean("points", false).withDoc("Also mark every point with a dot"))
      .param(ParamSpec::text("title", "").withDoc("Text drawn at the top; empty for none"))
      .flag(DesignerOnly);
}

void Plot::process(ProcessContext& ctx) {
  cv::Mat m;
  matrixInput(ctx, kData).convertTo(m, CV_64F);
  int xc = param<int>("x-column"), yc = param<int>("y-column");
  if (yc < 0) yc = m.cols - 1;
  if (m.rows > 0 && (yc >= m.cols || xc >= m.cols))
    throw Error("input 'data' has " + std::to_string(m.cols) + " column(s); 'x-column' is " + std::to_string(xc) +
                " and 'y-column' is " + std::to_string(yc));
  std::vector<cv::Point2d> pts;
  for (int r = 0; r < m.rows; ++r) {
    double x = xc < 0 ? r : m.at<double>(r, xc), y = m.at<double>(r, yc);
    if (std::isfinite(x) && std::isfinite(y)) pts.emplace_back(x, y);
  }
  std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x < b.x; });

  const int w = param<int>("width"), h = param<int>("height");
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 64, right = 16, top = param<std::string>("title").empty() ? 16 : 36, bottom = 36;
  const cv::Rect area(left, top, w - left - right, h - top - bottom);
  const cv::Scalar axis(60, 60, 60), grid(225, 225, 225);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  if (!param<std::string>("title").empty())
    cv::putText(img, param<std::string>("title"), {left, 24}, font, 0.55, axis, 1, cv::LINE_AA);

  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!pts.empty()) {
    x0 = x1 = pts.front().x;
    y0 = y1 = pts.front().y;
    for (const auto& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (ctx.has(kMarker) && std::isfinite(ctx.number(kMarker)))
    x0 = std::min(x0, ctx.number(kMarker)), x1 = std::max(x1, ctx.number(kMarker));
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 <= 0) y0 -= 0.5, y1 += 0.5;
  auto px = [&](double x) { return area.x + (x - x0) / (x1 - x0) * area.width; };
  auto py = [&](double y) { return area.y + area.height - (y - y0) / (y1 - y0) * area.height; };

  for (int i = 0; i <= 4; ++i) {  // grid lines and tick labels at fifths of each axis
    double fx = x0 + (x1 - x0) * i / 4, fy = y0 + (y1 - y0) * i / 4;
    int gx = static_cast<int>(std::lround(px(fx))), gy = static_cast<int>(std::lround(py(fy)));
    cv::line(img, {gx, area.y}, {gx, area.y + area.height}, grid, 1);
    cv::line(img, {area.x, gy}, {area.x + area.width, gy}, grid, 1);
    int base = 0;
    cv::Size ts = cv::getTextSize(label(fx), font, 0.4, 1, &base);
    cv::putText(img, label(fx), {gx - ts.width / 2, area.y + area.height + 16}, font, 0.4, axis, 1, cv::LINE_AA);
    ts = cv::getTextSize(label(fy), font, 0.4, 1, &base);
    cv::putText(img, label(fy), {area.x - ts.width - 6, gy + ts.height / 2}, font, 0.4, axis, 1, cv::LINE_AA);
  }
  cv::rectangle(img, area, axis, 1);

  const cv::Scalar color = colorParam(*this, "color");
  const int shift = 4;  // sub-pixel coordinates
  auto fixed = [&](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(px(p.x) * (1 << shift))), static_cast<int>(std::lround(py(p.y) * (1 << shift))));
  };
  for (std::size_t i = 1; i < pts.size(); ++i) cv::line(img, fixed(pts[i - 1]), fixed(pts[i]), color, 2, cv::LINE_AA, shift);
  if (param<bool>("points") || pts.size() == 1)
    for (const auto& p : pts) cv::circle(img, fixed(p), 3 << shift, color, cv::FILLED, cv::LINE_AA, shift);
  if (ctx.has(kMarker) && std::isfinite(ctx.number(kMarker))) {
    int mx = static_cast<int>(std::lround(px(ctx.number(kMarker))));
    cv::line(img, {mx, area.y}, {mx, area.y + area.height}, cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
    cv::putText(img, label(ctx.number(kMarker)), {std::min(mx + 4, w - 60), area.y + 14}, font, 0.45,
                cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
  }
  ctx.out(kImage, img);
}

}  // namespace inet::viz
