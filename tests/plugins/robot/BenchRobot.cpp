// Benchmarks of the robot plug-in, each against a hand-written baseline in the same run:
//  - ForwardKinematics: a net pass that takes new joint values (Net/Input) and poses the arm,
//    against the same chain of Eigen transforms written out by hand for all 11 links.
//  - SceneToWorld: the last stage of nets/robot-scene.inet (forward kinematics, then
//    PointCloud/TransformCloud of the 849k-point Aloe cloud) against Eigen + pcl::transformPointCloud.

#include <benchmark/benchmark.h>
#include <pcl/common/transforms.h>

#include <cstdlib>
#include <iostream>

#include "Compare.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"
#include "logicnet/PluginManager.h"
#include "logicnet/PointCloud.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

const std::string kArm = std::string(INET_SOURCE_DIR) + "/nets/robots/imagenets-arm.urdf";

Pose T(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}
Pose Rot(const Eigen::Vector3d& a, double q) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(q, a).toRotationMatrix();
  return p;
}

/// All link poses of the arm by hand, from the URDF's numbers.
void handPoses(const Numbers& q, std::vector<Pose>& out) {
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ(), Y = Eigen::Vector3d::UnitY();
  out.resize(11);
  out[0] = Pose::Identity();
  out[1] = out[0] * T(0, 0, 0.1) * Rot(Z, q[0]);
  out[2] = out[1] * T(0, 0, 0.15) * Rot(Y, q[1]);
  out[3] = out[2] * T(0, 0, 0.45) * Rot(Y, q[2]);
  out[4] = out[3] * T(0, 0, 0.4) * Rot(Y, q[3]);
  out[5] = out[4] * T(0, 0, 0.08) * Rot(Z, q[4]);
  out[6] = out[5] * T(0, 0, 0.06) * Rot(Y, q[5]);
  out[7] = out[6] * T(0, 0, 0.03);
  out[8] = out[7] * T(-0.01, 0, 0.04) * T(-q[6], 0, 0);
  out[9] = out[7] * T(0.01, 0, 0.04) * T(q[6], 0, 0);
  out[10] = out[7] * T(-0.08, 0.06, 0.03);
}

struct FkNet {
  Net net;
  int input = 0, fk = 0;
  std::unique_ptr<Executor> ex;
  FkNet() {
    int load = net.addBlock("Robot/LoadRobot", "robot");
    net.block(load)->setParam("path", kArm);
    input = net.addBlock("Net/Input", "joints");
    net.block(input)->setParam("name", std::string("joints"));
    fk = net.addBlock("Robot/ForwardKinematics", "kinematics");
    net.block(fk)->setParam("link", std::string("gripper_camera"));
    if (!net.connect({load, "robot", fk, "robot"}).empty() || !net.connect({input, "out", fk, "joints"}).empty())
      throw Error("cannot wire the benchmark net");
    ex = std::make_unique<Executor>(net, RunOptions{.threads = 1});
  }
  const Pose& run(const Numbers& q) {
    injectInput(*net.block(input), Value::make<Numbers>(inet::type::Numbers, q));
    if (ex->run().status != RunStatus::Done) throw Error("the forward-kinematics net failed");
    return net.block(fk)->output("pose").get<Pose>();
  }
};

void BM_ForwardKinematics(benchmark::State& state) {
  FkNet n;
  std::vector<Pose> hand;
  Numbers q{0.3, -0.7, 1.1, 0.4, -1.2, 2.0, 0.02};
  double sink = 0;
  long k = 0;
  bench::compare(
      state,
      [&] {
        q[0] = 0.001 * static_cast<double>(++k % 1000);
        sink += n.run(q).translation().x();
      },
      [&] {
        handPoses(q, hand);
        sink += hand[10].translation().x();
      });
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_ForwardKinematics)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_SceneToWorld(benchmark::State& state) {
  // The camera cloud of the robot-scene net, computed once by the net itself.
  auto scene = loadNet(std::string(INET_SOURCE_DIR) + "/nets/robot-scene.inet");
  Executor sceneEx(*scene, RunOptions{.threads = 2});
  if (sceneEx.run().status != RunStatus::Done) {
    state.SkipWithError("nets/robot-scene.inet failed");
    return;
  }
  Value cloud = scene->blockByName("cloud")->output("cloud");
  const PointCloud& cam = cloud.get<PointCloud>();

  Net net;
  int load = net.addBlock("Robot/LoadRobot", "robot");
  net.block(load)->setParam("path", kArm);
  int input = net.addBlock("Net/Input", "joints");
  net.block(input)->setParam("name", std::string("joints"));
  int cin = net.addBlock("Net/Input", "cloud");
  net.block(cin)->setParam("name", std::string("cloud"));
  int fk = net.addBlock("Robot/ForwardKinematics", "kinematics");
  net.block(fk)->setParam("link", std::string("gripper_camera"));
  int tr = net.addBlock("PointCloud/TransformCloud", "world");
  if (!net.connect({load, "robot", fk, "robot"}).empty() || !net.connect({input, "out", fk, "joints"}).empty() ||
      !net.connect({cin, "out", tr, "cloud"}).empty() || !net.connect({fk, "pose", tr, "pose"}).empty()) {
    state.SkipWithError("cannot wire the benchmark net");
    return;
  }
  injectInput(*net.block(cin), cloud);
  Executor ex(net, RunOptions{.threads = 2});
  Numbers q{0, 0.6, 0.9, 0.0707963267948966, -1.5707963267948966, 0, 0};
  std::vector<Pose> hand;
  PointCloud out;
  double sink = 0;
  long k = 0;
  bench::compare(
      state,
      [&] {
        q[0] = 0.001 * static_cast<double>(++k % 100);
        injectInput(*net.block(input), Value::make<Numbers>(inet::type::Numbers, q));
        if (ex.run().status != RunStatus::Done) throw Error("the scene net failed");
        sink += net.block(tr)->output("cloud").get<PointCloud>()[0].x;
      },
      [&] {
        handPoses(q, hand);
        pcl::transformPointCloud(cam, out, Eigen::Affine3d(hand[10].matrix()));
        sink += out[0].x;
      },
      static_cast<double>(cam.size()));
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_SceneToWorld)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  PluginManager& pm = PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
