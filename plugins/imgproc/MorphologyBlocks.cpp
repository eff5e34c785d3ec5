#include "MorphologyBlocks.h"

#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"

namespace inet::imgproc {

namespace {
// The ports of the blocks built on morphInfo().
constexpr In kImage{0, "image"};
constexpr Out kResult{0, "image"};

ParamSpec shapeParam(const char* def) {
  return ParamSpec::choice("shape", {"rect", "ellipse", "cross"}, def)
      .withDoc("Shape of the structuring element (cv::getStructuringElement)")
      .withChoiceDocs({"filled square", "filled disc (ellipse inscribed in the square)", "plus sign"});
}

cv::Mat element(const Block& b) {
  static const int shapes[] = {cv::MORPH_RECT, cv::MORPH_ELLIPSE, cv::MORPH_CROSS};
  int k = b.param<int>("ksize");
  return cv::getStructuringElement(shapes[b.param<int>("shape")], cv::Size(k, k));
}

const char* kBorderNote = " Pixels outside the image never win the minimum or maximum (OpenCV's default border).";

BlockInfo morphInfo(const char* type, const std::string& desc) {
  return BlockInfo(type, desc + kBorderNote)
      .in(kImage, type::Image,
          "Input image: 8-bit, 16-bit or float (not 8S or 32S), any channel count; often a 0/255 mask")
      .out(kResult, type::Image, "Result, same size and type")
      .param(shapeParam("rect"))
      .param(ParamSpec::integer("ksize", 3, 1, 255, 2).withDoc("Width and height of the element in pixels (odd)"))
      .param(ParamSpec::integer("iterations", 1, 1, 100).withDoc("How often the erosion and dilation are repeated"));
}

void morph(const Block& b, ProcessContext& ctx, int op) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireFilterDepth(ctx, kImage);
  cv::Mat out;
  cv::morphologyEx(in, out, op, element(b), cv::Point(-1, -1), b.param<int>("iterations"));
  ctx.out(kResult, std::move(out));
}
}  // namespace

BlockInfo Erode::describe() {
  return morphInfo("Morphology/Erode",
                   "Replaces each pixel by the minimum under the structuring element (cv::erode): bright "
                   "regions shrink, small bright specks vanish.");
}
void Erode::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_ERODE); }

BlockInfo Dilate::describe() {
  return morphInfo("Morphology/Dilate",
                   "Replaces each pixel by the maximum under the structuring element (cv::dilate): bright "
                   "regions grow, small dark holes close.");
}
void Dilate::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_DILATE); }

BlockInfo Open::describe() {
  return morphInfo("Morphology/Open",
                   "Erosion followed by dilation (cv::morphologyEx, MORPH_OPEN): removes bright details "
                   "smaller than the element and keeps the rest. With iterations n, n erosions then n "
                   "dilations.");
}
void Open::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_OPEN); }

BlockInfo Close::describe() {
  return morphInfo("Morphology/Close",
                   "Dilation followed by erosion (cv::morphologyEx, MORPH_CLOSE): fills dark holes and gaps "
                   "smaller than the element. With iterations n, n dilations then n erosions.");
}
void Close::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_CLOSE); }

BlockInfo Gradient::describe() {
  return morphInfo("Morphology/Gradient",
                   "Dilation minus erosion (cv::morphologyEx, MORPH_GRADIENT): the outline of objects.");
}
void Gradient::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_GRADIENT); }

BlockInfo TopHat::describe() {
  return morphInfo("Morphology/TopHat",
                   "The image minus its opening (cv::morphologyEx, MORPH_TOPHAT): bright details smaller "
                   "than the element, e.g. to even out an uneven background.");
}
void TopHat::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_TOPHAT); }

BlockInfo BlackHat::describe() {
  return morphInfo("Morphology/BlackHat",
                   "The closing minus the image (cv::morphologyEx, MORPH_BLACKHAT): dark details smaller "
                   "than the element.");
}
void BlackHat::run(ProcessContext& ctx) { morph(*this, ctx, cv::MORPH_BLACKHAT); }

BlockInfo Skeleton::describe() {
  return BlockInfo("Morphology/Skeleton",
                   "The morphological skeleton of a binary image (Lantuéjoul): the union, over repeated "
                   "erosions of the foreground, of what an opening removes. Thin lines along the middle of "
                   "the shapes remain; they may be broken where shapes are narrow at a slant. Pixels outside "
                   "the image count as background.")
      .in(kImage, type::Image, "8-bit single-channel binary image; nonzero pixels are the foreground")
      .out(kResult, type::Image, "0/255 skeleton, same size and type")
      .param(ParamSpec::choice("shape", {"cross", "rect"}, "cross")
                 .withDoc("The 3x3 structuring element each erosion uses")
                 .withChoiceDocs({"plus sign: erodes along the 4-neighbourhood", "square: the 8-neighbourhood"}));
}

void Skeleton::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(in.type()) +
                " (threshold it first)");
  int shape = param<int>("shape") == 0 ? cv::MORPH_CROSS : cv::MORPH_RECT;
  cv::Mat e = cv::getStructuringElement(shape, cv::Size(3, 3));
  ctx.out(kResult, morphologicalSkeleton(in, e, ctx.cancelFlag()));
}

}  // namespace inet::imgproc
