// nets/stereo-pointcloud.inet, the paper's Fig. 3: its disparity against the Middlebury ground
// truth, its cloud against cv::reprojectImageTo3D, and its execution steps against Table 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <iostream>
#include <map>
#include <mutex>
#include <opencv2/calib3d.hpp>

#include "StereoTestData.h"
#include "logicnet/NetFile.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Session.h"

using namespace inet;
using namespace inet::test;

namespace {

/// Records the order of the outer net's block starts and finishes.
class OrderObserver : public ExecutionObserver {
 public:
  explicit OrderObserver(const Net& net) : net_(net) {}
  void blockStarted(const Block& b) override { record(b, true); }
  void blockFinished(const Block& b, BlockStatus, std::chrono::nanoseconds) override { record(b, false); }
  std::map<int, int> start, finish;  // block id -> position in the event sequence

 private:
  void record(const Block& b, bool started) {
    if (net_.block(b.id()) != &b) return;  // a block of the sub-net's inner net
    std::lock_guard lock(m_);
    (started ? start : finish)[b.id()] = ++seq_;
  }
  const Net& net_;
  std::mutex m_;
  int seq_ = 0;
};

struct NetRun {
  std::unique_ptr<Net> net;
  std::unique_ptr<OrderObserver> order;
  RunResult result;
};

/// The demo net, run once with two threads (as the paper's 2-core machine).
NetRun& demoRun() {
  static NetRun r = [] {
    NetRun x;
    x.net = loadNet(sourceDir() + "/nets/stereo-pointcloud.inet");
    x.order = std::make_unique<OrderObserver>(*x.net);
    RunOptions o;
    o.threads = 2;
    o.observer = x.order.get();
    Executor ex(*x.net, o);
    x.result = ex.run();
    return x;
  }();
  return r;
}

const cv::Mat& netDisparity() {
  return demoRun().net->blockByName("disparity")->output("disparity").get<cv::Mat>();
}

}  // namespace

TEST(StereoPointCloudNet, RunsAndEqualsTheSameOpenCVCalls) {
  NetRun& r = demoRun();
  ASSERT_EQ(r.result.status, RunStatus::Done) << (r.result.failures.empty() ? "" : r.result.failures[0].text);
  // The same computation by hand: imread, cvtColor, StereoBM with the net's parameters.
  cv::Mat l = aloe("aloeL.jpg"), rr = aloe("aloeR.jpg"), gl, gr;
  cv::cvtColor(l, gl, cv::COLOR_BGR2GRAY);
  cv::cvtColor(rr, gr, cv::COLOR_BGR2GRAY);
  auto bm = cv::StereoBM::create(192, 21);
  bm->setMinDisparity(32);
  bm->setSpeckleWindowSize(100);
  bm->setSpeckleRange(2 * 16);
  cv::Mat raw;
  bm->compute(gl, gr, raw);
  EXPECT_EQ(cv::norm(r.net->blockByName("disparity")->output("raw").get<cv::Mat>(), raw, cv::NORM_INF), 0);
  std::string why;
  EXPECT_TRUE(sameDisparity(netDisparity(), referencePixels(raw, 32), why)) << why;
}

// aloeGT.png is the Middlebury ground truth of the full-size pair (1282x1110, like aloeL/R.jpg):
// 8-bit, value = disparity in pixels (scale 1; 0 = unknown). Its known values span 43..211 px,
// the range the net searches (32..223); the median ratio computed / ground truth checks the scale.
TEST(StereoPointCloudNet, DisparityAgainstTheGroundTruth) {
  ASSERT_EQ(demoRun().result.status, RunStatus::Done);
  const cv::Mat& disp = netDisparity();
  cv::Mat gt = aloe("aloeGT.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(gt.type(), CV_8UC1);
  ASSERT_EQ(gt.size(), disp.size());
  double gmin, gmax;
  cv::minMaxLoc(gt, &gmin, &gmax, nullptr, nullptr, gt > 0);
  EXPECT_GE(gmin, 32);
  EXPECT_LE(gmax, 32 + 192 - 1);

  std::vector<double> ratios;
  double sumAbs = 0;
  long known = 0, compared = 0, bad = 0;
  for (int y = 0; y < gt.rows; ++y)
    for (int x = 0; x < gt.cols; ++x) {
      int g = gt.at<uchar>(y, x);
      if (g == 0) continue;
      ++known;
      float d = disp.at<float>(y, x);
      if (std::isnan(d)) continue;
      ++compared;
      double e = std::abs(d - g);
      sumAbs += e;
      if (e > 1) ++bad;
      ratios.push_back(d / g);
    }
  ASSERT_GT(compared, 0);
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<long>(ratios.size() / 2), ratios.end());
  const double median = ratios[ratios.size() / 2];
  const double mae = sumAbs / static_cast<double>(compared);
  const double badRate = static_cast<double>(bad) / static_cast<double>(compared);
  const double coverage = static_cast<double>(compared) / static_cast<double>(known);
  std::cout << "[ stereo  ] aloe BM disparity vs ground truth: MAE " << mae << " px, bad (> 1 px) "
            << 100 * badRate << " %, valid on " << 100 * coverage << " % of the known pixels, median ratio "
            << median << "\n";
  EXPECT_NEAR(median, 1.0, 0.02) << "ground truth scale 1 (pixels of the full-size pair)";
  EXPECT_LT(mae, 2.5);
  EXPECT_LT(badRate, 0.08);
  EXPECT_GT(coverage, 0.5);
}

TEST(StereoPointCloudNet, CloudEqualsReprojectImageTo3D) {
  NetRun& r = demoRun();
  ASSERT_EQ(r.result.status, RunStatus::Done);
  const cv::Mat& disp = netDisparity();
  const PointCloud& cloud = r.net->blockByName("cloud")->output("cloud").get<PointCloud>();
  cv::Mat left = aloe("aloeL.jpg");
  // The net's camera: f = 3740 px, B = 0.16 m, principal point at the image centre.
  const double f = 3740, B = 0.16, cx = (disp.cols - 1) / 2.0, cy = (disp.rows - 1) / 2.0;
  cv::Mat Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, f, 0, 0, 1 / B, 0);
  cv::Mat xyz;
  cv::reprojectImageTo3D(disp, xyz, Q, false, CV_32F);
  std::size_t i = 0, valid = 0;
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      cv::Vec3f v = xyz.at<cv::Vec3f>(y, x);
      if (std::isnan(disp.at<float>(y, x)) || !(v[2] > 0)) continue;
      ++valid;
      ASSERT_LT(i, cloud.size());
      const auto& p = cloud[i++];
      ASSERT_NEAR(p.x, v[0], 1e-5 * v[2]);
      ASSERT_NEAR(p.y, v[1], 1e-5 * v[2]);
      ASSERT_NEAR(p.z, v[2], 1e-5 * v[2]);
      cv::Vec3b c = left.at<cv::Vec3b>(y, x);
      ASSERT_TRUE(p.b == c[0] && p.g == c[1] && p.r == c[2]) << "colour of (" << x << ", " << y << ")";
    }
  EXPECT_EQ(cloud.size(), valid);
  // Depths of the scene: Z = f B / d for d in 32..223 px lies between 2.7 m and 18.7 m.
  float zmin = 1e9f, zmax = 0;
  for (const auto& p : cloud) {
    zmin = std::min(zmin, p.z);
    zmax = std::max(zmax, p.z);
  }
  EXPECT_GE(zmin, f * B / 223.0 * (1 - 1e-5));
  EXPECT_LE(zmax, f * B / 32.0 * (1 + 1e-5));
  std::cout << "[ stereo  ] cloud: " << cloud.size() << " points, Z " << zmin << " .. " << zmax << " m\n";
}

// Table 2 of the paper: step 1 loads (here two loaders, the paper's block 1 loads the pair),
// step 2 converts both images to gray in parallel, step 3 computes the disparity, step 4 the cloud.
// The steps are derived from the observed order: every block must start after all the blocks
// that feed it finished, and its step is one more than the latest of theirs (Algorithm 1).
TEST(StereoPointCloudNet, ExecutionStepsAreThoseOfTable2) {
  NetRun& r = demoRun();
  ASSERT_EQ(r.result.status, RunStatus::Done);
  const Net& net = *r.net;
  const auto& start = r.order->start;
  const auto& finish = r.order->finish;
  ASSERT_EQ(start.size(), net.blockIds().size()) << "every block ran once";
  ASSERT_EQ(finish.size(), net.blockIds().size());
  std::map<int, std::vector<int>> feeders;
  for (const Link& l : net.links()) {
    EXPECT_LT(finish.at(l.fromBlock), start.at(l.toBlock))
        << net.block(l.toBlock)->name() << " started before " << net.block(l.fromBlock)->name() << " finished";
    feeders[l.toBlock].push_back(l.fromBlock);
  }
  std::vector<int> ids = net.blockIds();
  std::sort(ids.begin(), ids.end(), [&](int a, int b) { return start.at(a) < start.at(b); });
  std::map<int, int> step;
  for (int id : ids) {
    int s = 1;
    for (int f : feeders[id]) s = std::max(s, step.at(f) + 1);
    step[id] = s;
  }
  std::vector<std::vector<std::string>> waves;
  for (int id : ids) {
    auto s = static_cast<std::size_t>(step[id]);
    if (waves.size() < s) waves.resize(s);
    waves[s - 1].push_back(net.block(id)->name());
  }
  for (auto& w : waves) std::sort(w.begin(), w.end());
  const std::vector<std::vector<std::string>> table2{{"left", "right"}, {"grayL", "grayR"}, {"disparity"}, {"cloud"}};
  EXPECT_EQ(waves, table2);
  for (std::size_t s = 0; s < waves.size(); ++s) {
    std::cout << "[ stereo  ] step " << s + 1 << ": B_A = {";
    for (std::size_t k = 0; k < waves[s].size(); ++k) std::cout << (k ? ", " : "") << waves[s][k];
    std::cout << "}\n";
  }
}

TEST(StereoPointCloudNet, NetFilesAreCanonical) {
  for (const char* name : {"/nets/stereo-pointcloud.inet", "/nets/subnets/color-to-3d.inet"}) {
    const std::string path = sourceDir() + name;
    std::ifstream f(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(saveNetToString(*loadNet(path)), text) << path << " is not canonical: run inet-inspect --format";
  }
}

// Semi-global matching, then the WLS filter with the right view's confidence, on the half-size pair (641x555) against the ground
// truth halved (nearest-neighbour size, values / 2: disparities scale with the image width).
TEST(StereoGroundTruth, SemiGlobalMatchingAndWLSOnTheHalfSizePair) {
  cv::Mat l = aloe("aloeL.jpg"), r = aloe("aloeR.jpg"), gt = aloe("aloeGT.png", cv::IMREAD_UNCHANGED);
  cv::Mat hl = half(l), hr = half(r), hgt;
  cv::resize(gt, hgt, hl.size(), 0, 0, cv::INTER_NEAREST);
  Net net;
  int inL = net.addBlock("Net/Input", "inL"), inR = net.addBlock("Net/Input", "inR");
  int sgbm = net.addBlock("Stereo/SemiGlobalMatching", "sgbm");
  int wls = net.addBlock("Stereo/WLSFilter", "wls");
  net.block(sgbm)->setParamText("minDisparity", "16");
  net.block(sgbm)->setParamText("numDisparities", "96");
  net.block(sgbm)->setParamText("blockSize", "5");
  net.block(sgbm)->setParam("rightView", true);
  net.block(wls)->setParamText("depthDiscontinuityRadius", "2");
  net.block(wls)->setParamText("minDisparity", "16");
  link(net, inL, "out", sgbm, "left");
  link(net, inR, "out", sgbm, "right");
  link(net, sgbm, "raw", wls, "raw");
  link(net, inL, "out", wls, "guide");
  link(net, sgbm, "rightRaw", wls, "rightRaw");
  injectInput(*net.block(inL), Value::make<cv::Mat>(type::Image, hl));
  injectInput(*net.block(inR), Value::make<cv::Mat>(type::Image, hr));
  Executor ex(net);
  RunResult res = ex.run();
  ASSERT_EQ(res.status, RunStatus::Done) << (res.failures.empty() ? "" : res.failures[0].text);

  struct Score {
    double mae, bad, coverage;
  };
  // Scores `disp` on the known ground-truth pixels where `where` (if given) is a valid disparity.
  auto score = [&](const cv::Mat& disp, const cv::Mat* where) {
    double sum = 0;
    long known = 0, n = 0, bad = 0;
    for (int y = 0; y < hgt.rows; ++y)
      for (int x = 0; x < hgt.cols; ++x) {
        int g = hgt.at<uchar>(y, x);
        if (g == 0) continue;
        ++known;
        float d = disp.at<float>(y, x);
        if (std::isnan(d) || (where && std::isnan(where->at<float>(y, x)))) continue;
        double e = std::abs(d - g / 2.0);
        sum += e;
        bad += e > 1;
        ++n;
      }
    return Score{sum / static_cast<double>(n), static_cast<double>(bad) / static_cast<double>(n),
                 static_cast<double>(n) / static_cast<double>(known)};
  };
  const cv::Mat& sd = net.block(sgbm)->output("disparity").get<cv::Mat>();
  const cv::Mat& wd = net.block(wls)->output("disparity").get<cv::Mat>();
  Score s = score(sd, nullptr), same = score(wd, &sd), all = score(wd, nullptr);
  std::cout << "[ stereo  ] half-size SGBM vs ground truth: MAE " << s.mae << " px, bad (> 1 px) " << 100 * s.bad
            << " %, valid on " << 100 * s.coverage << " % of the known pixels\n"
            << "[ stereo  ] after WLS, on the same pixels: MAE " << same.mae << " px, bad " << 100 * same.bad
            << " %; on all it covers: MAE " << all.mae << " px, bad " << 100 * all.bad << " %, valid on "
            << 100 * all.coverage << " %\n";
  // Measured: SGBM 0.95 px, 5.5 %, 73 %; WLS on the same pixels 1.47 px, 13 % (the smoothing trades
  // sub-pixel accuracy for a dense, edge-aligned map); WLS covers 82 %.
  EXPECT_LT(s.mae, 1.3);
  EXPECT_LT(s.bad, 0.08);
  EXPECT_GT(s.coverage, 0.65);
  EXPECT_LT(same.mae, 2.0);
  EXPECT_LT(same.bad, 0.18);
  EXPECT_GT(all.coverage, s.coverage + 0.05) << "the WLS filter fills holes";
}
