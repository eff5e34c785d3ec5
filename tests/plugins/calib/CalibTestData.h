#pragma once
// The chessboard views of OpenCV's sample data and their corners found with plain OpenCV: the
// reference every calibration test compares with.

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "TestUtil.h"
#include "logicnet/Payloads.h"

namespace inet::test {

/// The numbers of the sample's chessboard pairs (left01..left14 without 10, which is not shipped).
inline std::vector<std::string> calibViews() {
  std::vector<std::string> v;
  for (int i = 1; i <= 14; ++i)
    if (i != 10) v.push_back((i < 10 ? "0" : "") + std::to_string(i));
  return v;
}

inline cv::Mat grayView(const std::string& file) { return cv::imread(kData + "/" + file, cv::IMREAD_GRAYSCALE); }

/// findChessboardCorners + cornerSubPix with the blocks' defaults (9x6, adaptive threshold and
/// normalisation, 11 px half window, 30 iterations, 1e-4 px).
inline Points2D referenceCorners(const cv::Mat& gray, bool* found = nullptr) {
  Points2D c;
  bool ok = cv::findChessboardCorners(gray, cv::Size(9, 6), c, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (ok)
    cv::cornerSubPix(gray, c, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
  else
    c.clear();
  if (found) *found = ok;
  return c;
}

/// Corners of every view of one camera ("left" or "right"), computed once.
inline const std::vector<Points2D>& referenceViews(const std::string& side) {
  static std::map<std::string, std::vector<Points2D>> cache;
  static std::mutex m;
  std::lock_guard lock(m);
  auto& v = cache[side];
  if (v.empty())
    for (const auto& n : calibViews()) v.push_back(referenceCorners(grayView(side + n + ".jpg")));
  return v;
}

inline std::vector<cv::Point3f> board96(double square = 25.0) {
  std::vector<cv::Point3f> b;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 9; ++j) b.emplace_back(float(j * square), float(i * square), 0.f);
  return b;
}

inline double relDiff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_INF) / std::max(1e-12, cv::norm(b, cv::NORM_INF));
}

}  // namespace inet::test
