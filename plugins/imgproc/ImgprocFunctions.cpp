#include "ImgprocFunctions.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace inet::imgproc {

cv::Mat gammaTable(double gamma) {
  cv::Mat table(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i)
    table.at<uchar>(i) = cv::saturate_cast<uchar>(std::round(255.0 * std::pow(i / 255.0, gamma)));
  return table;
}

cv::Mat grayWorld(const cv::Mat& image) {
  CV_Assert(image.channels() == 3 || image.channels() == 4);
  CV_Assert(image.depth() == CV_8U || image.depth() == CV_16U || image.depth() == CV_32F);
  cv::Scalar means = cv::mean(image);
  double gray = (means[0] + means[1] + means[2]) / 3.0;
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  for (int c = 0; c < 3; ++c)
    if (means[c] > 0)
      channels[static_cast<std::size_t>(c)].convertTo(channels[static_cast<std::size_t>(c)], -1, gray / means[c]);
  cv::Mat out;
  cv::merge(channels, out);
  return out;
}

cv::Mat morphologicalSkeleton(const cv::Mat& binary, const cv::Mat& element, const std::atomic<bool>* cancel) {
  CV_Assert(binary.type() == CV_8UC1);
  cv::Mat x = binary != 0;  // 0/255 copy; the input is never written
  cv::Mat skeleton = cv::Mat::zeros(binary.size(), CV_8UC1);
  cv::Mat eroded, opened;
  const cv::Point anchor(-1, -1);
  // A constant 0 border makes the outside background, so every shape erodes away in the end.
  while (cv::countNonZero(x) > 0) {
    if (cancel && cancel->load(std::memory_order_relaxed)) break;
    cv::erode(x, eroded, element, anchor, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::dilate(eroded, opened, element, anchor, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::subtract(x, opened, opened);
    cv::bitwise_or(skeleton, opened, skeleton);
    std::swap(x, eroded);
  }
  return skeleton;
}

cv::Mat unsharpMask(const cv::Mat& in, double sigma, double amount, double threshold) {
  cv::Mat blurred, out;
  cv::GaussianBlur(in, blurred, cv::Size(0, 0), sigma, sigma);
  cv::addWeighted(in, 1.0 + amount, blurred, -amount, 0.0, out);
  if (threshold > 0) {
    cv::Mat diff, lowContrast;
    cv::absdiff(in, blurred, diff);
    cv::compare(diff, cv::Scalar::all(threshold), lowContrast, cv::CMP_LT);  // per channel
    in.copyTo(out, lowContrast);
  }
  return out;
}

}  // namespace inet::imgproc
