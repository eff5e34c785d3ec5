#include "DescriptorBlocks.h"

#include <opencv2/features2d.hpp>

#include "logicnet/Payloads.h"

namespace inet::features {

namespace {

constexpr const char* kImageDoc = "Image, gray or BGR (colour is converted to gray)";
constexpr const char* kMaskDoc =
    "Optional 8-bit single-channel mask of the image's size: keypoints only where non-zero";

// The ports of every detector-descriptor block.
constexpr In kImage{0, "image"}, kMask{1, "mask"};
constexpr Out kKeypoints{0, "keypoints"}, kDescriptors{1, "descriptors"}, kCount{2, "count"};

BlockInfo withFeatureOutputs(BlockInfo&& info, const std::string& imageDoc, const std::string& descriptorDoc) {
  return std::move(info)
      .in(kImage, type::Image, imageDoc)
      .in(kMask, type::Image, kMaskDoc, true)
      .out(kKeypoints, type::KeyPoints, "Detected keypoints (position and size in pixels, angle in degrees)")
      .out(kDescriptors, type::Matrix, descriptorDoc)
      .out(kCount, type::Int, "Number of keypoints");
}

// Runs detectAndCompute and sets the three outputs; a remaining OpenCV error gets the detector's name.
void detectAndOutput(ProcessContext& ctx, cv::Feature2D& detector, const char* name, const cv::Mat& image) {
  cv::Mat mask = optionalMask(ctx, kMask, image);
  KeyPoints keypoints;
  cv::Mat descriptors;
  try {
    detector.detectAndCompute(image, mask, keypoints, descriptors);
  } catch (const cv::Exception& e) {
    throw Error(std::string(name) + " failed on " + describeMat(image) + ": " + e.err);
  }
  const auto count = static_cast<std::int64_t>(keypoints.size());
  ctx.out(kKeypoints, std::move(keypoints));
  ctx.out(kDescriptors, std::move(descriptors));
  ctx.out(kCount, count);
}

}  // namespace

BlockInfo Orb::describe() {
  return withFeatureOutputs(
             BlockInfo("Features/ORB",
                       "ORB keypoints and binary descriptors (cv::ORB): oriented FAST corners over a scale pyramid, "
                       "described by rotated BRIEF. Match the descriptors with the Hamming norm."),
             std::string(kImageDoc) + ", 8-bit", "One row per keypoint: 32 bytes (256 bits), 8-bit unsigned")
      .param(ParamSpec::integer("nfeatures", 500, 1, 100000)
                 .withDoc("Largest number of keypoints kept (best scores first)"))
      .param(ParamSpec::real("scaleFactor", 1.2, 1.01, 2.0, 0.01).withDoc("Scale ratio between pyramid levels (> 1)"))
      .param(ParamSpec::integer("nlevels", 8, 1, 32).withDoc("Number of pyramid levels"))
      .param(ParamSpec::integer("edgeThreshold", 31, 0, 255)
                 .withDoc("Border in which no keypoints are detected (pixels); about patchSize"))
      .param(ParamSpec::choice("wtaK", {"2", "3", "4"}, "2")
                 .withDoc("Points compared per BRIEF element (3 and 4 need a Hamming2 norm when matching)"))
      .param(ParamSpec::choice("score", {"harris", "fast"}, "harris")
                 .withDoc("How keypoints are ranked")
                 .withChoiceDocs({"Harris corner response", "FAST score (a little faster, less stable)"}))
      .param(ParamSpec::integer("patchSize", 31, 2, 255)
                 .withDoc("Side of the patch a descriptor is computed from (pixels)"))
      .param(ParamSpec::integer("fastThreshold", 20, 0, 255).withDoc("FAST intensity threshold (gray levels)"));
}

void Orb::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, kImage, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
  auto orb = cv::ORB::create(param<int>("nfeatures"), static_cast<float>(param<double>("scaleFactor")),
                             param<int>("nlevels"), param<int>("edgeThreshold"), 0, param<int>("wtaK") + 2,
                             param<int>("score") == 0 ? cv::ORB::HARRIS_SCORE : cv::ORB::FAST_SCORE,
                             param<int>("patchSize"), param<int>("fastThreshold"));
  detectAndOutput(ctx, *orb, "ORB", in);
}

BlockInfo Akaze::describe() {
  return withFeatureOutputs(
             BlockInfo("Features/AKAZE",
                       "AKAZE keypoints and descriptors (cv::AKAZE): a nonlinear scale space built by fast explicit "
                       "diffusion. MLDB descriptors are binary (Hamming norm), KAZE descriptors are float (L2)."),
             std::string(kImageDoc) + ", 8-bit, 16-bit or 32-bit float (float in 0..1)",
             "One row per keypoint: 8-bit binary for MLDB, 64 floats for KAZE")
      .param(ParamSpec::choice("descriptor", {"mldb", "mldb_upright", "kaze", "kaze_upright"}, "mldb")
                 .withDoc("Descriptor kind")
                 .withChoiceDocs({"binary, rotation invariant", "binary, not rotation invariant",
                                  "float, rotation invariant", "float, not rotation invariant"}))
      .param(ParamSpec::integer("descriptorSize", 0, 0, 486)
                 .withDoc("MLDB descriptor length in bits, at most 162 per channel; 0 = full length"))
      .param(ParamSpec::integer("descriptorChannels", 3, 1, 3)
                 .withDoc("MLDB channels: 1 intensity, 2 + gradient, 3 + both gradients"))
      .param(ParamSpec::real("threshold", 0.001, 0.00001, 1.0, 0.0001)
                 .withDoc("Detector response threshold (for intensities in 0..1); lower finds more keypoints"))
      .param(ParamSpec::integer("octaves", 4, 1, 10).withDoc("Maximum octave evolution of the image"))
      .param(ParamSpec::integer("octaveLayers", 4, 1, 10).withDoc("Sublevels per scale octave"))
      .param(ParamSpec::choice("diffusivity", {"pm_g1", "pm_g2", "weickert", "charbonnier"}, "pm_g2")
                 .withDoc("Conductance function of the diffusion")
                 .withChoiceDocs({"Perona-Malik g1 (favours high-contrast edges)",
                                  "Perona-Malik g2 (favours wide regions)", "Weickert", "Charbonnier"}));
}

void Akaze::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  const std::string expected = "8-bit, 16-bit or 32-bit float with 1, 3 or 4 channels";
  requireDepth(ctx, kImage, {CV_8U, CV_16U, CV_32F}, expected);
  requireChannels(ctx, kImage, {1, 3, 4}, expected);
  static const cv::AKAZE::DescriptorType kinds[] = {cv::AKAZE::DESCRIPTOR_MLDB, cv::AKAZE::DESCRIPTOR_MLDB_UPRIGHT,
                                                    cv::AKAZE::DESCRIPTOR_KAZE, cv::AKAZE::DESCRIPTOR_KAZE_UPRIGHT};
  static const cv::KAZE::DiffusivityType diffusivities[] = {cv::KAZE::DIFF_PM_G1, cv::KAZE::DIFF_PM_G2,
                                                            cv::KAZE::DIFF_WEICKERT, cv::KAZE::DIFF_CHARBONNIER};
  const int size = param<int>("descriptorSize");
  const int channels = param<int>("descriptorChannels");
  if (size > 162 * channels)
    throw Error("descriptorSize " + std::to_string(size) + " is longer than " + std::to_string(channels) +
                " channel(s) allow (at most " + std::to_string(162 * channels) + " bits)");
  auto akaze =
      cv::AKAZE::create(kinds[param<int>("descriptor")], size, channels, static_cast<float>(param<double>("threshold")),
                        param<int>("octaves"), param<int>("octaveLayers"), diffusivities[param<int>("diffusivity")]);
  detectAndOutput(ctx, *akaze, "AKAZE", in);
}

BlockInfo Sift::describe() {
  return withFeatureOutputs(
             BlockInfo("Features/SIFT",
                       "SIFT keypoints and descriptors (cv::SIFT): extrema of a difference-of-Gaussians scale space, "
                       "described by 128 gradient-orientation bins. Match the descriptors with the L2 norm."),
             std::string(kImageDoc) + ", 8-bit", "One row per keypoint: 128 floats")
      .param(ParamSpec::integer("nfeatures", 0, 0, 100000)
                 .withDoc("Largest number of keypoints kept (best contrast first); 0 = all"))
      .param(ParamSpec::integer("octaveLayers", 3, 1, 10).withDoc("Layers per octave of the scale space"))
      .param(ParamSpec::real("contrastThreshold", 0.04, 0.0, 1.0, 0.01)
                 .withDoc("Minimum contrast of a keypoint (for intensities in 0..1); higher finds fewer"))
      .param(ParamSpec::real("edgeThreshold", 10, 1, 100, 1)
                 .withDoc("Largest principal-curvature ratio; lower rejects more edge-like keypoints"))
      .param(ParamSpec::real("sigma", 1.6, 0.1, 10, 0.1).withDoc("Gaussian sigma of the first octave (pixels)"));
}

void Sift::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, kImage, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
  auto sift = cv::SIFT::create(param<int>("nfeatures"), param<int>("octaveLayers"), param<double>("contrastThreshold"),
                               param<double>("edgeThreshold"), param<double>("sigma"));
  detectAndOutput(ctx, *sift, "SIFT", in);
}

BlockInfo Brisk::describe() {
  return withFeatureOutputs(
             BlockInfo("Features/BRISK",
                       "BRISK keypoints and binary descriptors (cv::BRISK): AGAST corners over a scale space, "
                       "described by brightness comparisons on a circular sampling pattern. Match the descriptors "
                       "with the Hamming norm."),
             std::string(kImageDoc) + ", 8-bit", "One row per keypoint: 64 bytes (512 bits), 8-bit unsigned")
      .param(ParamSpec::integer("threshold", 30, 0, 255).withDoc("AGAST detection threshold (gray levels)"))
      .param(ParamSpec::integer("octaves", 3, 0, 8).withDoc("Detection octaves; 0 = single scale"))
      .param(ParamSpec::real("patternScale", 1.0, 0.1, 10.0, 0.1)
                 .withDoc("Scale of the sampling pattern around a keypoint"));
}

void Brisk::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireDepth(ctx, kImage, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, kImage, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
  auto brisk = cv::BRISK::create(param<int>("threshold"), param<int>("octaves"),
                                 static_cast<float>(param<double>("patternScale")));
  detectAndOutput(ctx, *brisk, "BRISK", in);
}

}  // namespace inet::features
