#include "ImgprocCommon.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace inet::imgproc {

void CvBlock::process(ProcessContext& ctx) {
  try {
    run(ctx);
  } catch (const cv::Exception& e) {
    throw Error("OpenCV refused the input in " + e.func + ": " + e.err);
  }
}

void requireOutputSize(cv::Size size) {
  constexpr double kMaxPixels = 1 << 28;
  if (static_cast<double>(size.width) * size.height > kMaxPixels)
    throw Error("the output would be " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                " pixels, more than the 2^28 a block may produce");
}

void requireFilterDepth(const ProcessContext& ctx, int i) {
  requireDepth(ctx, i, {CV_8U, CV_16U, CV_16S, CV_32F, CV_64F});
}

namespace {
struct Named {
  const char* name;
  int flag;
  const char* doc;
};
const Named kBorders[] = {
    {"reflect101", cv::BORDER_REFLECT_101, "gfedcb|abcdefgh|gfedcba (OpenCV's default)"},
    {"replicate", cv::BORDER_REPLICATE, "aaaaaa|abcdefgh|hhhhhhh"},
    {"reflect", cv::BORDER_REFLECT, "fedcba|abcdefgh|hgfedcb"},
    {"constant", cv::BORDER_CONSTANT,
     "iiiiii|abcdefgh|iiiiiii with i the 'value' parameter, or 0 where the block has none"},
    {"wrap", cv::BORDER_WRAP, "cdefgh|abcdefgh|abcdefg"},
};
const Named kInterpolations[] = {
    {"nearest", cv::INTER_NEAREST, "nearest neighbour (keeps label values)"},
    {"linear", cv::INTER_LINEAR, "bilinear"},
    {"cubic", cv::INTER_CUBIC, "bicubic over 4x4 pixels"},
    {"area", cv::INTER_AREA, "pixel-area relation; best for shrinking"},
    {"lanczos4", cv::INTER_LANCZOS4, "Lanczos over 8x8 pixels"},
    {"linear_exact", cv::INTER_LINEAR_EXACT, "bit-exact bilinear"},
    {"nearest_exact", cv::INTER_NEAREST_EXACT, "bit-exact nearest neighbour (as PIL and scikit-image)"},
};
struct Depth {
  const char* name;
  int depth;
};
const Depth kDepths[] = {{"same", -1},    {"8u", CV_8U},   {"8s", CV_8S},   {"16u", CV_16U},
                         {"16s", CV_16S}, {"32s", CV_32S}, {"32f", CV_32F}, {"64f", CV_64F}};

int lookup(const Named* table, std::size_t n, const std::string& name) {
  for (std::size_t i = 0; i < n; ++i)
    if (name == table[i].name) return table[i].flag;
  throw Error("unknown choice '" + name + "'");
}
}  // namespace

ParamSpec borderParam(bool constantFirst, bool withWrap) {
  std::vector<std::string> names, docs;
  if (constantFirst) {
    names.emplace_back(kBorders[3].name);
    docs.emplace_back(kBorders[3].doc);
  }
  for (const auto& b : kBorders) {
    if ((constantFirst && b.flag == cv::BORDER_CONSTANT) || (!withWrap && b.flag == cv::BORDER_WRAP)) continue;
    names.emplace_back(b.name);
    docs.emplace_back(b.doc);
  }
  return ParamSpec::choice("border", names, names.front())
      .withDoc("How pixels outside the image are extrapolated")
      .withChoiceDocs(docs);
}

int borderFlag(const Block& b) { return lookup(kBorders, std::size(kBorders), b.param<std::string>("border")); }

ParamSpec interpolationParam(bool withArea, const std::string& def) {
  std::vector<std::string> names, docs;
  for (const auto& i : kInterpolations) {
    if (!withArea &&
        (i.flag == cv::INTER_AREA || i.flag == cv::INTER_LINEAR_EXACT || i.flag == cv::INTER_NEAREST_EXACT))
      continue;
    names.emplace_back(i.name);
    docs.emplace_back(i.doc);
  }
  return ParamSpec::choice("interpolation", names, def)
      .withDoc("How output pixels are computed from the input pixels around them")
      .withChoiceDocs(docs);
}

int interpolationFlag(const Block& b) {
  return lookup(kInterpolations, std::size(kInterpolations), b.param<std::string>("interpolation"));
}

ParamSpec depthParam(const std::string& name, bool withSame, const std::string& def) {
  std::vector<std::string> names, docs;
  static const char* kDocs[] = {"the input's depth", "8-bit unsigned (0..255)", "8-bit signed", "16-bit unsigned",
                                "16-bit signed",     "32-bit signed integer",   "32-bit float", "64-bit float"};
  for (std::size_t i = withSame ? 0 : 1; i < std::size(kDepths); ++i) {
    names.emplace_back(kDepths[i].name);
    docs.emplace_back(kDocs[i]);
  }
  return ParamSpec::choice(name, names, def).withChoiceDocs(docs);
}

int depthFlag(const Block& b, const std::string& name) {
  std::string v = b.param<std::string>(name);
  for (const auto& d : kDepths)
    if (v == d.name) return d.depth;
  throw Error("unknown depth '" + v + "'");
}

}  // namespace inet::imgproc
