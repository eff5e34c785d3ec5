#include "ImageFileBlocks.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "logicnet/DataPath.h"

namespace inet::io {

BlockInfo LoadImage::describe() {
  return BlockInfo("IO/LoadImage",
                   "Reads an image file (PNG, JPEG, TIFF, BMP, PNM, WebP, EXR ...). Colour images come as "
                   "8-bit BGR, as OpenCV reads them; EXIF orientation is applied in colour and gray modes.")
      .in(kPath, type::String,
           "Optional: the file to read, instead of parameter 'path' (a file name that a Net/ForEach hands in)", true)
      .out(kImage, type::Image, "The image")
      .param(ParamSpec::path("path", "", "Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.pgm *.ppm *.webp *.exr)")
                 .withDoc("The file to read (unless input 'path' is linked); a relative path is looked for in "
                          "the folder of the net, then on the data search path (INET_DATA_PATH, the installed "
                          "data, OpenCV's sample data)"))
      .param(ParamSpec::choice("mode", {"color", "gray", "unchanged"})
                 .withDoc("How to read the file")
                 .withChoiceDocs({"3-channel 8-bit BGR", "1-channel 8-bit gray",
                                  "as stored: keeps depth, alpha and channel count"}))
      .param(ParamSpec::boolean("orientation", true)
                 .withDoc("Rotate and flip the image as its EXIF orientation tag says (colour and gray modes)"))
      .flag(Source);
}

void LoadImage::process(ProcessContext& ctx) {
  const bool linked = ctx.has(kPath);
  const std::string path = linked ? ctx.in<std::string>(kPath) : param<std::string>("path");
  if (path.empty())
    throw Error(linked ? "input 'path' is an empty file name" : "parameter 'path' is empty: choose an image file");
  const std::string file = findDataFile(baseDir(), path);
  if (file.empty()) throw Error("image file " + dataNotFound(baseDir(), path));
  static const int flags[] = {cv::IMREAD_COLOR, cv::IMREAD_GRAYSCALE, cv::IMREAD_UNCHANGED};
  int f = flags[param<int>("mode")];
  if (!param<bool>("orientation") && f != cv::IMREAD_UNCHANGED) f |= cv::IMREAD_IGNORE_ORIENTATION;
  cv::Mat img = cv::imread(file, f);
  if (img.empty()) throw Error("'" + file + "' is not an image OpenCV can read");
  ctx.out(kImage, std::move(img));
}

BlockInfo SaveImage::describe() {
  return BlockInfo("IO/SaveImage",
                   "Writes its input to an image file; the format follows the extension. PNG, TIFF, BMP and "
                   "PNM are lossless; JPEG is written at the given quality.")
      .in(kImage, type::Image, "The image to write")
      .out(kPath, type::String, "The file written")
      .param(ParamSpec::path("path", "out.png", "Images (*.png *.tif *.tiff *.bmp *.pgm *.ppm *.jpg)")
                 .withDoc("The file to write; relative paths are relative to the folder of the net; missing "
                          "folders are created"))
      .param(ParamSpec::integer("jpeg-quality", 95, 0, 100).withDoc("JPEG quality, for .jpg files only"));
}

void SaveImage::process(ProcessContext& ctx) {
  const cv::Mat& img = ctx.in<cv::Mat>(kImage);
  std::string file = resolveOutputPath(baseDir(), param<std::string>("path"));
  if (file.empty()) throw Error("parameter 'path' is empty");
  std::vector<int> opts{cv::IMWRITE_JPEG_QUALITY, param<int>("jpeg-quality")};
  bool ok = false;
  try {
    ok = cv::imwrite(file, img, opts);
  } catch (const cv::Exception& e) {
    throw Error("cannot write '" + file + "': " + e.err);
  }
  if (!ok) throw Error("cannot write '" + file + "' (unknown extension, or the folder is not writable)");
  ctx.out(kPath, file);
}

}  // namespace inet::io
