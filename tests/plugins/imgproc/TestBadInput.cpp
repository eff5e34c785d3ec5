// Every block of the plug-in on inputs it must refuse, and on odd inputs it must either handle
// or refuse with a message of its own: never a crash, never a bare OpenCV error, never a
// change to an input.

#include <opencv2/imgproc.hpp>

#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

namespace {
using Inputs = std::vector<std::pair<std::string, cv::Mat>>;

struct Spec {
  std::string type;
  Inputs inputs;  // valid inputs; the first is the image the block works on
};

// Larger than Crop's default rectangle.
cv::Mat bgr() { return cv::Mat(112, 128, CV_8UC3, cv::Scalar(10, 120, 240)); }
cv::Mat gray() {
  cv::Mat g(112, 128, CV_8UC1);
  cv::randu(g, 0, 256);
  return g;
}

std::vector<Spec> allBlocks() {
  cv::Mat mask = gray() > 128;
  cv::Mat affine = (cv::Mat_<double>(2, 3) << 1, 0, 2, 0, 1, 3);
  cv::Mat homography = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat map(112, 128, CV_32FC2, cv::Scalar(5, 6));
  cv::Mat kernel = cv::Mat::ones(3, 3, CV_32F) / 9;
  std::vector<Spec> s = {
      {"Color/ConvertColor", {{"image", bgr()}}},
      {"Color/SplitChannels", {{"image", bgr()}}},
      {"Color/MergeChannels", {{"c0", gray()}, {"c1", gray()}}},
      {"Color/InRange", {{"image", bgr()}}},
      {"Color/EqualizeHist", {{"image", gray()}}},
      {"Color/CLAHE", {{"image", gray()}}},
      {"Color/GammaLUT", {{"image", bgr()}}},
      {"Color/WhiteBalance", {{"image", bgr()}}},
      {"Geometry/Resize", {{"image", bgr()}}},
      {"Geometry/Crop", {{"image", bgr()}}},
      {"Geometry/Flip", {{"image", bgr()}}},
      {"Geometry/Rotate", {{"image", bgr()}}},
      {"Geometry/RotateAngle", {{"image", bgr()}}},
      {"Geometry/Pad", {{"image", bgr()}}},
      {"Geometry/WarpAffine", {{"image", bgr()}, {"matrix", affine}}},
      {"Geometry/WarpPerspective", {{"image", bgr()}, {"matrix", homography}}},
      {"Geometry/Remap", {{"image", bgr()}, {"map1", map}}},
      {"Geometry/PyrDown", {{"image", bgr()}}},
      {"Geometry/PyrUp", {{"image", bgr()}}},
      {"Arithmetic/Normalize", {{"image", gray()}, {"mask", mask}}},
      {"Arithmetic/ConvertDepth", {{"image", bgr()}}},
      {"Arithmetic/ApplyMask", {{"image", bgr()}, {"mask", mask}}},
      {"Arithmetic/BitwiseNot", {{"image", bgr()}}},
      {"Filter/GaussianBlur", {{"image", bgr()}}},
      {"Filter/BoxFilter", {{"image", bgr()}}},
      {"Filter/MedianBlur", {{"image", bgr()}}},
      {"Filter/Bilateral", {{"image", bgr()}}},
      {"Filter/Filter2D", {{"image", bgr()}, {"kernel", kernel}}},
      {"Filter/Sharpen", {{"image", bgr()}}},
      {"Filter/UnsharpMask", {{"image", bgr()}}},
      {"Morphology/Skeleton", {{"image", mask}}},
  };
  for (const char* t :
       {"Add", "Subtract", "AbsDiff", "Multiply", "AddWeighted", "Min", "Max", "BitwiseAnd", "BitwiseOr", "BitwiseXor"})
    s.push_back({std::string("Arithmetic/") + t, {{"a", bgr()}, {"b", bgr()}}});
  for (const char* t : {"Erode", "Dilate", "Open", "Close", "Gradient", "TopHat", "BlackHat"})
    s.push_back({std::string("Morphology/") + t, {{"image", bgr()}}});
  return s;
}

// Runs `type` on `inputs`; checks that the inputs were not written to.
bool runBlock(const std::string& type, const Inputs& inputs, std::string& error) {
  Harness h(type);
  Inputs before;
  for (const auto& [port, m] : inputs) {
    h.input(port, m);
    before.emplace_back(port, m.clone());
  }
  bool ok = h.run();
  error = h.error();
  for (std::size_t i = 0; i < inputs.size(); ++i)
    EXPECT_TRUE(sameMat(inputs[i].second, before[i].second)) << type << " wrote into input " << inputs[i].first;
  return ok;
}
}  // namespace

TEST(BadInput, EveryBlockIsCoveredAndRunsOnValidInputs) {
  auto specs = allBlocks();
  EXPECT_EQ(specs.size(), 48u);  // every block the plug-in registers
  for (const auto& s : specs) {
    std::string error;
    EXPECT_TRUE(runBlock(s.type, s.inputs, error)) << s.type << ": " << error;
  }
}

TEST(BadInput, AnEmptyImageIsRefusedNamingThePort) {
  for (const auto& s : allBlocks()) {
    if (s.type == "Color/ConvertColor" || s.type == "Filter/GaussianBlur") continue;
    for (std::size_t i = 0; i < s.inputs.size(); ++i) {
      Inputs in = s.inputs;
      in[i].second = cv::Mat();
      std::string error;
      ASSERT_FALSE(runBlock(s.type, in, error)) << s.type << " " << in[i].first;
      std::string want =
          in[i].first == "matrix" ? "input 'matrix' must be a" : "input '" + in[i].first + "' is empty";
      EXPECT_TRUE(contains(error, want)) << s.type << ": " << error;
    }
  }
}

namespace {
// Every depth OpenCV has but half floats, 1 to 5 channels, a single pixel.
std::vector<cv::Mat> oddImages() {
  std::vector<cv::Mat> odd = {cv::Mat(1, 1, CV_8UC1, cv::Scalar(7)),     cv::Mat(2, 3, CV_8SC2, cv::Scalar(-3, 4)),
                              cv::Mat(48, 64, CV_16UC4, cv::Scalar(9)),  cv::Mat(48, 64, CV_16SC3, cv::Scalar(-5)),
                              cv::Mat(48, 64, CV_32SC1, cv::Scalar(70)), cv::Mat(48, 64, CV_32FC2, cv::Scalar(0.5)),
                              cv::Mat(48, 64, CV_64FC4, cv::Scalar(2)),  cv::Mat(48, 64, CV_8UC(5))};
  std::fill(odd.back().data, odd.back().data + odd.back().total() * odd.back().elemSize(), uchar{1});
  return odd;
}
}  // namespace

// Odd images at the first input (and at 'b' of the two-image blocks), with every choice of
// every enumeration parameter: a block handles them or explains, in its own words.
TEST(BadInput, OddImagesAreHandledOrRefusedWithAMessageOfTheBlock) {
  int refused = 0, handled = 0;
  for (const auto& s : allBlocks()) {
    std::vector<std::pair<std::string, std::string>> settings = {{"", ""}};
    for (const ParamSpec& p : Harness(s.type).block().params())
      if (p.kind == ParamKind::Enum)
        for (const auto& c : p.choices) settings.emplace_back(p.name, c);
    for (const auto& [param, choice] : settings)
      for (const cv::Mat& m : oddImages()) {
        Harness h(s.type);
        if (!param.empty()) h.setText(param, choice);
        for (std::size_t i = 0; i < s.inputs.size(); ++i)
          h.input(s.inputs[i].first, i == 0 || s.inputs[i].first == "b" ? m : s.inputs[i].second);
        if (h.run()) {
          ++handled;
          continue;
        }
        ++refused;
        EXPECT_FALSE(contains(h.error(), "OpenCV"))
            << s.type << " " << param << "=" << choice << " on " << cv::typeToString(m.type()) << ": " << h.error();
      }
  }
  EXPECT_GT(handled, 0);
  EXPECT_GT(refused, 0);
}

TEST(BadInput, WrongDepthsChannelsAndSizesAreExplained) {
  cv::Mat f(48, 64, CV_32FC1, cv::Scalar(0.5)), small(10, 10, CV_8UC1, cv::Scalar(1));
  struct Case {
    const char* type;
    Inputs inputs;
    const char* message;
  };
  const Case cases[] = {
      {"Color/EqualizeHist", {{"image", bgr()}}, "input 'image' must be 8-bit single-channel, got CV_8UC3"},
      {"Color/CLAHE", {{"image", bgr()}}, "input 'image' must have 1 channel, got 128x112 CV_8UC3"},
      {"Color/CLAHE", {{"image", f}}, "input 'image' must have depth 8u, 16u, got 64x48 CV_32FC1"},
      {"Color/GammaLUT", {{"image", f}}, "input 'image' must have depth 8u, got 64x48 CV_32FC1"},
      {"Color/WhiteBalance", {{"image", gray()}}, "input 'image' must have 3 or 4 channels, got 128x112 CV_8UC1"},
      {"Color/MergeChannels", {{"c0", bgr()}}, "input 'c0' must have 1 channel, got 128x112 CV_8UC3"},
      {"Filter/MedianBlur", {{"image", cv::Mat(8, 8, CV_8UC2)}}, "input 'image' must have 1 or 3 or 4 channels"},
      {"Filter/Bilateral",
       {{"image", cv::Mat(8, 8, CV_16UC1)}},
       "input 'image' must have depth 8u, 32f, got 8x8 CV_16UC1"},
      {"Filter/Filter2D",
       {{"image", bgr()}, {"kernel", cv::Mat(3, 3, CV_32FC2)}},
       "input 'kernel' must be a single-channel matrix"},
      {"Filter/Filter2D",
       {{"image", cv::Mat(8, 8, CV_8SC1)}, {"kernel", cv::Mat::ones(3, 3, CV_32F)}},
       "input 'image' must have depth 8u, 16u, 16s, 32f, 64f"},
      {"Filter/Sharpen", {{"image", cv::Mat(8, 8, CV_32SC1)}}, "input 'image' must have depth"},
      {"Morphology/Skeleton",
       {{"image", bgr()}},
       "input 'image' must be 8-bit single-channel, got CV_8UC3 (threshold it first)"},
      {"Geometry/Remap",
       {{"image", bgr()}, {"map1", small}},
       "input 'map1' must be CV_32FC1, CV_32FC2 or CV_16SC2, got CV_8UC1"},
      {"Geometry/Remap",
       {{"image", bgr()}, {"map1", cv::Mat(4, 4, CV_32FC1)}, {"map2", cv::Mat(5, 4, CV_32FC1)}},
       "inputs 'map1' (4x4 CV_32FC1) and 'map2' (4x5 CV_32FC1) must have the same size"},
      {"Arithmetic/ApplyMask", {{"image", bgr()}, {"mask", f}}, "input 'mask' must have depth 8u, got 64x48 CV_32FC1"},
      {"Arithmetic/ApplyMask",
       {{"image", bgr()}, {"mask", small}},
       "inputs 'image' (128x112 CV_8UC3) and 'mask' (10x10 CV_8UC1) must have the same size"},
      {"Arithmetic/Normalize",
       {{"image", gray()}, {"mask", f}},
       "input 'mask' must be 8-bit single-channel, got CV_32FC1"},
      {"Arithmetic/Normalize",
       {{"image", gray()}, {"mask", small}},
       "inputs 'image' (128x112 CV_8UC1) and 'mask' (10x10 CV_8UC1) must have the same size"},
      {"Color/CLAHE", {{"image", cv::Mat(4, 4, CV_8UC1, cv::Scalar(3))}}, "tile grid does not fit a 4x4 image"},
  };
  for (const Case& c : cases) {
    std::string error;
    ASSERT_FALSE(runBlock(c.type, c.inputs, error)) << c.type;
    EXPECT_TRUE(contains(error, c.message)) << c.type << ": " << error;
  }
}

TEST(BadInput, RangesRejectWhatOpenCvWould) {
  EXPECT_THROW(Harness("Filter/MedianBlur").set("ksize", std::int64_t{6}), ParamError);
  EXPECT_THROW(Harness("Morphology/Erode").set("ksize", std::int64_t{4}), ParamError);
  EXPECT_THROW(Harness("Filter/UnsharpMask").set("sigma", 0.0), ParamError);
  EXPECT_THROW(Harness("Color/GammaLUT").set("gamma", -1.0), ParamError);
  EXPECT_THROW(Harness("Geometry/Crop").set("width", std::int64_t{0}), ParamError);
  EXPECT_THROW(Harness("Geometry/Resize").set("fx", 0.0), ParamError);
  EXPECT_THROW(Harness("Morphology/Dilate").set("iterations", std::int64_t{0}), ParamError);
}

TEST(BadInput, HugeOutputsAreRefusedBeforeAllocating) {
  cv::Mat img = bgr();
  Harness r("Geometry/Resize");
  r.set("width", std::int64_t{100000}).set("height", std::int64_t{100000}).input("image", img);
  ASSERT_FALSE(r.run());
  EXPECT_TRUE(contains(r.error(), "the output would be 100000x100000 pixels, more than the 2^28")) << r.error();
  Harness p("Geometry/Pad");
  p.set("left", std::int64_t{100000}).set("top", std::int64_t{100000}).input("image", img);
  ASSERT_FALSE(p.run());
  EXPECT_TRUE(contains(p.error(), "more than the 2^28")) << p.error();
  Harness w("Geometry/WarpAffine");
  w.set("width", std::int64_t{60000}).set("height", std::int64_t{60000}).input("image", img);
  w.input("matrix", cv::Mat(cv::Mat::eye(2, 3, CV_64F)));
  ASSERT_FALSE(w.run());
  EXPECT_TRUE(contains(w.error(), "more than the 2^28")) << w.error();
  Harness a("Geometry/RotateAngle");
  a.set("scale", 1000.0).set("expand", true).input("image", img);
  ASSERT_FALSE(a.run());
  EXPECT_TRUE(contains(a.error(), "more than the 2^28")) << a.error();
}
