#pragma once
// The Middlebury "Aloe" pair shipped with OpenCV's samples, and helpers for the stereo tests.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "TestUtil.h"

namespace inet::test {

inline cv::Mat aloe(const char* name, int mode = cv::IMREAD_COLOR) {
  cv::Mat m = cv::imread(kData + "/" + name, mode);
  EXPECT_FALSE(m.empty()) << "cannot read " << kData << "/" << name;
  return m;
}

/// Half-size versions (641x555), enough for the block tests and quicker.
inline cv::Mat half(const cv::Mat& m) {
  cv::Mat out;
  cv::resize(m, out, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  return out;
}

/// Pixels where both are NaN, or both finite and equal.
inline bool sameDisparity(const cv::Mat& a, const cv::Mat& b, std::string& why) {
  if (a.size() != b.size() || a.type() != b.type()) {
    why = "size or type differs";
    return false;
  }
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      float u = a.at<float>(y, x), v = b.at<float>(y, x);
      if (std::isnan(u) && std::isnan(v)) continue;
      if (u != v) {
        why = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): " + std::to_string(u) + " vs " +
              std::to_string(v);
        return false;
      }
    }
  return true;
}

/// The reference conversion: OpenCV's fixed point / 16, NaN below 16 x minDisparity.
inline cv::Mat referencePixels(const cv::Mat& raw, int minDisparity) {
  cv::Mat f;
  raw.convertTo(f, CV_32F, 1.0 / 16);
  f.setTo(std::nanf(""), raw < minDisparity * 16);
  return f;
}

}  // namespace inet::test
