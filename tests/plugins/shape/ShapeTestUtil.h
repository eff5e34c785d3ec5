#pragma once
// Shared by the shape block tests.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/Payloads.h"

namespace inet::test {

/// A sample image, gray, thresholded the way the tests need it (Otsu, dark objects white).
inline cv::Mat binarySample(const std::string& name) {
  cv::Mat gray = cv::imread(kData + "/" + name, cv::IMREAD_GRAYSCALE), bin;
  EXPECT_FALSE(gray.empty()) << kData << "/" << name;
  cv::threshold(gray, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  return bin;
}

/// The external contours of a sample, as the reference input of the per-contour blocks.
inline Contours sampleContours(const std::string& name, int mode = cv::RETR_LIST) {
  Contours cs;
  cv::findContours(binarySample(name), cs, mode, cv::CHAIN_APPROX_SIMPLE);
  EXPECT_GT(cs.size(), 3u) << name;
  return cs;
}

/// Runs a block that takes one contours input.
inline void runOnContours(Harness& h, const Contours& cs, const char* port = "contours") {
  h.input(port, cs);
  ASSERT_TRUE(h.run()) << h.error();
}

}  // namespace inet::test
