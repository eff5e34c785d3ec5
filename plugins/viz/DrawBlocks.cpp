#include "DrawBlocks.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"

namespace inet::viz {

namespace {
const char* kImageDoc = "Image to draw on, 8-bit gray, BGR or BGRA (not modified)";
const char* kOutDoc = "A copy of the image with the drawing; gray images become BGR";

cv::Point rounded(const cv::Point2f& p) { return {cvRound(p.x), cvRound(p.y)}; }
}  // namespace

BlockInfo DrawPoints::describe() {
  return BlockInfo("Draw/Points", "Draws a dot (a circle) at each 2-D point, on a copy of the image.")
      .in(kImage, type::Image, kImageDoc)
      .in(kPoints, type::Points2D, "Points in pixel coordinates (rounded to whole pixels)")
      .out(kResult, type::Image, kOutDoc)
      .param(colorSpec("color", "#ff0000", "Colour of the dots"))
      .param(ParamSpec::integer("radius", 3, 1, 100).withDoc("Dot radius in pixels, 1 to 100"))
      .param(ParamSpec::boolean("filled", true).withDoc("Filled dots; otherwise rings of 'thickness'"))
      .param(thicknessSpec(1))
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawPoints::process(ProcessContext& ctx) {
  cv::Mat out = canvas(ctx, kImage);
  const auto& pts = ctx.in<Points2D>(kPoints);
  cv::Scalar color = colorParam(*this, "color");
  int radius = param<int>("radius"), thick = param<bool>("filled") ? cv::FILLED : param<int>("thickness");
  int lt = lineType(*this);
  for (const auto& p : pts) cv::circle(out, rounded(p), radius, color, thick, lt);
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawKeypoints::describe() {
  return BlockInfo("Draw/Keypoints",
                   "Draws feature keypoints on a copy of the image (cv::drawKeypoints): a small circle each, or "
                   "with 'rich' a circle of the keypoint's size with a line showing its orientation.")
      .in(kImage, type::Image, kImageDoc)
      .in(kKeypoints, type::KeyPoints, "Keypoints in pixel coordinates of the image")
      .out(kResult, type::Image, kOutDoc)
      .param(colorSpec("color", "#00ff00", "Colour of the keypoints"))
      .param(ParamSpec::boolean("rich", false).withDoc("Show each keypoint's size and orientation"))
      .flag(DesignerOnly);
}

void DrawKeypoints::process(ProcessContext& ctx) {
  const cv::Mat& in = input8u(ctx, kImage);
  const auto& kps = ctx.in<KeyPoints>(kKeypoints);
  cv::Mat out;  // drawKeypoints writes a new image: gray converted, colour copied
  cv::drawKeypoints(in, kps, out, colorParam(*this, "color"),
                    param<bool>("rich") ? cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS : cv::DrawMatchesFlags::DEFAULT);
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawLines::describe() {
  return BlockInfo("Draw/Lines", "Draws each line segment (x1 y1 x2 y2) on a copy of the image.")
      .in(kImage, type::Image, kImageDoc)
      .in(kSegments, type::Segments, "Segments in pixel coordinates (rounded to whole pixels)")
      .out(kResult, type::Image, kOutDoc)
      .param(colorSpec("color", "#ff0000", "Colour of the lines"))
      .param(thicknessSpec())
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawLines::process(ProcessContext& ctx) {
  cv::Mat out = canvas(ctx, kImage);
  const auto& segs = ctx.in<Segments>(kSegments);
  cv::Scalar color = colorParam(*this, "color");
  int thick = param<int>("thickness"), lt = lineType(*this);
  for (const auto& s : segs) cv::line(out, rounded({s[0], s[1]}), rounded({s[2], s[3]}), color, thick, lt);
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawCircles::describe() {
  return BlockInfo("Draw/Circles",
                   "Draws each circle (x, y, radius), optionally with its centre, on a copy of the image.")
      .in(kImage, type::Image, kImageDoc)
      .in(kCircles, type::Circles, "Circles in pixel coordinates (rounded to whole pixels)")
      .out(kResult, type::Image, kOutDoc)
      .param(colorSpec("color", "#00ff00", "Colour of the circles"))
      .param(thicknessSpec())
      .param(ParamSpec::boolean("filled", false).withDoc("Filled discs instead of outlines"))
      .param(ParamSpec::boolean("centers", true).withDoc("Mark each centre with a filled dot of radius 2 pixels"))
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawCircles::process(ProcessContext& ctx) {
  cv::Mat out = canvas(ctx, kImage);
  const auto& circles = ctx.in<Circles>(kCircles);
  cv::Scalar color = colorParam(*this, "color");
  int thick = param<bool>("filled") ? cv::FILLED : param<int>("thickness"), lt = lineType(*this);
  bool centers = param<bool>("centers");
  for (const auto& c : circles) {
    if (!(c[2] >= 0)) throw Error("input 'circles' has a negative radius " + std::to_string(c[2]));
    cv::Point centre = rounded({c[0], c[1]});
    cv::circle(out, centre, cvRound(c[2]), color, thick, lt);
    if (centers) cv::circle(out, centre, 2, color, cv::FILLED, lt);
  }
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawRects::describe() {
  return BlockInfo("Draw/Rects",
                   "Draws upright rectangles and rotated rectangles on a copy of the image; link either input or "
                   "both.")
      .in(kImage, type::Image, kImageDoc)
      .in(kRects, type::Rects, "Upright rectangles in pixels", true)
      .in(kRotatedRects, type::RotatedRects, "Rotated rectangles (corners rounded to whole pixels)", true)
      .out(kResult, type::Image, kOutDoc)
      .param(colorSpec("color", "#ffff00", "Colour of the rectangles"))
      .param(thicknessSpec())
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawRects::process(ProcessContext& ctx) {
  if (!ctx.has(kRects) && !ctx.has(kRotatedRects)) throw Error("link input 'rects' or 'rotatedrects' (or both)");
  cv::Mat out = canvas(ctx, kImage);
  cv::Scalar color = colorParam(*this, "color");
  int thick = param<int>("thickness"), lt = lineType(*this);
  if (ctx.has(kRects))
    for (const auto& r : ctx.in<Rects>(kRects)) cv::rectangle(out, r, color, thick, lt);
  if (ctx.has(kRotatedRects))
    for (const auto& r : ctx.in<RotatedRects>(kRotatedRects)) {
      cv::Point2f c[4];
      r.points(c);
      std::vector<cv::Point> poly = {rounded(c[0]), rounded(c[1]), rounded(c[2]), rounded(c[3])};
      cv::polylines(out, poly, true, color, thick, lt);
    }
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawContours::describe() {
  return BlockInfo("Draw/Contours",
                   "Draws one contour or all of them, outlined or filled, on a copy of the image "
                   "(cv::drawContours).")
      .in(kImage, type::Image, kImageDoc)
      .in(kContours, type::Contours, "Contours in pixel coordinates")
      .out(kResult, type::Image, kOutDoc)
      .param(ParamSpec::integer("index", -1, -1, 1000000).withDoc("Contour to draw, from 0; -1 = all"))
      .param(colorSpec("color", "#00ff00", "Colour of the contours"))
      .param(thicknessSpec())
      .param(ParamSpec::boolean("filled", false).withDoc("Fill the contours' interiors instead of outlining them"))
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawContours::process(ProcessContext& ctx) {
  cv::Mat out = canvas(ctx, kImage);
  const auto& contours = ctx.in<Contours>(kContours);
  int index = param<int>("index");
  if (index >= static_cast<int>(contours.size()))
    throw Error("parameter 'index' is " + std::to_string(index) + " but input 'contours' has " +
                std::to_string(contours.size()) + " contour(s)");
  if (!contours.empty())
    cv::drawContours(out, contours, index, colorParam(*this, "color"),
                     param<bool>("filled") ? cv::FILLED : param<int>("thickness"), lineType(*this));
  ctx.out(kResult, std::move(out));
}

namespace {
const int kFonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_PLAIN,   cv::FONT_HERSHEY_DUPLEX,
                      cv::FONT_HERSHEY_COMPLEX, cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_SCRIPT_SIMPLEX};
}

BlockInfo DrawText::describe() {
  return BlockInfo("Draw/Text",
                   "Writes a line of text on a copy of the image (cv::putText), e.g. a measured value formatted by "
                   "Scalar/FormatText. The text comes from input 'text' when it is linked, else from the "
                   "parameter.")
      .in(kImage, type::Image, kImageDoc)
      .in(kText, type::String, "Text to write; when unlinked the parameter 'text' is used", true)
      .out(kResult, type::Image, kOutDoc)
      .param(ParamSpec::text("text", "").withDoc("Text to write when input 'text' is unlinked"))
      .param(ParamSpec::integer("x", 10, -100000, 100000).withDoc("Left end of the text's baseline, in pixels"))
      .param(
          ParamSpec::integer("y", 30, -100000, 100000).withDoc("Height of the text's baseline, in pixels from the top"))
      .param(ParamSpec::real("scale", 1, 0.1, 50, 0.1).withDoc("Font scale, 0.1 to 50 (1 = about 22 pixels high)"))
      .param(ParamSpec::choice("font", {"simplex", "plain", "duplex", "complex", "triplex", "script"})
                 .withDoc("Hershey font")
                 .withChoiceDocs({"sans-serif", "small sans-serif", "sans-serif, double strokes", "serif",
                                  "serif, triple strokes", "handwriting"}))
      .param(colorSpec("color", "#ffffff", "Colour of the text"))
      .param(thicknessSpec())
      .param(antialiasSpec())
      .flag(DesignerOnly);
}

void DrawText::process(ProcessContext& ctx) {
  cv::Mat out = canvas(ctx, kImage);
  std::string text = ctx.has(kText) ? ctx.in<std::string>(kText) : param<std::string>("text");
  if (!text.empty())
    cv::putText(out, text, {param<int>("x"), param<int>("y")}, kFonts[param<int>("font")], param<double>("scale"),
                colorParam(*this, "color"), param<int>("thickness"), lineType(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo DrawMatches::describe() {
  return BlockInfo("Draw/Matches",
                   "Shows two images side by side with their keypoints and a line for each match "
                   "(cv::drawMatches): query keypoints from the first image, train keypoints from the second.")
      .in(kImage1, type::Image, "First (query) image, 8-bit gray or BGR")
      .in(kKeypoints1, type::KeyPoints, "Keypoints of the first image")
      .in(kImage2, type::Image, "Second (train) image, 8-bit gray or BGR")
      .in(kKeypoints2, type::KeyPoints, "Keypoints of the second image")
      .in(kMatches, type::Matches, "Matches: queryIdx into keypoints1, trainIdx into keypoints2")
      .out(kImage, type::Image, "Both images side by side (BGR), the second to the right of the first")
      .param(colorSpec("color", "#00ff00", "Colour of the match lines and matched keypoints"))
      .param(colorSpec("point_color", "#0000ff", "Colour of keypoints without a match"))
      .param(ParamSpec::boolean("only_matched", false).withDoc("Leave out keypoints that have no match"))
      .param(ParamSpec::boolean("rich", false).withDoc("Show each keypoint's size and orientation"))
      .flag(DesignerOnly);
}

void DrawMatches::process(ProcessContext& ctx) {
  const cv::Mat& a = input8u(ctx, kImage1);
  const cv::Mat& b = input8u(ctx, kImage2);
  for (In port : {kImage1, kImage2}) {
    const cv::Mat& m = port == kImage1 ? a : b;
    if (m.channels() == 4)
      throw Error("input '" + inputName(ctx, port) + "' must be 8-bit gray or BGR, got " + cv::typeToString(m.type()));
  }
  const auto& k1 = ctx.in<KeyPoints>(kKeypoints1);
  const auto& k2 = ctx.in<KeyPoints>(kKeypoints2);
  const auto& matches = ctx.in<Matches>(kMatches);
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const cv::DMatch& m = matches[i];
    if (m.queryIdx < 0 || m.queryIdx >= static_cast<int>(k1.size()))
      throw Error("match " + std::to_string(i) + " of input 'matches' has queryIdx " + std::to_string(m.queryIdx) +
                  " but input 'keypoints1' has " + std::to_string(k1.size()) + " keypoints");
    if (m.trainIdx < 0 || m.trainIdx >= static_cast<int>(k2.size()))
      throw Error("match " + std::to_string(i) + " of input 'matches' has trainIdx " + std::to_string(m.trainIdx) +
                  " but input 'keypoints2' has " + std::to_string(k2.size()) + " keypoints");
  }
  cv::DrawMatchesFlags flags = cv::DrawMatchesFlags::DEFAULT;
  if (param<bool>("only_matched")) flags |= cv::DrawMatchesFlags::NOT_DRAW_SINGLE_POINTS;
  if (param<bool>("rich")) flags |= cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS;
  cv::Mat out;
  cv::drawMatches(a, k1, b, k2, matches, out, colorParam(*this, "color"), colorParam(*this, "point_color"),
                  std::vector<char>(), flags);
  ctx.out(kImage, std::move(out));
}

}  // namespace inet::viz
