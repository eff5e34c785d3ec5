// Filter blocks against the same OpenCV calls.

#include <opencv2/imgproc.hpp>

#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

TEST(Filter, BoxFilterMatchesForSizesBordersAndNormalization) {
  cv::Mat bgr = sample("fruits.jpg");
  cv::Mat f;
  bgr.convertTo(f, CV_32F);
  for (const cv::Mat& in : {bgr, f})
    for (auto [kx, ky, norm, border, code] : {std::tuple{5, 5, true, "reflect101", cv::BORDER_REFLECT_101},
                                              {4, 9, true, "constant", cv::BORDER_CONSTANT},
                                              {3, 1, false, "replicate", cv::BORDER_REPLICATE}}) {
      Harness h("Filter/BoxFilter");
      h.set("ksize_x", std::int64_t{kx})
          .set("ksize_y", std::int64_t{ky})
          .set("normalize", norm)
          .setText("border", border);
      cv::Mat want;
      cv::boxFilter(in, want, -1, cv::Size(kx, ky), cv::Point(-1, -1), norm, code);
      EXPECT_TRUE(sameMat(runOn(h, in), want)) << kx << "x" << ky << " " << border;
    }
}

TEST(Filter, MedianBlurMatchesAndNeeds8BitAbove5) {
  cv::Mat bgr = sample("fruits.jpg"), f, w;
  bgr.convertTo(f, CV_32F);
  bgr.convertTo(w, CV_16U, 200);
  for (auto [in, k] : {std::pair{bgr, 1}, {bgr, 3}, {bgr, 7}, {bgr, 21}, {f, 3}, {f, 5}, {w, 5}}) {
    Harness h("Filter/MedianBlur");
    h.set("ksize", std::int64_t{k});
    cv::Mat want;
    cv::medianBlur(in, want, k);
    EXPECT_TRUE(sameMat(runOn(h, in), want)) << k << " " << cv::typeToString(in.type());
  }
  Harness h("Filter/MedianBlur");
  h.set("ksize", std::int64_t{7}).input("image", f);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "ksize 7 needs an 8-bit image, got CV_32FC3")) << h.error();
  EXPECT_THROW(h.set("ksize", std::int64_t{4}), ParamError);  // even sizes are refused
}

TEST(Filter, BilateralMatches) {
  cv::Mat bgr = sample("fruits.jpg"), small, gray, f;
  cv::resize(bgr, small, cv::Size(160, 120));
  cv::cvtColor(small, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(f, CV_32F, 1 / 255.0);
  for (auto [in, d, sc, ss] : {std::tuple{small, 9, 75.0, 75.0}, {gray, 0, 30.0, 3.0}, {f, 5, 0.1, 10.0}}) {
    Harness h("Filter/Bilateral");
    h.set("d", std::int64_t{d}).set("sigma_color", sc).set("sigma_space", ss);
    cv::Mat want;
    cv::bilateralFilter(in, want, d, sc, ss);
    EXPECT_TRUE(sameMat(runOn(h, in), want)) << cv::typeToString(in.type()) << " d " << d;
  }
}

TEST(Filter, Filter2DMatchesForKernelDepthsAndOutputDepths) {
  cv::Mat bgr = sample("fruits.jpg");
  cv::Mat sobel = (cv::Mat_<int>(3, 3) << -1, 0, 1, -2, 0, 2, -1, 0, 1), sobel64;
  sobel.convertTo(sobel64, CV_64F);
  cv::Mat wide = (cv::Mat_<float>(1, 5) << 0.1f, 0.2f, 0.4f, 0.2f, 0.1f);
  for (auto [kernel, depth, cvDepth] :
       {std::tuple{sobel, "16s", CV_16S}, {sobel64, "same", -1}, {wide, "32f", CV_32F}, {wide, "64f", CV_64F}}) {
    Harness h("Filter/Filter2D");
    h.setText("depth", depth).set("delta", 3.0).setText("border", "reflect").input("kernel", kernel);
    cv::Mat k, want;
    kernel.convertTo(k, kernel.depth() == CV_32F ? CV_32F : CV_64F);
    cv::filter2D(bgr, want, cvDepth, k, cv::Point(-1, -1), 3, cv::BORDER_REFLECT);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << depth;
  }
  cv::Mat f;
  bgr.convertTo(f, CV_32F);
  Harness h("Filter/Filter2D");
  h.setText("depth", "16s").input("kernel", sobel).input("image", f);
  ASSERT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "output depth '16s' does not take a CV_32FC3 input")) << h.error();
}

TEST(Filter, SharpenIsFilter2DWithTheLaplacianKernel) {
  cv::Mat bgr = sample("fruits.jpg");
  for (double s : {0.0, 0.5, 2.0}) {
    float v = static_cast<float>(s);
    cv::Mat kernel = (cv::Mat_<float>(3, 3) << 0, -v, 0, -v, 1 + 4 * v, -v, 0, -v, 0), want;
    cv::filter2D(bgr, want, -1, kernel);
    Harness h("Filter/Sharpen");
    h.set("strength", s);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << s;
  }
}

TEST(Filter, UnsharpMaskMatchesTheOpenCvRecipe) {
  cv::Mat bgr = sample("fruits.jpg");
  for (auto [sigma, amount, threshold] : {std::tuple{2.0, 1.0, 0.0}, {5.0, 0.5, 10.0}, {1.0, 3.0, 3.0}}) {
    cv::Mat blurred, want, diff, low;
    cv::GaussianBlur(bgr, blurred, cv::Size(), sigma, sigma);
    cv::addWeighted(bgr, 1 + amount, blurred, -amount, 0, want);
    if (threshold > 0) {
      cv::absdiff(bgr, blurred, diff);
      cv::compare(diff, cv::Scalar::all(threshold), low, cv::CMP_LT);
      bgr.copyTo(want, low);
    }
    Harness h("Filter/UnsharpMask");
    h.set("sigma", sigma).set("amount", amount).set("threshold", threshold);
    EXPECT_TRUE(sameMat(runOn(h, bgr), want)) << sigma << " " << amount << " " << threshold;
  }
}
