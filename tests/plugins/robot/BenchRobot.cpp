// Benchmarks of the robot plug-in, each against a hand-written baseline in the same run:
//  - ForwardKinematics: a net pass that takes new joint values (Net/Input) and poses the arm,
//    against the same chain of Eigen transforms written out by hand for all 15 links.
//  - InverseKinematics: a net pass that takes a new gripper pose (Net/Input) and moves a
//    simulated arm there with Robot/MoveToPose (KDL's Levenberg-Marquardt solver, started from
//    the previous solution), against the same KDL solver called by hand on the chain written out
//    from the URDF's numbers; poses along a smooth path, as a robot follows a target.
//  - SceneToWorld: the last stage of nets/robot-scene.inet (forward kinematics, then
//    PointCloud/TransformCloud of the 849k-point Aloe cloud) against Eigen + pcl::transformPointCloud.

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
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
#include "logicnet/RobotDevice.h"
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
  out.resize(15);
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
  // The pan-tilt head on its mast; its camera in the optical convention.
  static const Pose optical = Rot(Z, -M_PI / 2) * Rot(Eigen::Vector3d::UnitX(), -M_PI / 2);
  out[11] = out[0] * T(-0.3, 0, 0);
  out[12] = out[11] * T(0, 0, 0.85) * Rot(Z, q[7]);
  out[13] = out[12] * T(0, 0, 0.08) * Rot(Y, q[8]);
  out[14] = out[13] * T(0.05, 0, 0) * optical;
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
  Numbers q{0.3, -0.7, 1.1, 0.4, -1.2, 2.0, 0.02, 0.1, -0.2};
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

void BM_InverseKinematics(benchmark::State& state) {
  Net net;
  int load = net.addBlock("Robot/LoadRobot", "robot");
  net.block(load)->setParam("path", kArm);
  int dev = net.addBlock("Robot/SimulatedDevice", "arm");
  net.block(dev)->setParam("joints", std::string("shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3"));
  net.block(dev)->setParam("speed", 10000.0);
  int input = net.addBlock("Net/Input", "pose");
  net.block(input)->setParam("name", std::string("pose"));
  int move = net.addBlock("Robot/MoveToPose", "move");
  net.block(move)->setParam("wait", false);
  for (Link l : {Link{load, "robot", dev, "robot"}, Link{load, "robot", move, "robot"}, Link{dev, "device", move, "device"},
                 Link{input, "out", move, "pose"}})
    if (!net.connect(l).empty()) {
      state.SkipWithError("cannot wire the benchmark net");
      return;
    }
  Executor ex(net, RunOptions{.threads = 1});

  // The path: every joint swings gently; the poses of gripper_link along it, by hand.
  const Numbers q0{0.3, 0.5, 1.1, -0.6, 0.4, 0.2, 0, 0, 0};
  std::vector<Pose> path, hand;
  for (int i = 0; i < 1000; ++i) {
    Numbers q = q0;
    for (std::size_t k = 0; k < 6; ++k) q[k] += 0.3 * std::sin(0.0063 * i * (1.0 + 0.3 * static_cast<double>(k)));
    handPoses(q, hand);
    path.push_back(hand[7]);
  }
  // The arm's chain by hand: each joint, then the fixed shift to the next one.
  using KDL::Frame;
  using KDL::Joint;
  using KDL::Segment;
  using KDL::Vector;
  KDL::Chain chain;
  chain.addSegment(Segment(Joint(Joint::None), Frame(Vector(0, 0, 0.1))));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame(Vector(0, 0, 0.15))));
  chain.addSegment(Segment(Joint(Joint::RotY), Frame(Vector(0, 0, 0.45))));
  chain.addSegment(Segment(Joint(Joint::RotY), Frame(Vector(0, 0, 0.4))));
  chain.addSegment(Segment(Joint(Joint::RotY), Frame(Vector(0, 0, 0.08))));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame(Vector(0, 0, 0.06))));
  chain.addSegment(Segment(Joint(Joint::RotY), Frame(Vector(0, 0, 0.03))));
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, 0.1, 0.1, 0.1;
  KDL::ChainIkSolverPos_LMA lma(chain, L, 1e-10, 500, 1e-15);
  KDL::JntArray seed(6), out(6);
  for (unsigned k = 0; k < 6; ++k) seed(k) = q0[k];
  auto toFrame = [](const Pose& p) {
    const Eigen::Matrix3d& R = p.linear();
    return Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                 Vector(p.translation().x(), p.translation().y(), p.translation().z()));
  };
  // Start both at q0's pose.
  injectInput(*net.block(input), Value::make<Pose>(inet::type::Pose, path[0]));
  if (ex.run().status != RunStatus::Done) {
    state.SkipWithError("the inverse-kinematics net failed");
    return;
  }
  std::size_t i = 0, j = 0;
  double sink = 0;
  bench::compare(
      state,
      [&] {
        i = (i + 1) % path.size();
        injectInput(*net.block(input), Value::make<Pose>(inet::type::Pose, path[i]));
        RunResult r = ex.run();
        if (r.status != RunStatus::Done) throw Error("the inverse-kinematics net failed: " + r.failures.front().text);
        sink += net.block(move)->output("joints").get<Numbers>()[0];
      },
      [&] {
        j = (j + 1) % path.size();
        lma.CartToJnt(seed, toFrame(path[j]), out);
        seed = out;
        sink += out(0);
      });
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_InverseKinematics)->UseManualTime()->Unit(benchmark::kMicrosecond);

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
  Numbers q{0, 0.6, 0.9, 0.0707963267948966, -1.5707963267948966, 0, 0, 0, 0};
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
