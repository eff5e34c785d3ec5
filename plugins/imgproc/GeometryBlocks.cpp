#include "GeometryBlocks.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace inet::imgproc {

namespace {
std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The border value parameter of the warps and of Pad: one value for every channel.
ParamSpec borderValueParam() {
  return ParamSpec::real("value", 0, -1e9, 1e9, 1)
      .withDoc("Pixel value (every channel) outside the image, for border 'constant'");
}

// Output size of the warps: the parameters, or the input's size where they are 0.
cv::Size outputSize(const Block& b, const cv::Mat& in) {
  int w = b.param<int>("width"), h = b.param<int>("height");
  cv::Size size(w > 0 ? w : in.cols, h > 0 ? h : in.rows);
  requireOutputSize(size);
  return size;
}

// Checks a transformation matrix input and gives it as CV_64F (it is tiny).
cv::Mat transformInput(const ProcessContext& ctx, int i, int rows, int cols) {
  const cv::Mat& m = ctx.in<cv::Mat>(i);
  if (m.rows != rows || m.cols != cols || m.channels() != 1)
    throw Error("input '" + inputName(ctx, i) + "' must be a " + std::to_string(rows) + "x" + std::to_string(cols) +
                " single-channel matrix, got " + (m.empty() ? std::string("an empty one") : describeMat(m)));
  cv::Mat d;
  m.convertTo(d, CV_64F);
  if (!cv::checkRange(d)) throw Error("input '" + inputName(ctx, i) + "' contains NaN or infinite values");
  return d;
}
}  // namespace

BlockInfo Resize::describe() {
  return BlockInfo("Geometry/Resize", "Scales an image to a given size or by a factor (cv::resize).")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count")
      .out(kResult, type::Image, "Resized image, same type")
      .param(ParamSpec::choice("mode", {"size", "scale"}, "size")
                 .withDoc("How the output size is given")
                 .withChoiceDocs({"'width' x 'height' pixels", "the input size times 'fx' and 'fy'"}))
      .param(ParamSpec::integer("width", 640, 1, 100000).withDoc("Output width in pixels (mode 'size')"))
      .param(ParamSpec::integer("height", 480, 1, 100000).withDoc("Output height in pixels (mode 'size')"))
      .param(ParamSpec::real("fx", 0.5, 0.001, 1000, 0.01).withDoc("Horizontal factor (mode 'scale')"))
      .param(ParamSpec::real("fy", 0.5, 0.001, 1000, 0.01).withDoc("Vertical factor (mode 'scale')"))
      .param(interpolationParam(true));
}

void Resize::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  cv::Mat out;
  if (param<int>("mode") == 0) {
    cv::Size size(param<int>("width"), param<int>("height"));
    requireOutputSize(size);
    cv::resize(in, out, size, 0, 0, interpolationFlag(*this));
  } else {
    double fx = param<double>("fx"), fy = param<double>("fy");
    // cv::resize rounds the size; a factor that shrinks it to nothing is refused here.
    if (cvRound(in.cols * fx) < 1 || cvRound(in.rows * fy) < 1)
      throw Error("scaling " + sizeText(in.cols, in.rows) + " by " + std::to_string(fx) + " x " + std::to_string(fy) +
                  " leaves no pixels");
    requireOutputSize(cv::Size(cvRound(in.cols * fx), cvRound(in.rows * fy)));
    cv::resize(in, out, cv::Size(), fx, fy, interpolationFlag(*this));
  }
  ctx.out(kResult, std::move(out));
}

BlockInfo Crop::describe() {
  return BlockInfo("Geometry/Crop",
                   "Cuts a rectangle out of an image. The output shares the input's pixels (no copy); the "
                   "rectangle must lie inside the image. The rectangle is the parameters', or the one at input "
                   "'rect' (an element of a rects list, when a Net/ForEach maps a sub-net over the objects found).")
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .in(kRect, "rect", "Optional: the rectangle to cut, instead of the parameters", true)
      .out(kResult, type::Image, "The rectangle, 'width' x 'height' pixels, same type")
      .param(ParamSpec::integer("x", 0, 0, 100000).withDoc("Left edge in pixels"))
      .param(ParamSpec::integer("y", 0, 0, 100000).withDoc("Top edge in pixels"))
      .param(ParamSpec::integer("width", 100, 1, 100000).withDoc("Width in pixels"))
      .param(ParamSpec::integer("height", 100, 1, 100000).withDoc("Height in pixels"));
}

void Crop::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  const bool linked = ctx.has(kRect);
  const cv::Rect r = linked ? ctx.in<cv::Rect>(kRect)
                            : cv::Rect(param<int>("x"), param<int>("y"), param<int>("width"), param<int>("height"));
  if (r.width <= 0 || r.height <= 0) throw Error("input 'rect' is an empty rectangle");
  if (r.x < 0 || r.y < 0 || r.x + r.width > in.cols || r.y + r.height > in.rows)
    throw Error(std::string(linked ? "input 'rect': " : "") + "rectangle " + sizeText(r.width, r.height) + " at (" +
                std::to_string(r.x) + ", " + std::to_string(r.y) + ") lies outside the " + sizeText(in.cols, in.rows) +
                " image");
  ctx.out(kResult, in(r));
}

BlockInfo Flip::describe() {
  return BlockInfo("Geometry/Flip", "Mirrors an image (cv::flip).")
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .out(kResult, type::Image, "Flipped image, same size and type")
      .param(ParamSpec::choice("axis", {"horizontal", "vertical", "both"}, "horizontal")
                 .withDoc("Which way the image is mirrored")
                 .withChoiceDocs({"left-right (around the vertical axis)", "upside down (around the horizontal axis)",
                                  "both, the same as a rotation by 180 degrees"}));
}

void Flip::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  static const int codes[] = {1, 0, -1};
  cv::Mat out;
  cv::flip(in, out, codes[param<int>("axis")]);
  ctx.out(kResult, std::move(out));
}

BlockInfo Rotate::describe() {
  return BlockInfo("Geometry/Rotate",
                   "Rotates an image by a multiple of 90 degrees, exactly, without interpolation "
                   "(cv::rotate). For any other angle use Geometry/RotateAngle.")
      .in(kImage, type::Image, "Input image, any depth, 1 to 4 channels")
      .out(kResult, type::Image, "Rotated image (width and height swapped for 90 and 270), same type")
      .param(
          ParamSpec::choice("angle", {"cw90", "cw180", "cw270"}, "cw90")
              .withDoc("Clockwise rotation")
              .withChoiceDocs({"90 degrees clockwise", "180 degrees", "270 degrees clockwise (90 counter-clockwise)"}));
}

void Rotate::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  static const int codes[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_COUNTERCLOCKWISE};
  cv::Mat out;
  cv::rotate(in, out, codes[param<int>("angle")]);
  ctx.out(kResult, std::move(out));
}

BlockInfo RotateAngle::describe() {
  return BlockInfo("Geometry/RotateAngle",
                   "Rotates and scales an image around its centre by any angle (cv::getRotationMatrix2D and "
                   "cv::warpAffine). With 'expand' the output grows to hold the whole rotated image; "
                   "otherwise it keeps the input's size and the corners are cut off.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), 1 to 4 channels")
      .out(kResult, type::Image, "Rotated image, same type")
      .out(kMatrix, type::Matrix, "The 2x3 CV_64F matrix that maps input to output coordinates")
      .param(ParamSpec::real("angle", 0, -360, 360, 1).withDoc("Rotation in degrees, counter-clockwise positive"))
      .param(ParamSpec::real("scale", 1, 0.001, 1000, 0.01).withDoc("Scale factor applied with the rotation"))
      .param(ParamSpec::boolean("expand", false).withDoc("Enlarge the output so that no part of the image is cut off"))
      .param(interpolationParam(false))
      .param(borderParam(true, true))
      .param(borderValueParam());
}

void RotateAngle::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  double scale = param<double>("scale");
  cv::Point2f centre((in.cols - 1) / 2.0f, (in.rows - 1) / 2.0f);
  cv::Mat m = cv::getRotationMatrix2D(centre, param<double>("angle"), scale);
  cv::Size size = in.size();
  if (param<bool>("expand")) {
    double c = std::abs(m.at<double>(0, 0)), s = std::abs(m.at<double>(0, 1));
    size = cv::Size(static_cast<int>(std::ceil(in.rows * s + in.cols * c - 1e-9)),
                    static_cast<int>(std::ceil(in.rows * c + in.cols * s - 1e-9)));
    // Move the centre of the input to the centre of the larger output.
    m.at<double>(0, 2) += (size.width - in.cols) / 2.0;
    m.at<double>(1, 2) += (size.height - in.rows) / 2.0;
  }
  requireOutputSize(size);
  cv::Mat out;
  cv::warpAffine(in, out, m, size, interpolationFlag(*this), borderFlag(*this),
                 cv::Scalar::all(param<double>("value")));
  ctx.out(kResult, std::move(out));
  ctx.out(kMatrix, std::move(m));
}

BlockInfo Pad::describe() {
  return BlockInfo("Geometry/Pad",
                   "Adds a border around an image (cv::copyMakeBorder), filled with a constant or "
                   "extrapolated from the image.")
      .in(kImage, type::Image, "Input image, any depth and channel count")
      .out(kResult, type::Image, "Image of (left + width + right) x (top + height + bottom) pixels, same type")
      .param(ParamSpec::integer("top", 1, 0, 100000).withDoc("Rows added above, in pixels"))
      .param(ParamSpec::integer("bottom", 1, 0, 100000).withDoc("Rows added below, in pixels"))
      .param(ParamSpec::integer("left", 1, 0, 100000).withDoc("Columns added on the left, in pixels"))
      .param(ParamSpec::integer("right", 1, 0, 100000).withDoc("Columns added on the right, in pixels"))
      .param(borderParam(true, true))
      .param(borderValueParam());
}

void Pad::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  int top = param<int>("top"), bottom = param<int>("bottom"), left = param<int>("left"), right = param<int>("right");
  requireOutputSize(cv::Size(in.cols + left + right, in.rows + top + bottom));
  cv::Mat out;
  cv::copyMakeBorder(in, out, top, bottom, left, right, borderFlag(*this), cv::Scalar::all(param<double>("value")));
  ctx.out(kResult, std::move(out));
}

namespace {
// The ports of the blocks built on warpInfo().
constexpr In kImage{0, "image"}, kMatrix{1, "matrix"};
constexpr Out kResult{0, "image"};

BlockInfo warpInfo(const char* type, const char* desc, const char* matrixDoc) {
  return BlockInfo(type, desc)
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), 1 to 4 channels")
      .in(kMatrix, type::Matrix, matrixDoc)
      .out(kResult, type::Image, "Warped image, same type")
      .param(ParamSpec::integer("width", 0, 0, 100000).withDoc("Output width in pixels; 0 = the input's"))
      .param(ParamSpec::integer("height", 0, 0, 100000).withDoc("Output height in pixels; 0 = the input's"))
      .param(ParamSpec::boolean("inverse", false)
                 .withDoc("The matrix maps output to input coordinates (cv::WARP_INVERSE_MAP) instead of input "
                          "to output"))
      .param(interpolationParam(false))
      .param(borderParam(true, true))
      .param(borderValueParam());
}
}  // namespace

BlockInfo WarpAffine::describe() {
  return warpInfo("Geometry/WarpAffine",
                  "Applies an affine transformation (rotation, scale, shear, translation) given as a 2x3 matrix "
                  "(cv::warpAffine).",
                  "2x3 single-channel matrix (any depth; used as double) mapping input to output coordinates");
}

void WarpAffine::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  cv::Mat m = transformInput(ctx, kMatrix, 2, 3);
  int flags = interpolationFlag(*this) | (param<bool>("inverse") ? cv::WARP_INVERSE_MAP : 0);
  cv::Mat out;
  cv::warpAffine(in, out, m, outputSize(*this, in), flags, borderFlag(*this), cv::Scalar::all(param<double>("value")));
  ctx.out(kResult, std::move(out));
}

BlockInfo WarpPerspective::describe() {
  return warpInfo("Geometry/WarpPerspective",
                  "Applies a perspective transformation (homography) given as a 3x3 matrix "
                  "(cv::warpPerspective).",
                  "3x3 single-channel matrix (any depth; used as double) mapping input to output coordinates");
}

void WarpPerspective::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  cv::Mat m = transformInput(ctx, kMatrix, 3, 3);
  int flags = interpolationFlag(*this) | (param<bool>("inverse") ? cv::WARP_INVERSE_MAP : 0);
  cv::Mat out;
  cv::warpPerspective(in, out, m, outputSize(*this, in), flags, borderFlag(*this),
                      cv::Scalar::all(param<double>("value")));
  ctx.out(kResult, std::move(out));
}

BlockInfo Remap::describe() {
  return BlockInfo("Geometry/Remap",
                   "Moves pixels by look-up maps (cv::remap): output pixel (x, y) takes the input at "
                   "(map1(x, y), map2(x, y)). The output has the size of the maps.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), 1 to 4 channels")
      .in(kMap1, type::Matrix,
          "CV_32FC1 x coordinates (with map2 the y coordinates), CV_32FC2 (x, y) pairs, or CV_16SC2 "
          "fixed-point maps from cv::convertMaps")
      .in(kMap2, type::Matrix,
          "CV_32FC1 y coordinates for a CV_32FC1 map1; the CV_16UC1 interpolation table for a CV_16SC2 "
          "map1 (without it the map holds whole pixels: nearest neighbour, whatever 'interpolation' "
          "says); not used with CV_32FC2",
          true)
      .out(kResult, type::Image, "Remapped image, the maps' size, the input's type")
      .param(interpolationParam(false))
      .param(borderParam(true, true))
      .param(borderValueParam());
}

void Remap::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  requireChannels(ctx, kImage, {1, 2, 3, 4});
  const cv::Mat& map1 = requireImage(ctx, kMap1);
  cv::Mat map2;
  if (ctx.has(kMap2)) map2 = ctx.in<cv::Mat>(kMap2);
  switch (map1.type()) {
    case CV_32FC1:
      if (map2.empty()) throw Error("input 'map2' (y coordinates) is needed with a CV_32FC1 'map1'");
      if (map2.type() != CV_32FC1)
        throw Error("input 'map2' must be CV_32FC1 like 'map1', got " + cv::typeToString(map2.type()));
      break;
    case CV_32FC2:
      map2.release();
      break;
    case CV_16SC2:
      if (!map2.empty() && map2.type() != CV_16UC1)
        throw Error("input 'map2' must be CV_16UC1 with a CV_16SC2 'map1', got " + cv::typeToString(map2.type()));
      break;
    default:
      throw Error("input 'map1' must be CV_32FC1, CV_32FC2 or CV_16SC2, got " + cv::typeToString(map1.type()));
  }
  if (!map2.empty()) requireSameSize(ctx, kMap1, kMap2);
  cv::Mat out;
  // A CV_16SC2 map alone holds whole pixels (cv::convertMaps' nearest-neighbour form): OpenCV
  // interpolating it without its fraction table reads memory it does not have.
  const int interpolation = map1.type() == CV_16SC2 && map2.empty() ? cv::INTER_NEAREST : interpolationFlag(*this);
  cv::remap(in, out, map1, map2, interpolation, borderFlag(*this), cv::Scalar::all(param<double>("value")));
  ctx.out(kResult, std::move(out));
}

BlockInfo PyrDown::describe() {
  return BlockInfo("Geometry/PyrDown",
                   "Blurs an image with a 5x5 Gaussian and halves its width and height (cv::pyrDown): one "
                   "level down an image pyramid.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count")
      .out(kResult, type::Image, "Image of ((width + 1) / 2) x ((height + 1) / 2) pixels, same type")
      .param(ParamSpec::choice("border", {"reflect101", "replicate", "reflect"})
                 .withDoc("How pixels outside the image are extrapolated")
                 .withChoiceDocs({"gfedcb|abcdefgh|gfedcba (OpenCV's default)", "aaaaaa|abcdefgh|hhhhhhh",
                                  "fedcba|abcdefgh|hgfedcb"}));
}

void PyrDown::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  cv::Mat out;
  cv::pyrDown(in, out, cv::Size(), borderFlag(*this));
  ctx.out(kResult, std::move(out));
}

BlockInfo PyrUp::describe() {
  return BlockInfo("Geometry/PyrUp",
                   "Doubles the width and height of an image and smooths it with a 5x5 Gaussian (cv::pyrUp): "
                   "one level up an image pyramid.")
      .in(kImage, type::Image, "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count")
      .out(kResult, type::Image, "Image of (2 width) x (2 height) pixels, same type");
}

void PyrUp::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  requireOutputSize(cv::Size(in.cols * 2, in.rows * 2));
  cv::Mat out;
  cv::pyrUp(in, out);
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::imgproc
