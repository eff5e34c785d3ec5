// nets/mono-camera-depth.inet (the paper's Fig. 9 in simulation): the book's position from two
// views of one camera moved by the arm, against the scene's ground truth, at 0.5 to 1 m; the
// cloud lies on the cover's plane; each move is sent once; inet-run prints the position.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestUtil.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/RobotDevice.h"

using namespace inet;
using namespace inet::test;

namespace {

const Eigen::Vector3d kCover(0.845, 0.08, 0.72);  // nets/scenes/shelf.urdf: the cover's centre

struct Result {
  Eigen::Vector3d position, truth;
  double onPlane = 0;  // median |x - 0.845| of the world cloud's points on the cover
  std::size_t coverPoints = 0;
};

/// Runs the net with the first camera at (x, y, 0.72) aimed at the cover's centre.
Result run(double x, double y, Net** keep = nullptr, std::unique_ptr<Net>* owner = nullptr) {
  auto net = loadNet(sourceDir() + "/nets/mono-camera-depth.inet");
  Block* view1 = net->blockByName("view1");
  view1->setParam("x", x);
  view1->setParam("y", y);
  view1->setParam("yaw", -M_PI / 2 + std::atan2(kCover.y() - y, kCover.x() - x));
  Executor ex(*net);
  RunResult r = ex.run();
  EXPECT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures[0].text);
  Result out;
  if (r.status != RunStatus::Done) return out;
  const Numbers& p = net->blockByName("book")->output("position").get<Numbers>();
  const Numbers& t = net->blockByName("truth")->output("values").get<Numbers>();
  out.position = {p[0], p[1], p[2]};
  out.truth = {t[0], t[1], t[2]};
  std::vector<double> d;
  for (const auto& q : net->blockByName("world")->output("cloud").get<PointCloud>().points)
    if (std::abs(q.y - kCover.y()) < 0.07 && std::abs(q.z - kCover.z()) < 0.1 && std::abs(q.x - kCover.x()) < 0.05)
      d.push_back(std::abs(q.x - kCover.x()));
  out.coverPoints = d.size();
  if (!d.empty()) {
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    out.onPlane = d[d.size() / 2];
  }
  if (owner) *owner = std::move(net), *keep = owner->get();
  return out;
}

}  // namespace

TEST(MonoCameraDepth, BookPositionWithinOnePercentOfTheDistanceFromHalfAMetreToOne) {
  // Straight in front at 0.5 and 0.75 m, and from the side at 1.0 m.
  for (auto [x, y] : {std::pair{0.345, 0.08}, std::pair{0.095, 0.08}, std::pair{-0.12, 0.35}}) {
    const double distance = std::hypot(kCover.x() - x, kCover.y() - y);
    Result r = run(x, y);
    EXPECT_LT((r.truth - kCover).norm(), 1e-12) << "the ground truth is the scene's cover centre";
    double error = (r.position - r.truth).norm();
    EXPECT_LT(error, 0.01 * distance) << "at " << distance << " m: " << r.position.transpose();
    EXPECT_GT(r.coverPoints, 2000u);
    EXPECT_LT(r.onPlane, 0.005) << "the cloud lies on the cover";
    std::printf("book at %.3f m: estimated %.4f %.4f %.4f, error %.2f mm (%.2f %%)\n", distance, r.position.x(),
                r.position.y(), r.position.z(), error * 1000, 100 * error / distance);
  }
}

TEST(MonoCameraDepth, EachMoveIsSentOnceAndABaselineChangeMovesOnlyTheSecondView) {
  auto net = loadNet(sourceDir() + "/nets/mono-camera-depth.inet");
  Executor ex(*net);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  auto arm = [&] { return net->blockByName("arm")->output("device").get<RobotDeviceHandle>(); };
  EXPECT_EQ(arm()->moves(), 2u);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(arm()->moves(), 2u) << "a re-run moves nothing";
  // A longer baseline: the first view is not taken again (its pose did not change); the arm goes
  // to the new second view only.
  net->blockByName("baseline")->setParam("x", 0.15);
  ASSERT_EQ(ex.run().status, RunStatus::Done);
  EXPECT_EQ(arm()->moves(), 3u);
  const Numbers& p = net->blockByName("book")->output("position").get<Numbers>();
  EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - kCover).norm(), 0.01 * 0.545);
}

TEST(MonoCameraDepth, InetRunPrintsThePositionBesideTheTruth) {
  std::string cmd = std::string(INET_RUN) + " " + sourceDir() + "/nets/mono-camera-depth.inet --print book.position --print truth.values 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  ASSERT_TRUE(f);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, f)) out += buf;
  ASSERT_EQ(pclose(f), 0) << out;
  double x = 0, y = 0, z = 0;
  auto at = out.find("book.position = 3 numbers: ");
  ASSERT_NE(at, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + at, "book.position = 3 numbers: %lf %lf %lf", &x, &y, &z), 3) << out;
  EXPECT_LT((Eigen::Vector3d(x, y, z) - kCover).norm(), 0.0055);
  EXPECT_NE(out.find("truth.values = 6 numbers: 0.845 0.08 0.72"), std::string::npos) << out;
}
