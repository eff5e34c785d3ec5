// The input checks block authors use: each message names the port and what it expected.

#include <gtest/gtest.h>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Checks.h"

using namespace inet;
using namespace inet::test;

namespace {
class CheckedBlend : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("TestLocal/CheckedBlend", "Two 8-bit gray images of one size.")
        .in("base", type::Image, "8-bit gray")
        .in("overlay", type::Image, "same size and type as base")
        .out("image", type::Image, "base, unchanged");
  }
  void process(ProcessContext& ctx) override {
    requireDepth(ctx, 0, {CV_8U});
    requireChannels(ctx, 0, {1});
    requireSameSizeAndType(ctx, 0, 1);
    ctx.setOutput(0, ctx.value(0));
  }
};

std::string failure(const cv::Mat& a, const cv::Mat& b) {
  static bool once = [] {
    BlockRegistry::global().add<CheckedBlend>();
    return true;
  }();
  (void)once;
  Harness h("TestLocal/CheckedBlend");
  h.input("base", a).input("overlay", b);
  return h.run() ? "" : h.error();
}
}  // namespace

TEST(Checks, MessagesNameThePortAndWhatItExpected) {
  cv::Mat g(10, 20, CV_8UC1, cv::Scalar(1));
  EXPECT_EQ(failure(g, g), "");
  EXPECT_TRUE(contains(failure(cv::Mat(), g), "input 'base' is empty"));
  EXPECT_TRUE(contains(failure(cv::Mat(10, 20, CV_32FC1), g), "input 'base' must have depth 8u, got 20x10 CV_32FC1"));
  EXPECT_TRUE(contains(failure(cv::Mat(10, 20, CV_8UC3), g), "input 'base' must have 1 channel, got 20x10 CV_8UC3"));
  EXPECT_TRUE(contains(failure(g, cv::Mat(5, 5, CV_8UC1)),
                       "inputs 'base' (20x10 CV_8UC1) and 'overlay' (5x5 CV_8UC1) must have the same size"));
  EXPECT_TRUE(contains(failure(g, cv::Mat(10, 20, CV_16UC1)), "must have the same type"));
  EXPECT_EQ(describeMat(cv::Mat()), "an empty image");
  EXPECT_EQ(depthName(CV_16S), "16s");
}
