#include "QualityBlocks.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "MeasureCommon.h"
#include "logicnet/Payloads.h"

namespace inet::measure {

cv::Scalar meanSsim(const cv::Mat& a, const cv::Mat& b, double range) {
  const double c1 = (0.01 * range) * (0.01 * range), c2 = (0.03 * range) * (0.03 * range);
  const cv::Size window(11, 11);
  const double sigma = 1.5;
  cv::Mat i1, i2;
  a.convertTo(i1, CV_32F);
  b.convertTo(i2, CV_32F);
  cv::Mat i1Sq = i1.mul(i1), i2Sq = i2.mul(i2), i1i2 = i1.mul(i2);
  cv::Mat mu1, mu2;
  cv::GaussianBlur(i1, mu1, window, sigma);
  cv::GaussianBlur(i2, mu2, window, sigma);
  cv::Mat mu1Sq = mu1.mul(mu1), mu2Sq = mu2.mul(mu2), mu1mu2 = mu1.mul(mu2);
  cv::Mat s1, s2, s12;
  cv::GaussianBlur(i1Sq, s1, window, sigma);
  s1 -= mu1Sq;
  cv::GaussianBlur(i2Sq, s2, window, sigma);
  s2 -= mu2Sq;
  cv::GaussianBlur(i1i2, s12, window, sigma);
  s12 -= mu1mu2;
  // Constants go to every channel: a MatExpr "m + c" would add c to channel 0 only.
  cv::Mat t1, t2, t3, d1, d2;
  mu1mu2.convertTo(t1, CV_32F, 2, c1);
  s12.convertTo(t2, CV_32F, 2, c2);
  t3 = t1.mul(t2);
  cv::add(mu1Sq, mu2Sq, d1);
  cv::add(d1, cv::Scalar::all(c1), d1);
  cv::add(s1, s2, d2);
  cv::add(d2, cv::Scalar::all(c2), d2);
  t1 = d1.mul(d2);
  cv::Mat map;
  cv::divide(t3, t1, map);
  return cv::mean(map);
}

double betweenClassVariance(const cv::Mat& gray, int t) {
  CV_Assert(gray.type() == CV_8UC1);
  int h[256] = {0};
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* row = gray.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) ++h[row[x]];
  }
  // The same recurrence, in the same order, as OpenCV's Otsu: its argmax over t is then exactly
  // the level cv::threshold(THRESH_OTSU) chooses.
  double mu = 0, scale = 1. / (gray.cols * gray.rows);
  for (int i = 0; i < 256; ++i) mu += i * static_cast<double>(h[i]);
  mu *= scale;
  double mu1 = 0, q1 = 0, sigma = 0;
  for (int i = 0; i <= t; ++i) {
    double pi = h[i] * scale;
    mu1 *= q1;
    q1 += pi;
    double q2 = 1. - q1;
    if (std::min(q1, q2) < FLT_EPSILON || std::max(q1, q2) > 1. - FLT_EPSILON) {
      sigma = 0;  // one class is empty
      continue;
    }
    mu1 = (mu1 + i * pi) / q1;
    double mu2 = (mu - q1 * mu1) / q2;
    sigma = q1 * q2 * (mu1 - mu2) * (mu1 - mu2);
  }
  return sigma;
}

BlockInfo Psnr::describe() {
  return BlockInfo("Measure/PSNR",
                   "Peak signal-to-noise ratio of an image against a reference (cv::PSNR): 10 log10(peak^2 / MSE) "
                   "over all pixels and channels. Higher is closer; identical images give a very large value "
                   "(the MSE is offset by DBL_EPSILON).")
      .in(kImage, type::Image, "Image to assess, any depth and channel count")
      .in(kReference, type::Image, "Reference image, same size and type as 'image'")
      .out(kPsnr, type::Double, "PSNR in decibels")
      .param(ParamSpec::real("peak", 255, 1e-6, 1e12, 1)
                 .withDoc("Largest possible pixel value (255 for 8-bit, 65535 for 16-bit, 1 for normalised float)"));
}

void Psnr::process(ProcessContext& ctx) {
  const cv::Mat& a = requireImage(ctx, kImage);
  const cv::Mat& b = requireImage(ctx, kReference);
  requireSameSizeAndType(ctx, kImage, a, kReference, b);
  ctx.out(kPsnr, cv::PSNR(a, b, param<double>("peak")));
}

BlockInfo Ssim::describe() {
  return BlockInfo("Measure/SSIM",
                   "Structural similarity of an image with a reference (Wang et al. 2004): local means, variances "
                   "and covariance with an 11x11 Gaussian window of sigma 1.5, C1 = (0.01 range)^2 and "
                   "C2 = (0.03 range)^2, averaged over the image. 1 for identical images.")
      .in(kImage, type::Image, "Image to assess, 1 to 4 channels, any depth")
      .in(kReference, type::Image, "Reference image, same size and type as 'image'")
      .out(kSsim, type::Double, "Mean SSIM over the channels, -1 to 1 (1 = identical)")
      .out(kChannels, type::Numbers, "Mean SSIM of each channel")
      .param(
          ParamSpec::real("range", 255, 1e-6, 1e12, 1)
              .withDoc("Dynamic range of the pixel values (255 for 8-bit, 65535 for 16-bit, 1 for normalised float)"));
}

void Ssim::process(ProcessContext& ctx) {
  const cv::Mat& a = requireImage(ctx, kImage);
  const cv::Mat& b = requireImage(ctx, kReference);
  requireSameSizeAndType(ctx, kImage, a, kReference, b);
  if (a.channels() > 4) throw Error("input 'image' must have 1 to 4 channels, got " + std::to_string(a.channels()));
  cv::Scalar s = meanSsim(a, b, param<double>("range"));
  Numbers per(s.val, s.val + a.channels());
  double sum = 0;
  for (double v : per) sum += v;
  ctx.out(kSsim, sum / static_cast<double>(per.size()));
  ctx.out(kChannels, std::move(per));
}

BlockInfo BetweenClassVariance::describe() {
  return BlockInfo("Measure/BetweenClassVariance",
                   "Otsu's criterion for a threshold t: the between-class variance w0 w1 (mu0 - mu1)^2 of the "
                   "gray levels <= t and > t, with w the class shares and mu the class means. A feedback loop "
                   "that maximises it over t in 0..255 finds Otsu's threshold. Link a threshold block's "
                   "'threshold' output into 't' to rate the level that block used.")
      .in(kImage, type::Image, "8-bit single-channel image")
      .in(kT, type::Double, "Optional threshold in gray levels, 0 to 255 (rounded down to an integer); overrides "
          "the parameter", true)
      .out(kVariance, type::Double, "Between-class variance in squared gray levels, >= 0; 0 when a class is empty")
      .param(ParamSpec::integer("t", 128, 0, 255)
                 .withDoc("Threshold in gray levels, 0 to 255: class 0 is <= t, class 1 is > t (as cv::threshold)"));
}

namespace {
// The gray image at input 0 and the threshold of a two-class criterion: input 't' when it is
// linked, else the parameter.
std::pair<const cv::Mat*, int> grayAndThreshold(const Block& b, ProcessContext& ctx, In image, In tInput) {
  const cv::Mat& in = requireImage(ctx, image);
  if (in.type() != CV_8UC1)
    throw Error("input 'image' must be 8-bit single-channel, got " + cv::typeToString(in.type()) +
                " (convert to gray first)");
  int t = b.param<int>("t");
  if (ctx.has(tInput)) {
    double v = ctx.number(tInput);
    if (!(v >= 0 && v < 256))
      throw Error("input 't' is " + std::to_string(v) + ", outside the gray levels 0 to 255");
    t = static_cast<int>(std::floor(v));
  }
  return {&in, t};
}
}  // namespace

void BetweenClassVariance::process(ProcessContext& ctx) {
  const auto [in, t] = grayAndThreshold(*this, ctx, kImage, kT);
  ctx.out(kVariance, betweenClassVariance(*in, t));
}

double kapurEntropy(const cv::Mat& gray, int t) {
  CV_Assert(gray.type() == CV_8UC1);
  int channel = 0, bins = 256;
  float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&gray, 1, &channel, cv::Mat(), hist, 1, &bins, ranges);
  const double n = static_cast<double>(gray.total());
  double p0 = 0;
  for (int i = 0; i <= t; ++i) p0 += hist.at<float>(i) / n;
  const double p1 = 1.0 - p0;
  if (p0 <= 0 || p1 <= 1e-15) return 0;  // one class is empty
  double h0 = 0, h1 = 0;
  for (int i = 0; i < 256; ++i) {
    if (hist.at<float>(i) == 0) continue;
    const double p = hist.at<float>(i) / n;
    if (i <= t)
      h0 -= (p / p0) * std::log2(p / p0);
    else
      h1 -= (p / p1) * std::log2(p / p1);
  }
  return h0 + h1;
}

BlockInfo KapurEntropy::describe() {
  return BlockInfo("Measure/KapurEntropy",
                   "Kapur, Sahoo and Wong's maximum-entropy criterion for a threshold t: the entropy of the "
                   "gray levels <= t plus that of the levels > t, each class's histogram normalised by its "
                   "share of the pixels. A feedback loop that maximises it over t in 0..255 finds Kapur's "
                   "threshold, which separates objects from background by the information in the histogram "
                   "(robust where the two classes differ much in size, unlike Otsu's). Link a threshold "
                   "block's 'threshold' output into 't' to rate the level that block used.")
      .in(kImage, type::Image, "8-bit single-channel image (the gray image being thresholded, not the result)")
      .in(kT, type::Double, "Optional threshold in gray levels, 0 to 255 (rounded down to an integer); overrides "
          "the parameter", true)
      .out(kEntropy, type::Double, "H0 + H1 in bits, 0 to 16; 0 when a class is empty")
      .param(ParamSpec::integer("t", 128, 0, 255)
                 .withDoc("Threshold in gray levels, 0 to 255: class 0 is <= t, class 1 is > t (as cv::threshold)"));
}

void KapurEntropy::process(ProcessContext& ctx) {
  const auto [in, t] = grayAndThreshold(*this, ctx, kImage, kT);
  ctx.out(kEntropy, kapurEntropy(*in, t));
}

}  // namespace inet::measure
