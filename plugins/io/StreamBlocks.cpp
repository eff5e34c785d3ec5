#include "StreamBlocks.h"

#include "FileListBlocks.h"
#include "logicnet/DataPath.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace fs = std::filesystem;

namespace inet::io {

namespace {
const int kReadFlags[] = {cv::IMREAD_COLOR, cv::IMREAD_GRAYSCALE, cv::IMREAD_UNCHANGED};

bool isImageFile(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const char* exts[] = {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".pgm", ".ppm", ".pnm", ".webp", ".exr", ".hdr"};
  return std::any_of(std::begin(exts), std::end(exts), [&](const char* x) { return e == x; });
}

// The pattern with its folder found as a data file is (the net's folder, then the data search
// path): a folder, or a folder and a file-name pattern.
std::string locatedPattern(const std::string& base, const std::string& pattern) {
  if (std::string folder = findDataFile(base, pattern); !folder.empty()) return folder;
  const fs::path p(pattern);
  if (p.parent_path().empty()) return resolvePath(base, pattern);
  const std::string dir = findDataFile(base, p.parent_path().string());
  return dir.empty() ? resolvePath(base, pattern) : (fs::path(dir) / p.filename()).string();
}

}  // namespace

std::vector<std::string> listImages(const std::string& pattern) {
  std::error_code ec;
  fs::path p(pattern);
  if (!fs::is_directory(p, ec)) {
    const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    return matchingFiles(dir.string(), {p.filename().string()}, false);
  }
  std::vector<std::string> out = matchingFiles(p.string(), {}, false);
  out.erase(std::remove_if(out.begin(), out.end(), [](const std::string& f) { return !isImageFile(f); }), out.end());
  return out;
}

// ---- IO/ImageSequence ---------------------------------------------------------------------

BlockInfo ImageSequence::describe() {
  return BlockInfo("IO/ImageSequence",
                   "Reads the images of a folder, or the files matching a pattern such as 'left*.jpg', in name "
                   "order: one image per pass, stamped as frames at 'fps'. The stream ends after the last image "
                   "unless 'loop' is on.")
      .out(kImage, type::Image, "The current image")
      .out(kIndex, type::Int, "Its position in the sequence, from 0")
      .out(kPath, type::String, "Its file")
      .param(ParamSpec::path("pattern", "").withDoc(
          "A folder (all images in it) or a path whose file name is a pattern with * and ?; relative to the net's folder"))
      .param(ParamSpec::choice("mode", {"color", "gray", "unchanged"})
                 .withDoc("How to read each file")
                 .withChoiceDocs({"3-channel 8-bit BGR", "1-channel 8-bit gray", "as stored"}))
      .param(ParamSpec::boolean("loop", false).withDoc("Start again after the last image instead of ending the stream"))
      .param(ParamSpec::real("fps", 25, 0.001, 100000, 1)
                 .withDoc("The frame rate the time stamps count: image n (from 0, over every round of a loop) is "
                          "stamped n / fps seconds"))
      .flag(Source | Stream);
}

void ImageSequence::paramChanged(std::string_view name) {
  if (name == "pattern") reset();
}

void ImageSequence::reset() {
  files_.clear();
  next_ = 0;
  seq_ = 0;
  listed_ = false;
}

void ImageSequence::process(ProcessContext& ctx) {
  std::string pattern = param<std::string>("pattern");
  if (pattern.empty()) throw Error("parameter 'pattern' is empty: give a folder or a pattern such as data/left*.jpg");
  if (!listed_) {
    located_ = locatedPattern(baseDir(), pattern);
    files_ = listImages(located_);
    listed_ = true;
    next_ = 0;
  }
  if (files_.empty()) throw Error("no image files match '" + located_ + "'");
  if (next_ >= files_.size()) next_ = 0;  // loop, or a run after the end: start over
  const std::string& file = files_[next_];
  cv::Mat img = cv::imread(file, kReadFlags[param<int>("mode")]);
  if (img.empty()) throw Error("'" + file + "' is not an image OpenCV can read");
  ctx.setStamp(Stamp{static_cast<std::int64_t>(std::llround(static_cast<double>(seq_) * 1e9 / param<double>("fps"))), seq_});
  ++seq_;
  ctx.out(kImage, std::move(img));
  ctx.out<std::int64_t>(kIndex, static_cast<std::int64_t>(next_));
  ctx.out(kPath, file);
  ++next_;
  if (next_ >= files_.size() && !param<bool>("loop")) ctx.endOfStream();
}

}  // namespace inet::io
