// Robot devices: the simulated driver's timing, obstacles and stop against its own clock; the
// moving blocks (a move is sent once, limits and faults refuse or stop it); inverse kinematics
// with KDL checked by forward kinematics over 1,000 random reachable poses, the chain built from
// our model against the chain ROS's URDF parser builds; the pan-tilt head looking at points.

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cmath>
#include <random>

#include "BlockHarness.h"
#include "RobotTestUtil.h"
#include "Kinematics.h"
#include "SimulatedDevice.h"
#include "TestUtil.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"
#include "logicnet/RobotDevice.h"
#include "logicnet/RobotModel.h"

using namespace inet;
using namespace inet::test;
using inet::robot::ChainKinematics;
using inet::robot::SimulatedDevice;

namespace {

const std::string kArm = armUrdf();
const std::vector<std::string> kArmJoints{"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};

std::vector<DeviceJoint> deviceJoints(const std::vector<std::string>& names) {
  std::vector<DeviceJoint> out;
  for (const auto& n : names) {
    const RobotJoint& J = shippedArm().joints[static_cast<std::size_t>(shippedArm().jointIndex(n))];
    out.push_back({J.name, J.type, J.lower, J.upper, J.velocity});
  }
  return out;
}

/// A clock the test moves by hand, in ns.
struct ManualClock {
  std::shared_ptr<std::int64_t> t = std::make_shared<std::int64_t>(0);
  SimulatedDevice::Clock fn() const {
    auto p = t;
    return [p] { return *p; };
  }
  void advance(double seconds) { *t += static_cast<std::int64_t>(seconds * 1e9); }
};

std::vector<double> randomWithinLimits(std::mt19937& rng, const std::vector<DeviceJoint>& js) {
  std::vector<double> q;
  for (const auto& j : js) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return q;
}

/// The world pose of `link` with the arm's movable joints set from `names` = `q`, by RobotModel.
Pose modelPose(const std::vector<std::string>& names, const std::vector<double>& q, const std::string& link) {
  RobotModel m = shippedArm();
  std::vector<double> all(m.movable.size(), 0.0);
  auto movable = m.movableNames();
  for (std::size_t k = 0; k < names.size(); ++k)
    all[static_cast<std::size_t>(std::find(movable.begin(), movable.end(), names[k]) - movable.begin())] = q[k];
  m.pose(all);
  return m.linkPoses[static_cast<std::size_t>(m.linkIndex(link))];
}

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / M_PI;
}

}  // namespace

// ---- the simulated driver -------------------------------------------------------------------

TEST(SimulatedDevice, MovesAllJointsTogetherAtTheSlowestJointsUrdfVelocity) {
  ManualClock clock;
  // shoulder_pan: 2.0 rad/s, elbow: 2.5 rad/s in the URDF.
  SimulatedDevice d("arm", deviceJoints({"shoulder_pan", "elbow"}), {0, 0}, clock.fn());
  EXPECT_EQ(d.read().motion, DeviceState::Motion::Idle);
  EXPECT_TRUE(d.read().target.empty());
  d.moveTo({1.0, 2.0});  // 0.5 s for the pan, 0.8 s for the elbow: both take 0.8 s
  EXPECT_DOUBLE_EQ(d.duration({1.0, 2.0}), 0.8);
  clock.advance(0.4);
  DeviceState s = d.read();
  EXPECT_EQ(s.motion, DeviceState::Motion::Moving);
  EXPECT_NEAR(s.positions[0], 0.5, 1e-9);
  EXPECT_NEAR(s.positions[1], 1.0, 1e-9);
  EXPECT_EQ(s.target, (std::vector<double>{1.0, 2.0}));
  clock.advance(0.4);
  s = d.read();
  EXPECT_EQ(s.motion, DeviceState::Motion::Reached);
  EXPECT_EQ(s.positions, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(d.moves(), 1u);
  // A new move starts from where the joints are, halfway through another.
  d.configure(2.0, {});
  d.moveTo({0.0, 2.0});  // 1 rad of pan at 4 rad/s
  clock.advance(0.125);
  EXPECT_NEAR(d.read().positions[0], 0.5, 1e-9);
  d.moveTo({0.5, 0.0});  // from (0.5, 2.0): 2 rad of elbow at 5 rad/s
  clock.advance(0.2);
  s = d.read();
  EXPECT_NEAR(s.positions[0], 0.5, 1e-9);
  EXPECT_NEAR(s.positions[1], 1.0, 1e-9);
  EXPECT_EQ(d.moves(), 3u);
  // Stamps rise.
  Stamp a = d.read().stamp, b = d.read().stamp;
  EXPECT_TRUE(a.valid());
  EXPECT_LT(a.seq, b.seq);
}

TEST(SimulatedDevice, ObstacleStopsTheMoveWithAFaultAndRefusesMoves) {
  ManualClock clock;
  SimulatedDevice d("arm", deviceJoints({"shoulder_pan", "elbow"}), {0, 0}, clock.fn());
  d.configure(1.0, {{1, 1.2}});
  d.moveTo({0.5, 0.9});  // not through 1.2: fine
  clock.advance(1);
  EXPECT_EQ(d.read().motion, DeviceState::Motion::Reached);
  d.moveTo({0.5, 2.0});  // through 1.2 after 0.3 / 1.1 of the way
  clock.advance(0.05);
  EXPECT_EQ(d.read().motion, DeviceState::Motion::Moving);
  clock.advance(1);
  DeviceState s = d.read();
  EXPECT_EQ(s.motion, DeviceState::Motion::Fault);
  EXPECT_NEAR(s.positions[1], 1.2, 1e-9);
  EXPECT_NE(s.fault.find("joint 'elbow' is blocked at 1.2 rad"), std::string::npos) << s.fault;
  try {
    d.moveTo({0, 0});
    FAIL() << "a device with a fault moved";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has a fault"), std::string::npos) << e.what();
  }
}

TEST(SimulatedDevice, StopHoldsWhereTheJointsAreAndForgetsTheTarget) {
  ManualClock clock;
  SimulatedDevice d("head", deviceJoints({"head_pan", "head_tilt"}), {0, 0}, clock.fn());
  d.moveTo({1.5, 0});  // 1.5 rad/s: 1 s
  clock.advance(0.5);
  d.stop();
  clock.advance(1);
  DeviceState s = d.read();
  EXPECT_EQ(s.motion, DeviceState::Motion::Idle);
  EXPECT_NEAR(s.positions[0], 0.75, 1e-9);
  EXPECT_TRUE(s.target.empty());
  // So the same target is sent again.
  EXPECT_TRUE(device::moveOnce(d, {1.5, 0}, 1e-9));
  EXPECT_EQ(d.moves(), 2u);
}

TEST(SimulatedDevice, CheckTargetNamesTheJointAndTheLimits) {
  SimulatedDevice d("arm", deviceJoints({"shoulder_pan", "elbow"}), {0, 0});
  try {
    device::checkTarget(d, {0.0, 3.0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "joint 'elbow' of simulated device 'arm': target 3 rad is outside its limits [-2.6, 2.6]");
  }
  try {
    device::checkTarget(d, {0.0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("drives 2 joints (shoulder_pan, elbow)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(device::checkTarget(d, {NAN, 0.0}), Error);
  EXPECT_EQ(d.moves(), 0u);
}

// ---- kinematics -----------------------------------------------------------------------------

TEST(Kinematics, ChainEqualsTheModelsForwardKinematics) {
  std::mt19937 rng(1);
  for (const char* tip : {"gripper_link", "gripper_camera", "wrist_2_link"}) {
    ChainKinematics kin(shippedArm(), tip, deviceJoints(kArmJoints));
    for (int i = 0; i < 50; ++i) {
      auto q = randomWithinLimits(rng, deviceJoints(kArmJoints));
      Pose a = kin.forward(q), b = modelPose(kArmJoints, q, tip);
      EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12) << tip;
    }
  }
  ChainKinematics head(shippedArm(), "head_camera", deviceJoints({"head_pan", "head_tilt"}));
  Pose a = head.forward({0.4, -0.3}), b = modelPose({"head_pan", "head_tilt"}, {0.4, -0.3}, "head_camera");
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Kinematics, ChainEqualsTheOneRosUrdfParserBuilds) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(kArm, tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("base_link", "gripper_camera", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  KDL::ChainFkSolverPos_recursive fk(chain);
  ChainKinematics kin(shippedArm(), "gripper_camera", deviceJoints(kArmJoints));
  std::mt19937 rng(2);
  for (int i = 0; i < 100; ++i) {
    auto q = randomWithinLimits(rng, deviceJoints(kArmJoints));
    KDL::JntArray a(6);
    for (unsigned k = 0; k < 6; ++k) a(k) = q[k];
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(a, f), 0);
    Pose ours = kin.forward(q);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(ours.translation()(r), f.p(r), 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(ours.linear()(r, c), f.M(r, c), 1e-12);
    }
  }
}

TEST(Kinematics, ForwardOfInverseIsThePoseOver1000RandomReachablePoses) {
  auto js = deviceJoints(kArmJoints);
  ChainKinematics kin(shippedArm(), "gripper_link", js);
  std::mt19937 rng(3);
  const std::vector<double> seed(6, 0.0);
  double worstMm = 0, worstDeg = 0;
  int attempts = 0, failed = 0;
  for (int i = 0; i < 1000; ++i) {
    auto q = randomWithinLimits(rng, js);
    Pose goal = modelPose(kArmJoints, q, "gripper_link");
    auto s = kin.inverse(goal, seed, 1e-4, 0.01 * M_PI / 180);
    if (!s.ok) {
      ++failed;
      ADD_FAILURE() << "pose " << i << ": " << s.why;
      continue;
    }
    attempts += s.attempts;
    // Checked with the model's own forward kinematics, not the solver's.
    Pose reached = modelPose(kArmJoints, s.q, "gripper_link");
    worstMm = std::max(worstMm, (reached.translation() - goal.translation()).norm() * 1000);
    worstDeg = std::max(worstDeg, angleDeg(reached.linear(), goal.linear()));
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_GE(s.q[k], js[k].lower - 1e-9) << js[k].name;
      EXPECT_LE(s.q[k], js[k].upper + 1e-9) << js[k].name;
    }
  }
  EXPECT_EQ(failed, 0);
  EXPECT_LT(worstMm, 0.1);
  EXPECT_LT(worstDeg, 0.01);
  std::cout << "IK over 1000 poses: worst " << worstMm << " mm, " << worstDeg << " deg, "
            << static_cast<double>(attempts) / 1000 << " solver starts per pose\n";
}

TEST(Kinematics, OutOfReachSaysHowFarAndLimitsNameTheJoint) {
  auto js = deviceJoints(kArmJoints);
  ChainKinematics kin(shippedArm(), "gripper_link", js);
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(2.5, 0, 0.5);
  auto s = kin.inverse(far, std::vector<double>(6, 0.0), 1e-4, 1e-4, 10);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.why.find("out of reach of link 'gripper_link'"), std::string::npos) << s.why;
  EXPECT_GT(s.position, 1.0);  // the arm reaches about 1.2 m from the shoulder
  // A pose made with the elbow at 2.0, solved for a device whose elbow stops at 0.5.
  std::vector<double> q{0.2, 0.3, 2.0, 0.4, 0.5, 0.6};
  auto narrow = js;
  narrow[2].lower = -0.5;
  narrow[2].upper = 0.5;
  ChainKinematics limited(shippedArm(), "gripper_link", narrow);
  auto t = limited.inverse(modelPose(kArmJoints, q, "gripper_link"), std::vector<double>(6, 0.0), 1e-4, 1e-4, 20);
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.why.find("joint 'elbow'"), std::string::npos) << t.why;
  EXPECT_NE(t.why.find("outside its limits [-0.5, 0.5]"), std::string::npos) << t.why;
}

TEST(Kinematics, UnknownLinkAndAChainTheDeviceDoesNotDrive) {
  try {
    ChainKinematics k(shippedArm(), "gripper", deviceJoints(kArmJoints));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no link 'gripper'; its links are base_link"), std::string::npos) << e.what();
  }
  try {
    ChainKinematics k(shippedArm(), "head_camera", deviceJoints(kArmJoints));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is driven by the device"), std::string::npos) << e.what();
  }
}

// ---- the blocks -----------------------------------------------------------------------------

namespace {

std::shared_ptr<SimulatedDevice> fastDevice(const std::vector<std::string>& names, std::vector<double> start = {}) {
  auto js = deviceJoints(names);
  start.resize(js.size(), 0.0);
  auto d = std::make_shared<SimulatedDevice>("arm", js, start);
  d->configure(1000, {});  // about 2,000 rad/s: moves end within milliseconds
  return d;
}

}  // namespace

TEST(MoveToJoints, MovesOnceAndAReRunSendsNothing) {
  auto dev = fastDevice({"shoulder_pan", "elbow"});
  Harness h("Robot/MoveToJoints");
  h.input("device", RobotDeviceHandle(dev)).set("target", std::string("0.5, -1.0"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<Numbers>("joints"), (Numbers{0.5, -1.0}));
  EXPECT_TRUE(h.out<bool>("reached"));
  EXPECT_TRUE(h.out<bool>("moved"));
  EXPECT_TRUE(h.output("joints").stamp().valid());
  ASSERT_TRUE(h.run()) << h.error();  // the harness re-runs every block
  EXPECT_FALSE(h.out<bool>("moved"));
  EXPECT_EQ(dev->moves(), 1u);
  // By name: the other joint keeps the device's last target.
  h.set("target", std::string("elbow=0.25"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<Numbers>("joints"), (Numbers{0.5, 0.25}));
  EXPECT_EQ(dev->moves(), 2u);
  // The input wins over the parameter; the robot model comes out posed.
  h.input("target", Numbers{0.1, 0.2}).input("robot", shippedArm());
  ASSERT_TRUE(h.run()) << h.error();
  const RobotModel& posed = h.out<RobotModel>("robot");
  EXPECT_DOUBLE_EQ(posed.values[static_cast<std::size_t>(posed.jointIndex("elbow"))], 0.2);
  Pose want = modelPose({"shoulder_pan", "elbow"}, {0.1, 0.2}, "gripper_link");
  EXPECT_TRUE(posed.linkPoses[static_cast<std::size_t>(posed.linkIndex("gripper_link"))].isApprox(want, 1e-12));
}

TEST(MoveToJoints, OutsideTheLimitsFailsNamingTheJointAndNothingMoves) {
  auto dev = fastDevice({"shoulder_pan", "elbow"});
  Harness h("Robot/MoveToJoints");
  h.input("device", RobotDeviceHandle(dev)).set("target", std::string("0.5, 2.7"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("joint 'elbow' of simulated device 'arm': target 2.7 rad is outside its limits [-2.6, 2.6]"),
            std::string::npos)
      << h.error();
  h.set("target", std::string("wrist=0.1"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("has no joint 'wrist'; it drives shoulder_pan, elbow"), std::string::npos) << h.error();
  h.set("target", std::string("0.1"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("drives 2 joints"), std::string::npos) << h.error();
  h.set("target", std::string(""));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("parameter 'target' is empty"), std::string::npos) << h.error();
  EXPECT_EQ(dev->moves(), 0u);
}

TEST(MoveToJoints, FaultTimeOutAndNoWait) {
  auto dev = fastDevice({"shoulder_pan", "elbow"});
  dev->configure(1000, {{1, 1.0}});
  Harness h("Robot/MoveToJoints");
  h.input("device", RobotDeviceHandle(dev)).set("target", std::string("0, 2"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("simulated device 'arm' has a fault: joint 'elbow' is blocked at 1 rad"), std::string::npos)
      << h.error();

  auto slow = fastDevice({"shoulder_pan", "elbow"});
  slow->configure(0.01, {});  // 0.02 rad/s
  Harness t("Robot/MoveToJoints");
  t.input("device", RobotDeviceHandle(slow)).set("target", std::string("0.5, 0")).set("timeout", 0.05);
  EXPECT_FALSE(t.run());
  EXPECT_NE(t.error().find("did not reach the target within 0.05 s (moving; joint 'shoulder_pan' is"), std::string::npos)
      << t.error();
  t.set("wait", false).set("target", std::string("0.6, 0"));
  ASSERT_TRUE(t.run()) << t.error();
  EXPECT_FALSE(t.out<bool>("reached"));
  EXPECT_TRUE(t.out<bool>("moved"));
  EXPECT_LT(t.out<Numbers>("joints")[0], 0.1);
}

TEST(MoveToPose, ReachesThePoseAndAReRunSendsNothing) {
  auto dev = fastDevice(kArmJoints);
  std::vector<double> q{0.3, 0.5, 1.1, -0.6, 0.4, 0.2};
  Pose goal = modelPose(kArmJoints, q, "gripper_camera");
  Harness h("Robot/MoveToPose");
  h.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm()).input("pose", goal).set("link", std::string("gripper_camera"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_TRUE(h.out<bool>("reached"));
  EXPECT_TRUE(h.out<bool>("moved"));
  // Where the device is, by the model's forward kinematics.
  Pose at = modelPose(kArmJoints, h.out<Numbers>("joints"), "gripper_camera");
  EXPECT_LT((at.translation() - goal.translation()).norm(), 1e-4);
  EXPECT_LT(angleDeg(at.linear(), goal.linear()), 0.01);
  EXPECT_TRUE(h.out<Pose>("pose").isApprox(at, 1e-9));
  const RobotModel& posed = h.out<RobotModel>("robot");
  EXPECT_TRUE(posed.linkPoses[static_cast<std::size_t>(posed.linkIndex("gripper_camera"))].isApprox(at, 1e-9));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_FALSE(h.out<bool>("moved"));
  EXPECT_EQ(dev->moves(), 1u);
}

TEST(MoveToPose, OutOfReachAndUnknownLinkFailAndNothingMoves) {
  auto dev = fastDevice(kArmJoints);
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(0, 2.0, 0.3);
  Harness h("Robot/MoveToPose");
  h.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm()).input("pose", far);
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("the pose is out of reach of link 'gripper_link': the closest found is"), std::string::npos)
      << h.error();
  h.set("link", std::string("camera"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("parameter 'link': robot 'imagenets_arm' has no link 'camera'"), std::string::npos) << h.error();
  EXPECT_EQ(dev->moves(), 0u);
}

TEST(PanTilt, LooksAtThePointWithinTheTolerance) {
  auto dev = fastDevice({"head_pan", "head_tilt"});
  Harness h("Robot/PanTilt");
  h.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm());
  for (auto p : {Eigen::Vector3d(1.0, 0.3, 0.2), Eigen::Vector3d(0.6, -0.5, 0.9), Eigen::Vector3d(-0.3, 1.0, 0.5),
                 Eigen::Vector3d(0.2, 0.0, 1.6)}) {
    h.input("point", Numbers{p.x(), p.y(), p.z()});
    ASSERT_TRUE(h.run()) << h.error();
    Pose cam = modelPose({"head_pan", "head_tilt"}, h.out<Numbers>("joints"), "head_camera");
    Eigen::Vector3d dir = (p - cam.translation()).normalized();
    Eigen::Vector3d axis = cam.linear().col(2);
    EXPECT_LT(std::acos(std::clamp(axis.dot(dir), -1.0, 1.0)) * 180 / M_PI, 0.01) << p.transpose();
  }
  EXPECT_EQ(dev->moves(), 4u);
  ASSERT_TRUE(h.run());
  EXPECT_FALSE(h.out<bool>("moved"));
  EXPECT_EQ(dev->moves(), 4u);
}

TEST(PanTilt, PointOutsideTheTiltRangeNamesTheJointAnglesAndWrongDevice) {
  auto dev = fastDevice({"head_pan", "head_tilt"});
  Harness h("Robot/PanTilt");
  h.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm());
  h.input("point", Numbers{-0.3, 0.0, 0.1});  // straight below the head: tilt pi/2, the limit is 1.2
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("joint 'head_tilt'"), std::string::npos) << h.error();
  EXPECT_EQ(dev->moves(), 0u);
  Harness a("Robot/PanTilt");
  a.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm()).set("pan", 0.5).set("tilt", -0.25);
  ASSERT_TRUE(a.run()) << a.error();
  EXPECT_EQ(a.out<Numbers>("joints"), (Numbers{0.5, -0.25}));
  a.set("tilt", 1.5);
  EXPECT_FALSE(a.run());
  EXPECT_NE(a.error().find("joint 'head_tilt' of simulated device 'arm': target 1.5 rad is outside its limits [-1.2, 1.2]"),
            std::string::npos)
      << a.error();
  Harness w("Robot/PanTilt");
  w.input("device", RobotDeviceHandle(fastDevice(kArmJoints))).input("robot", shippedArm());
  EXPECT_FALSE(w.run());
  EXPECT_NE(w.error().find("a pan-tilt head has two, pan then tilt"), std::string::npos) << w.error();
}

TEST(JointState, StreamsTheMoveWithRisingStampsAndTheStatus) {
  ManualClock clock;
  auto dev = std::make_shared<SimulatedDevice>("head", deviceJoints({"head_pan", "head_tilt"}), std::vector<double>{0, 0},
                                               clock.fn());
  Harness h("Robot/JointState");
  h.input("device", RobotDeviceHandle(dev)).input("robot", shippedArm());
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::string>("status"), "idle");
  Stamp last = h.output("joints").stamp();
  dev->moveTo({1.5, 0});
  for (int i = 1; i <= 4; ++i) {
    clock.advance(0.25);
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_NEAR(h.out<Numbers>("joints")[0], 0.375 * i, 1e-9);
    EXPECT_EQ(h.out<bool>("moving"), i < 4);
    EXPECT_EQ(h.out<std::string>("status"), i < 4 ? "moving" : "reached");
    const RobotModel& posed = h.out<RobotModel>("robot");
    EXPECT_NEAR(posed.values[static_cast<std::size_t>(posed.jointIndex("head_pan"))], 0.375 * i, 1e-9);
    Stamp s = h.output("joints").stamp();
    EXPECT_GT(s.seq, last.seq);
    EXPECT_GE(s.ns, last.ns);
    last = s;
  }
}

TEST(SimulatedDeviceBlock, DrivesTheNamedJointsAndRefusesBadOnes) {
  Harness h("Robot/SimulatedDevice");
  h.input("robot", shippedArm()).set("name", std::string("head")).set("joints", std::string("head_pan, head_tilt"))
      .set("start", std::string("head_tilt=-0.4"));
  ASSERT_TRUE(h.run()) << h.error();
  RobotDeviceHandle d = h.out<RobotDeviceHandle>("device");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->name(), "simulated device 'head'");
  ASSERT_EQ(d->joints().size(), 2u);
  EXPECT_EQ(d->joints()[1].name, "head_tilt");
  EXPECT_DOUBLE_EQ(d->joints()[1].upper, 1.2);
  EXPECT_DOUBLE_EQ(d->joints()[1].velocity, 1.5);
  EXPECT_EQ(d->read().positions, (std::vector<double>{0, -0.4}));
  // The same configuration keeps the same device (a re-run does not reset the robot).
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.out<RobotDeviceHandle>("device").get(), d.get());
  // Every movable joint by default.
  Harness all("Robot/SimulatedDevice");
  all.input("robot", shippedArm());
  ASSERT_TRUE(all.run()) << all.error();
  EXPECT_EQ(all.out<RobotDeviceHandle>("device")->joints().size(), shippedArm().movable.size());

  h.set("joints", std::string("head_pan, finger_right_joint"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("joint 'finger_right_joint' of robot 'imagenets_arm' cannot be driven (it follows another joint)"),
            std::string::npos)
      << h.error();
  h.set("joints", std::string("head_pan, neck"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("has no joint 'neck'"), std::string::npos) << h.error();
  h.set("joints", std::string("head_pan, head_tilt")).set("start", std::string("head_tilt=2"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("parameter 'start': joint 'head_tilt' of simulated device 'head': target 2 rad is outside"),
            std::string::npos)
      << h.error();
  h.set("start", std::string("")).set("obstacle", std::string("elbow=1"));
  EXPECT_FALSE(h.run());
  EXPECT_NE(h.error().find("parameter 'obstacle': simulated device 'head' has no joint 'elbow'"), std::string::npos)
      << h.error();
}

// ---- a net: the arm moves its camera to a pose, the head looks at the camera ----------------

TEST(DeviceNet, ArmAndHeadMoveOnceOverReRunsAndAgainWhenTheTargetChanges) {
  for (bool incremental : {true, false}) {
    Net net;
    auto add = [&](const char* type, const char* name) { return net.addBlock(type, name); };
    int robot = add("Robot/LoadRobot", "robot"), armDev = add("Robot/SimulatedDevice", "arm"),
        headDev = add("Robot/SimulatedDevice", "head"), goal = add("Robot/PoseFromValues", "goal"),
        move = add("Robot/MoveToPose", "move"), look = add("Robot/PanTilt", "look");
    net.block(robot)->setParam("path", kArm);
    net.block(armDev)->setParam("joints", std::string("shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3"));
    net.block(armDev)->setParam("speed", 1000.0);
    net.block(headDev)->setParam("name", std::string("head"));
    net.block(headDev)->setParam("joints", std::string("head_pan, head_tilt"));
    net.block(headDev)->setParam("speed", 1000.0);
    net.block(goal)->setParam("x", 0.6);
    net.block(goal)->setParam("z", 0.5);
    net.block(goal)->setParam("pitch", M_PI / 2);  // the camera looks along +x
    net.block(move)->setParam("link", std::string("gripper_camera"));
    for (Link l : {Link{robot, "robot", armDev, "robot"}, Link{robot, "robot", headDev, "robot"},
                   Link{armDev, "device", move, "device"}, Link{robot, "robot", move, "robot"},
                   Link{goal, "pose", move, "pose"}, Link{headDev, "device", look, "device"},
                   Link{move, "robot", look, "robot"}, Link{move, "pose", look, "pose"}})
      ASSERT_EQ(net.connect(l), "");
    RunOptions o;
    o.incremental = incremental;
    Executor ex(net, o);
    auto devices = [&] {
      return std::pair{net.block(armDev)->output("device").get<RobotDeviceHandle>(),
                       net.block(headDev)->output("device").get<RobotDeviceHandle>()};
    };
    auto check = [&](double x) {
      // The gripper camera is at the goal; the head camera looks at it.
      const RobotModel& m = net.block(look)->output("robot").get<RobotModel>();
      Pose cam = m.linkPoses[static_cast<std::size_t>(m.linkIndex("gripper_camera"))];
      Pose head = m.linkPoses[static_cast<std::size_t>(m.linkIndex("head_camera"))];
      EXPECT_LT((cam.translation() - Eigen::Vector3d(x, 0, 0.5)).norm(), 1e-4);
      double off = std::acos(std::clamp(head.linear().col(2).dot((cam.translation() - head.translation()).normalized()), -1.0, 1.0));
      EXPECT_LT(off * 180 / M_PI, 0.01);
    };
    for (int run = 0; run < 3; ++run) {
      RunResult r = ex.run();
      ASSERT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures.front().text);
      auto [a, h] = devices();
      EXPECT_EQ(a->moves(), 1u) << "run " << run << (incremental ? " incremental" : " full");
      EXPECT_EQ(h->moves(), 1u) << "run " << run;
      check(0.6);
    }
    net.block(goal)->setParam("x", 0.7);
    ASSERT_EQ(ex.run().status, RunStatus::Done);
    auto [a, h] = devices();
    EXPECT_EQ(a->moves(), 2u);
    EXPECT_EQ(h->moves(), 2u);
    check(0.7);
  }
}
