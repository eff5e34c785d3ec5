#pragma once
// Shared by the segmentation block tests.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "BlockHarness.h"
#include "TestUtil.h"

namespace inet::test {

/// An image from OpenCV's sample data; fails the test when it is missing.
inline cv::Mat sample(const std::string& name, int flags = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, flags);
  EXPECT_FALSE(m.empty()) << kData << "/" << name;
  return m;
}

/// Same size, type and every element equal.
inline ::testing::AssertionResult sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type())
    return ::testing::AssertionFailure() << "size/type differ: " << a.cols << "x" << a.rows << " "
                                         << cv::typeToString(a.type()) << " vs " << b.cols << "x" << b.rows << " "
                                         << cv::typeToString(b.type());
  if (a.empty()) return ::testing::AssertionSuccess();
  double d = cv::norm(a, b, cv::NORM_INF);
  if (d != 0) return ::testing::AssertionFailure() << "largest difference " << d;
  return ::testing::AssertionSuccess();
}

}  // namespace inet::test
