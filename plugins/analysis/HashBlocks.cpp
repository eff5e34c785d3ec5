#include "HashBlocks.h"

#include <array>

namespace inet::analysis {

namespace {

constexpr const char* kImageDoc = "Image, 8-bit gray, BGR or BGRA (CV_8UC1, CV_8UC3 or CV_8UC4), any size";
constexpr const char* kCompareText = " Compare two hashes with Hash/CompareHashes (algorithm '";

/// What each algorithm's hash looks like, and how CompareHashes measures the distance.
struct HashFormat {
  const char* choice;
  int type;
  std::array<int, 2> lengths;  // accepted numbers of elements (1 x length); the second 0 when there is one
  const char* what;
  const char* distance;
};

constexpr HashFormat kFormats[] = {
    {"average", CV_8U, {8, 0}, "an average hash: a row of 8 bytes, 8x1 CV_8UC1 (64 bits)",
     "Hamming distance in bits, 0 (same) to 64"},
    {"phash", CV_8U, {8, 0}, "a perceptual hash: a row of 8 bytes, 8x1 CV_8UC1 (64 bits)", "Hamming distance in bits, 0 (same) to 64"},
    {"block-mean", CV_8U, {32, 121}, "a block mean hash: a row of 32 bytes, 32x1 CV_8UC1 (mode 0, 256 bits), or of 121 bytes, "
     "121x1 CV_8UC1 (mode 1, 961 bits used)",
     "Hamming distance in bits, 0 (same) to 256 (mode 0) or 961 (mode 1)"},
    {"color-moment", CV_64F, {42, 0}, "a colour moment hash: a row of 42 doubles, 42x1 CV_64FC1",
     "Euclidean (L2) distance of the 42 moment values, 0 (same) upwards"},
    {"marr-hildreth", CV_8U, {72, 0}, "a Marr-Hildreth hash: a row of 72 bytes, 72x1 CV_8UC1 (576 bits)",
     "Hamming distance in bits, 0 (same) to 576"},
    {"radial-variance", CV_8U, {40, 0}, "a radial variance hash: a row of 40 bytes, 40x1 CV_8UC1 (each a coefficient 0 to 255)",
     "the peak of the normalized cross-correlation of the two hashes over their cyclic shifts: 1 = same, "
     "smaller = more different (a similarity, not a distance)"},
};

const HashFormat& formatOf(const std::string& choice) {
  for (const HashFormat& f : kFormats)
    if (choice == f.choice) return f;
  throw Error("unknown hash algorithm '" + choice + "'");
}

cv::Ptr<cv::img_hash::ImgHashBase> comparer(const std::string& choice) {
  if (choice == "average") return cv::img_hash::AverageHash::create();
  if (choice == "phash") return cv::img_hash::PHash::create();
  if (choice == "block-mean") return cv::img_hash::BlockMeanHash::create();
  if (choice == "color-moment") return cv::img_hash::ColorMomentHash::create();
  if (choice == "marr-hildreth") return cv::img_hash::MarrHildrethHash::create();
  return cv::img_hash::RadialVarianceHash::create();
}

std::string compareText(const char* choice) {
  const HashFormat& f = formatOf(choice);
  return std::string(kCompareText) + choice + "'), which gives the " + f.distance + ".";
}

std::string hashDoc(const char* choice) {
  std::string what = formatOf(choice).what;
  return "The hash, a matrix: " + what.substr(what.find(": ") + 2) + "; the same image always gives the same hash";
}

}  // namespace

void HashBlock::run(ProcessContext& ctx) {
  const cv::Mat& in = require8Bit(ctx, kImage, {1, 3, 4}, "8-bit gray, BGR or BGRA (CV_8UC1, CV_8UC3 or CV_8UC4)");
  cv::Mat hash;
  create()->compute(in, hash);
  ctx.out(kHash, std::move(hash));
}

BlockInfo AverageHash::describe() {
  return BlockInfo("Hash/AverageHash",
                   "The average hash of an image (cv::img_hash::AverageHash::compute): the image is shrunk to "
                   "8x8 gray pixels (INTER_LINEAR_EXACT) and each bit says whether a pixel is above their mean. "
                   "The simplest and fastest hash; robust to scaling, blur and small changes of brightness, not "
                   "to rotation or cropping." +
                       compareText("average"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("average"));
}

cv::Ptr<cv::img_hash::ImgHashBase> AverageHash::create() const { return cv::img_hash::AverageHash::create(); }

BlockInfo PHash::describe() {
  return BlockInfo("Hash/PHash",
                   "The perceptual hash of an image (cv::img_hash::PHash::compute): the image is shrunk to "
                   "32x32 gray pixels, transformed by a DCT, and each bit says whether one of the 8x8 lowest "
                   "frequencies is above their mean. More robust than the average hash to brightness, "
                   "contrast and gamma changes." +
                       compareText("phash"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("phash"));
}

cv::Ptr<cv::img_hash::ImgHashBase> PHash::create() const { return cv::img_hash::PHash::create(); }

BlockInfo BlockMeanHash::describe() {
  return BlockInfo("Hash/BlockMeanHash",
                   "The block mean hash of an image (cv::img_hash::BlockMeanHash::compute; Yang, Gu and Niu, "
                   "2006): the image is shrunk to 256x256 gray pixels and split into blocks of 16x16; each bit "
                   "says whether a block's mean is above the median of the block means. Longer than the "
                   "average hash, so it tells more images apart." +
                       compareText("block-mean"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("block-mean"))
      .param(ParamSpec::choice("mode", {"0", "1"}, "0")
                 .withDoc("How the blocks are laid out")
                 .withChoiceDocs({"16x16 blocks side by side: 256 bits, a 1x32 hash (BLOCK_MEAN_HASH_MODE_0)",
                                  "16x16 blocks overlapping by half (step 8): 31x31 = 961 bits, a 1x121 hash "
                                  "(BLOCK_MEAN_HASH_MODE_1)"}));
}

cv::Ptr<cv::img_hash::ImgHashBase> BlockMeanHash::create() const {
  return cv::img_hash::BlockMeanHash::create(param<std::string>("mode") == "1" ? cv::img_hash::BLOCK_MEAN_HASH_MODE_1
                                                                               : cv::img_hash::BLOCK_MEAN_HASH_MODE_0);
}

BlockInfo ColorMomentHash::describe() {
  return BlockInfo("Hash/ColorMomentHash",
                   "The colour moment hash of an image (cv::img_hash::ColorMomentHash::compute; Tang, Dai and "
                   "Zhang, 2012): the image is shrunk to 512x512, blurred, converted to HSV and YCrCb, and the "
                   "7 Hu moments of each of the 6 channels make 42 values. Robust to rotation, unlike the other "
                   "hashes; a gray image is converted to BGR first." +
                       compareText("color-moment"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("color-moment"));
}

cv::Ptr<cv::img_hash::ImgHashBase> ColorMomentHash::create() const {
  return cv::img_hash::ColorMomentHash::create();
}

BlockInfo MarrHildrethHash::describe() {
  return BlockInfo("Hash/MarrHildrethHash",
                   "The Marr-Hildreth hash of an image (cv::img_hash::MarrHildrethHash::compute; Zauner, "
                   "2010): the image is shrunk to 512x512 gray pixels, equalized, filtered with a "
                   "Marr-Hildreth (Mexican hat) kernel of the given alpha and scale, and the sums of 16x16 "
                   "blocks taken in 3x3 groups are compared with their mean: 576 bits. The slowest of the "
                   "bit hashes and the most discriminating." +
                       compareText("marr-hildreth"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("marr-hildreth"))
      .param(ParamSpec::real("alpha", 2, 0.1, 10, 0.1)
                 .withDoc("Scale factor of the Marr wavelet (0.1 to 10; OpenCV's default 2)"))
      .param(ParamSpec::real("scale", 1, 0.1, 10, 0.1)
                 .withDoc("Level of scale factor of the kernel (0.1 to 10; OpenCV's default 1)"));
}

cv::Ptr<cv::img_hash::ImgHashBase> MarrHildrethHash::create() const {
  return cv::img_hash::MarrHildrethHash::create(static_cast<float>(param<double>("alpha")),
                                                static_cast<float>(param<double>("scale")));
}

BlockInfo RadialVarianceHash::describe() {
  return BlockInfo("Hash/RadialVarianceHash",
                   "The radial variance hash of an image (cv::img_hash::RadialVarianceHash::compute; De Roover "
                   "et al., 2005): the gray image is blurred with the given sigma, the variance of the pixels "
                   "along 'angles' lines through the centre makes its radon-like projection, and the first 40 "
                   "coefficients of its DCT, scaled to 0..255, are the hash. Robust to small rotations." +
                       compareText("radial-variance"))
      .in(kImage, type::Image, kImageDoc)
      .out(kHash, type::Matrix, hashDoc("radial-variance"))
      .param(ParamSpec::real("sigma", 1, 0.1, 10, 0.1)
                 .withDoc("Standard deviation of the Gaussian blur first, in pixels (0.1 to 10; OpenCV's "
                          "default 1)"))
      .param(ParamSpec::integer("angles", 180, 40, 720)
                 .withDoc("Number of angles (lines through the centre) of the projection (40 to 720; OpenCV's "
                          "default 180)"));
}

cv::Ptr<cv::img_hash::ImgHashBase> RadialVarianceHash::create() const {
  return cv::img_hash::RadialVarianceHash::create(param<double>("sigma"), param<int>("angles"));
}

// --- CompareHashes ----------------------------------------------------------------------------

BlockInfo CompareHashes::describe() {
  std::vector<std::string> choices, docs;
  for (const HashFormat& f : kFormats) {
    choices.emplace_back(f.choice);
    const std::string what = f.what;
    docs.push_back("both hashes " + what.substr(what.find(": ") + 2) + " (from the block of this algorithm); the "
                   "result is the " + f.distance);
  }
  return BlockInfo("Hash/CompareHashes",
                   "How different two images are, by their hashes of one algorithm (the compare() of "
                   "cv::img_hash::AverageHash, PHash, BlockMeanHash, ColorMomentHash, MarrHildrethHash or "
                   "RadialVarianceHash). For every algorithm but radial-variance the result is a distance "
                   "(0 = the same hash, larger = more different); radial-variance gives a similarity (1 = the "
                   "same, smaller = more different). Both hashes must come from the hash block of the chosen "
                   "algorithm.")
      .in(kHashA, type::Matrix, "The first hash, from the Hash/... block of 'algorithm'")
      .in(kHashB, type::Matrix, "The second hash, of the same algorithm (and, for block-mean, the same mode)")
      .out(kDistance, type::Double, "The distance (or, for radial-variance, the similarity) of the two hashes")
      .param(ParamSpec::choice("algorithm", choices, "phash")
                 .withDoc("The algorithm both hashes were computed with")
                 .withChoiceDocs(docs));
}

void CompareHashes::run(ProcessContext& ctx) {
  const std::string algorithm = param<std::string>("algorithm");
  const HashFormat& f = formatOf(algorithm);
  cv::Mat hashes[2];
  const int ports[2] = {kHashA.index, kHashB.index};
  for (int k = 0; k < 2; ++k) {
    cv::Mat h = matrixInput(ctx, ports[k]);
    const auto n = static_cast<int>(h.total());
    const bool fits = h.rows == 1 && h.depth() == f.type && (n == f.lengths[0] || (f.lengths[1] && n == f.lengths[1]));
    if (!fits)
      throw Error("input '" + inputName(ctx, ports[k]) + "' must be " + f.what + ", for algorithm '" + algorithm +
                  "', got " + (h.empty() ? std::string("an empty matrix") : describeMat(h)));
    hashes[k] = h;
  }
  if (hashes[0].total() != hashes[1].total())
    throw Error("inputs '" + inputName(ctx, kHashA) + "' (" + describeMat(hashes[0]) + ") and '" +
                inputName(ctx, kHashB) + "' (" + describeMat(hashes[1]) +
                ") have different lengths: they come from different block-mean modes");
  ctx.out(kDistance, comparer(algorithm)->compare(hashes[0], hashes[1]));
}

}  // namespace inet::analysis
