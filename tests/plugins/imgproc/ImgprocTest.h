#pragma once
// Helpers of the imgproc block tests.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "BlockHarness.h"
#include "TestUtil.h"

namespace inet::test {

/// An image of the OpenCV sample data; fails the test when it is missing.
inline cv::Mat sample(const std::string& name, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, flags);
  EXPECT_FALSE(m.empty()) << "missing test image " << kData << "/" << name;
  return m;
}

/// Same size, same type and every element equal.
inline ::testing::AssertionResult sameMat(const cv::Mat& got, const cv::Mat& want) {
  if (got.size() != want.size()) return ::testing::AssertionFailure() << "size " << got.size() << " vs " << want.size();
  if (got.type() != want.type())
    return ::testing::AssertionFailure() << "type " << cv::typeToString(got.type()) << " vs "
                                         << cv::typeToString(want.type());
  if (got.empty()) return ::testing::AssertionSuccess();
  double d = cv::norm(got, want, cv::NORM_INF);
  if (d != 0) return ::testing::AssertionFailure() << "largest difference " << d;
  return ::testing::AssertionSuccess();
}

/// Runs a block on one image input and returns its output `out` (failing the test on error).
inline cv::Mat runOn(Harness& h, const cv::Mat& image, const char* in = "image", const char* out = "image") {
  h.input(in, image);
  EXPECT_TRUE(h.run()) << h.error();
  if (h.output(out).empty()) return {};
  return h.out<cv::Mat>(out);
}

}  // namespace inet::test
