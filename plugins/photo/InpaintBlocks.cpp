#include "InpaintBlocks.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto.hpp>

namespace inet::photo {

namespace {
const char* const kMaskDoc =
    "Where to fill: 8-bit single-channel mask (CV_8UC1) of the image's size; non-zero pixels are "
    "filled, zero pixels are kept. It must mark at least one pixel, and not all of them";
}  // namespace

BlockInfo Inpaint::describe() {
  return BlockInfo("Photo/Inpaint",
                   "Fills the pixels a mask marks from the pixels around them (cv::inpaint): removes "
                   "scratches, dust, text or small objects. The fill works inwards from the region's "
                   "border, so it suits thin or small regions; large ones come out blurred. Mask "
                   "convention as in Photo/InpaintFSR: non-zero = pixels to fill.")
      .in(kImage, type::Image,
          "Image to repair: 8-bit with 1 or 3 channels, or 16-bit unsigned or 32-bit float with 1 channel")
      .in(kMask, type::Image, kMaskDoc)
      .out(kResult, type::Image, "Repaired image, same size and type; pixels outside the mask are unchanged")
      .param(ParamSpec::real("radius", 3, 0.5, 100, 0.5)
                 .withDoc("Radius in pixels of the neighbourhood each filled pixel is computed from"))
      .param(ParamSpec::choice("method", {"telea", "navier-stokes"}, "telea")
                 .withDoc("Inpainting algorithm")
                 .withChoiceDocs({"Telea's fast marching method (INPAINT_TELEA)",
                                  "Bertalmio's Navier-Stokes fluid-dynamics method (INPAINT_NS)"}));
}

void Inpaint::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (!(in.type() == CV_8UC1 || in.type() == CV_8UC3 || in.type() == CV_16UC1 || in.type() == CV_32FC1))
    throw Error("input '" + inputName(ctx, kImage) +
                "' must be 8-bit with 1 or 3 channels, or 16-bit unsigned or 32-bit float with 1 channel, got " +
                describeMat(in));
  const cv::Mat& mask = requireMask(ctx, kMask, kImage);
  requireSomeToFill(ctx, kMask, mask);
  const int flags = param<std::string>("method") == "telea" ? cv::INPAINT_TELEA : cv::INPAINT_NS;
  cv::Mat out;
  cv::inpaint(in, mask, out, param<double>("radius"), flags);
  ctx.out(kResult, std::move(out));
}

BlockInfo InpaintFSR::describe() {
  return BlockInfo("Photo/InpaintFSR",
                   "Fills the pixels a mask marks (cv::xphoto::inpaint) by frequency selective "
                   "reconstruction (FSR): the image is modelled block by block as a sum of Fourier basis "
                   "functions fitted to the known pixels, which restores texture and edges in larger "
                   "regions than Photo/Inpaint, at a much higher cost; or by shift-map, which copies "
                   "patches from elsewhere in the image. Mask convention as in Photo/Inpaint: non-zero = "
                   "pixels to fill. (cv::xphoto::inpaint itself takes the opposite, non-zero = known "
                   "pixels; the block passes it (mask == 0) * 255.)")
      .in(kImage, type::Image,
          "Image to repair. FSR: 1 or 3 channels (gray or BGR), 8-bit, 16-bit unsigned, 32-bit or 64-bit "
          "float (floats in [0, 1]); shift-map: 1 to 4 channels of any depth but 16-bit float, colour best "
          "given as CIE L*a*b* (Color/ConvertColor)")
      .in(kMask, type::Image, kMaskDoc)
      .out(kResult, type::Image, "Repaired image, same size and type")
      .param(ParamSpec::choice("method", {"fsr-fast", "fsr-best", "shiftmap"}, "fsr-fast")
                 .withDoc("Inpainting algorithm")
                 .withChoiceDocs({"FSR with the fast quality profile (INPAINT_FSR_FAST)",
                                  "FSR with the best quality profile (INPAINT_FSR_BEST): about 15 times slower",
                                  "shift-map (INPAINT_SHIFTMAP): fills with patches shifted from the known area"}));
}

void InpaintFSR::run(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  const std::string method = param<std::string>("method");
  int algorithm = cv::xphoto::INPAINT_SHIFTMAP;
  if (method == "shiftmap") {
    requireChannels(ctx, kImage, {1, 2, 3, 4});
    requireDepth(ctx, kImage, {CV_8U, CV_8S, CV_16U, CV_16S, CV_32S, CV_32F, CV_64F});
  } else {
    algorithm = method == "fsr-best" ? cv::xphoto::INPAINT_FSR_BEST : cv::xphoto::INPAINT_FSR_FAST;
    requireChannels(ctx, kImage, {1, 3}, "1 or 3 channels (gray or BGR) for FSR");
    requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F, CV_64F}, "8-bit, 16-bit unsigned or float for FSR");
  }
  const cv::Mat& mask = requireMask(ctx, kMask, kImage);
  requireSomeToFill(ctx, kMask, mask);
  cv::Mat known = mask == 0;  // xphoto's convention: non-zero = known pixels
  cv::Mat out;
  cv::xphoto::inpaint(in, known, out, algorithm);
  ctx.out(kResult, std::move(out));
}

BlockInfo SeamlessClone::describe() {
  return BlockInfo("Photo/SeamlessClone",
                   "Pastes the masked part of a source image into a destination image without a visible "
                   "seam (cv::seamlessClone, Poisson image editing): inside the pasted region the result "
                   "keeps the source's gradients (its detail) but takes its colours from the destination "
                   "along the region's border. The bounding box of the mask's non-zero pixels (the mask's "
                   "outermost row and column on each side are ignored) must be at least 3x3 pixels; it is "
                   "centred on (center-x, center-y) of the destination and must lie inside it.")
      .in(kSource, type::Image, "Image the object is taken from: 8-bit BGR (CV_8UC3)")
      .in(kDestination, type::Image, "Image the object is pasted into: 8-bit BGR (CV_8UC3), any size")
      .in(kMask, type::Image,
          "Which source pixels to paste: 8-bit single-channel mask (CV_8UC1) of the source's size, 255 = "
          "paste, 0 = leave; a loose outline around the object is enough")
      .out(kResult, type::Image, "The destination with the object pasted, same size and type as 'destination'")
      .param(ParamSpec::integer("center-x", -1, -1, 100000)
                 .withDoc("Column of the destination, in pixels, the centre of the pasted region goes to; -1 = "
                          "the destination's centre column"))
      .param(ParamSpec::integer("center-y", -1, -1, 100000)
                 .withDoc("Row of the destination, in pixels, the centre of the pasted region goes to; -1 = the "
                          "destination's centre row"))
      .param(ParamSpec::choice("mode", {"normal", "mixed", "monochrome"}, "normal")
                 .withDoc("How the gradients inside the region are chosen")
                 .withChoiceDocs({"the source's gradients (NORMAL_CLONE): the object replaces what was there",
                                  "at each pixel the stronger of the source's and the destination's gradients "
                                  "(MIXED_CLONE): keeps the destination's texture, for objects with holes or "
                                  "transparent parts",
                                  "the source's gradients of its gray version only (MONOCHROME_TRANSFER): "
                                  "transfers texture, not colour"}));
}

void SeamlessClone::run(ProcessContext& ctx) {
  const cv::Mat& src = requireBgr8(ctx, kSource);
  const cv::Mat& dst = requireBgr8(ctx, kDestination);
  const cv::Mat& mask = requireMask(ctx, kMask, kSource);
  if (mask.rows < 3 || mask.cols < 3)
    throw Error("input '" + inputName(ctx, kMask) + "' must be at least 3x3 pixels, got " + describeMat(mask));
  // OpenCV ignores the mask's outermost rows and columns; the rest must mark something.
  const cv::Rect inner(1, 1, mask.cols - 2, mask.rows - 2);
  cv::Rect region = cv::boundingRect(mask(inner));
  if (region.empty())
    throw Error("input '" + inputName(ctx, kMask) +
                "' has no non-zero pixel away from its outermost rows and columns: nothing to paste");
  region += inner.tl();
  if (region.width < 3 || region.height < 3)  // OpenCV's Poisson solver fails on thinner regions
    throw Error("the non-zero pixels of input '" + inputName(ctx, kMask) + "' span " + std::to_string(region.width) +
                "x" + std::to_string(region.height) + " pixels; seamless cloning needs a region of at least 3x3");
  cv::Point centre(param<int>("center-x"), param<int>("center-y"));
  if (centre.x < 0) centre.x = dst.cols / 2;
  if (centre.y < 0) centre.y = dst.rows / 2;
  const cv::Rect target(centre.x - region.width / 2, centre.y - region.height / 2, region.width, region.height);
  if ((target & cv::Rect(0, 0, dst.cols, dst.rows)) != target)
    throw Error("the masked region (" + std::to_string(region.width) + "x" + std::to_string(region.height) +
                " pixels) centred on (" + std::to_string(centre.x) + ", " + std::to_string(centre.y) +
                ") reaches outside input '" + inputName(ctx, kDestination) + "' (" + describeMat(dst) +
                "): it would cover columns " + std::to_string(target.x) + ".." + std::to_string(target.x + target.width - 1) +
                " and rows " + std::to_string(target.y) + ".." + std::to_string(target.y + target.height - 1) +
                "; change 'center-x' and 'center-y' or make the mask smaller");
  static const int modes[] = {cv::NORMAL_CLONE, cv::MIXED_CLONE, cv::MONOCHROME_TRANSFER};
  cv::Mat out;
  cv::seamlessClone(src, dst, mask, centre, out, modes[param<int>("mode")]);
  ctx.out(kResult, std::move(out));
}

}  // namespace inet::photo
