#pragma once
// An independent reference for Measure/KapurEntropy: Kapur's criterion H0(t) + H1(t) in bits from
// calcHist's histogram, by the algebraic form H_k = log2(P_k) - sum(p_i log2 p_i) / P_k of each
// class (the block sums the definition -(p_i/P_k) log2(p_i/P_k) directly). 0 when a class is empty.

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace inet::test {

inline double kapurReference(const cv::Mat& gray8, int t) {
  int channel = 0, bins = 256;
  float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&gray8, 1, &channel, cv::Mat(), hist, 1, &bins, ranges);
  const double n = static_cast<double>(gray8.total());
  double P[2] = {0, 0}, S[2] = {0, 0};
  for (int i = 0; i < 256; ++i)
    if (const double p = hist.at<float>(i) / n; p > 0) {
      P[i > t] += p;
      S[i > t] += p * std::log2(p);
    }
  if (P[0] <= 0 || P[1] <= 1e-15) return 0;
  return (std::log2(P[0]) - S[0] / P[0]) + (std::log2(P[1]) - S[1] / P[1]);
}

}  // namespace inet::test
