#include "DeviceBlocks.h"

#include <algorithm>
#include <chrono>
#include <utility>
#include <cmath>
#include <sstream>
#include <thread>

#include "Kinematics.h"
#include "RobotBlocks.h"
#include "SimulatedDevice.h"
#include "logicnet/Clock.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"

namespace inet::robot {

namespace {

using device::jointNames;

int findJoint(const std::vector<DeviceJoint>& js, const std::string& name) {
  for (std::size_t k = 0; k < js.size(); ++k)
    if (js[k].name == name) return static_cast<int>(k);
  return -1;
}

/// "elbow=0.3, wrist_1=-1": the index of each named joint in `js` and its value. `what` names
/// the parameter in messages, `owner` the device.
std::vector<std::pair<std::size_t, double>> namedValues(const std::string& text, const std::vector<DeviceJoint>& js,
                                                        const std::string& what, const std::string& owner) {
  std::vector<std::pair<std::size_t, double>> out;
  for (const auto& item : splitItems(text)) {
    auto eq = item.find('=');
    if (eq == std::string::npos) throw Error(what + ": '" + item + "' is not name=value");
    std::string name = trimmed(item.substr(0, eq));
    int k = findJoint(js, name);
    if (k < 0) throw Error(what + ": " + owner + " has no joint '" + name + "'; it drives " + jointNames(js));
    Numbers v = parseNumberList(trimmed(item.substr(eq + 1)), what + " (joint '" + name + "')");
    if (v.size() != 1) throw Error(what + ": joint '" + name + "' needs one number");
    out.emplace_back(static_cast<std::size_t>(k), v[0]);
  }
  return out;
}

/// "elbow=0.3, wrist_1=-1" (the named joints; the others keep `base`) or "0.1, 0.2, ..." (one
/// value per joint).
std::vector<double> jointValues(const std::string& text, const std::vector<DeviceJoint>& js, std::vector<double> base,
                                const std::string& what, const std::string& owner) {
  if (trimmed(text).empty()) return base;
  if (text.find('=') == std::string::npos) {
    Numbers v = parseNumberList(text, what);
    if (v.size() != js.size())
      throw Error(what + " has " + std::to_string(v.size()) + " values but " + owner + " drives " +
                  std::to_string(js.size()) + " joints (" + jointNames(js) + "); give one each, or name=value");
    return v;
  }
  for (const auto& [k, v] : namedValues(text, js, what, owner)) base[k] = v;
  return base;
}

const RobotDeviceHandle& deviceIn(const ProcessContext& ctx, int i) {
  const RobotDeviceHandle& d = ctx.in<RobotDeviceHandle>(i);
  if (!d) throw Error("input 'device' holds no device");
  return d;
}

/// Waits until the device is within `tolerance` of `target`: a fault, a stop by someone else,
/// the time limit and a cancelled run end the wait with an error (a cancelled run stops the
/// device first).
DeviceState waitUntilReached(ProcessContext& ctx, RobotDevice& d, const std::vector<double>& target, double timeout,
                             double tolerance) {
  const std::int64_t deadline = steadyClockNs() + static_cast<std::int64_t>(timeout * 1e9);
  for (;;) {
    DeviceState s = d.read();
    if (s.motion == DeviceState::Motion::Fault) throw Error(d.name() + " has a fault: " + s.fault);
    std::size_t far = 0;
    double dist = device::farthest(target, s.positions, &far);
    if (dist <= tolerance) return s;
    if (s.motion == DeviceState::Motion::Idle)
      throw Error(d.name() + " stopped before it reached the target (joint '" + d.joints()[far].name + "' " +
                  device::number(dist) + " " + d.joints()[far].unit() + " away)");
    if (ctx.cancelled()) {
      d.stop();
      throw Error("the run was cancelled while " + d.name() + " moved; it was stopped");
    }
    std::int64_t left = deadline - steadyClockNs();
    if (left <= 0)
      throw Error(d.name() + " did not reach the target within " + device::number(timeout) + " s (" +
                  motionName(s.motion) + "; joint '" + d.joints()[far].name + "' is " + device::number(dist) + " " +
                  d.joints()[far].unit() + " away)");
    std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<std::int64_t>(left, 2'000'000)));
  }
}

/// Params every moving block has.
BlockInfo withMoveParams(BlockInfo&& info) {
  return std::move(info)
      .param(ParamSpec::boolean("wait", true)
                 .withDoc("true: the block ends when the device is at the target (what follows sees the robot "
                          "there); false: it sends the move and ends at once, 'reached' telling whether it is there"))
      .param(ParamSpec::real("timeout", 30, 0, 3600, 1)
                 .withDoc("With wait: the longest the move may take, s, in [0, 3600]; longer fails the block"))
      .param(ParamSpec::real("tolerance", 1e-6, 0, 1, 1e-6)
                 .withDoc("A joint within this of its target is there (rad or m), in [0, 1]; a new target within "
                          "it of the device's last one sends no move"));
}

/// Sends the move (once), waits if asked, and sets the joints, robot, reached and moved outputs.
void moveAndReport(ProcessContext& ctx, const Block& b, RobotDevice& d, const std::vector<double>& target, int robotIn,
                   int joints, int robotOut, int reached, int moved) {
  double tol = b.param<double>("tolerance");
  bool sent = device::moveOnce(d, target, tol);
  DeviceState s = b.param<bool>("wait") ? waitUntilReached(ctx, d, target, b.param<double>("timeout"), tol) : d.read();
  if (s.motion == DeviceState::Motion::Fault) throw Error(d.name() + " has a fault: " + s.fault);
  bool there = device::farthest(target, s.positions) <= tol;
  ctx.setStamp(s.stamp);
  if (ctx.has(robotIn)) ctx.out(robotOut, poseWithDevice(ctx.in<RobotModel>(robotIn), d, s.positions));
  ctx.out(joints, Numbers(s.positions));
  ctx.out(reached, there);
  ctx.out(moved, sent);
}

std::vector<double> startingPoint(RobotDevice& d) {
  DeviceState s = d.read();
  return s.target.size() == d.joints().size() ? s.target : s.positions;
}

}  // namespace

RobotModel poseWithDevice(RobotModel model, const RobotDevice& device, const std::vector<double>& q) {
  std::vector<double> all(model.movable.size(), 0.0);
  for (std::size_t k = 0; k < model.movable.size(); ++k) {
    auto j = static_cast<std::size_t>(model.movable[k]);
    if (j < model.values.size()) all[k] = model.values[j];
    int dk = device.jointIndex(model.joints[j].name);
    if (dk >= 0 && static_cast<std::size_t>(dk) < q.size()) all[k] = q[static_cast<std::size_t>(dk)];
  }
  model.pose(all);
  return model;
}

// ---- SimulatedDevice ------------------------------------------------------------------------

BlockInfo SimulatedDeviceBlock::describe() {
  return BlockInfo("Robot/SimulatedDevice",
                   "The simulated driver of a robot device: an arm, a pan-tilt head or any group of joints of a "
                   "robot model, with the joints' limits and velocities from the URDF. Moves run in real time: all "
                   "joints together on a straight line in joint space, arriving at the same moment, the slowest at "
                   "its URDF velocity times 'speed'. An obstacle stops a joint at a value with a fault, as a real "
                   "arm stops on a collision. The device outputs a handle that the moving blocks "
                   "(Robot/MoveToJoints, Robot/MoveToPose, Robot/PanTilt) and Robot/JointState take; a driver for "
                   "real hardware is a block of its own that outputs the same kind of handle. Reset puts the "
                   "joints back at 'start'.")
      .in(kRobot, inet::type::Robot, "The robot model (from Robot/LoadRobot): joint names, limits and velocities")
      .out(kDevice, inet::type::RobotDevice, "The device, for the blocks that move it or read its joints")
      .flag(Hardware)
      .param(ParamSpec::text("name", "arm").withDoc("The device's name in messages, e.g. arm or head"))
      .param(ParamSpec::text("joints", "")
                 .withDoc("The joints it drives, by name, separated by commas, in the order of its joint vectors; "
                          "empty: every movable joint of the model"))
      .param(ParamSpec::text("start", "")
                 .withDoc("Where the joints start: name=value items (the others at 0, or the nearest limit) or "
                          "one value per joint (rad or m)"))
      .param(ParamSpec::real("speed", 1, 0.01, 10000, 1)
                 .withDoc("Factor on every joint's URDF velocity (a joint without one moves at 1 rad/s or 0.25 "
                          "m/s), in [0.01, 10000]; large values make moves nearly instant in tests"))
      .param(ParamSpec::text("obstacle", "")
                 .withDoc("Simulated obstacles, e.g. \"elbow=1.2\": a move that takes the joint through that value "
                          "stops there with a fault; empty: none"));
}

void SimulatedDeviceBlock::reset() {
  device_.reset();
  key_.clear();
}

void SimulatedDeviceBlock::process(ProcessContext& ctx) {
  const RobotModel& r = requireRobot(ctx, kRobot);
  std::string name = trimmed(param<std::string>("name"));
  if (name.empty()) throw Error("parameter 'name' is empty: name the device, e.g. arm");
  std::vector<DeviceJoint> js;
  auto add = [&](const RobotJoint& J) {
    DeviceJoint d;
    d.name = J.name;
    d.type = J.type;
    d.lower = J.lower;
    d.upper = J.upper;
    d.velocity = J.velocity;
    js.push_back(d);
  };
  std::vector<std::string> names = splitItems(param<std::string>("joints"));
  if (names.empty()) {
    for (int j : r.movable) add(r.joints[static_cast<std::size_t>(j)]);
  } else {
    auto movable = [&] {
      std::string s;
      for (const auto& m : r.movableNames()) s += (s.empty() ? "" : ", ") + m;
      return s;
    };
    for (const auto& n : names) {
      int j = r.jointIndex(n);
      if (j < 0) throw Error("parameter 'joints': robot '" + r.name + "' has no joint '" + n + "'; its movable joints are " + movable());
      const RobotJoint& J = r.joints[static_cast<std::size_t>(j)];
      if (!J.movable())
        throw Error("parameter 'joints': joint '" + n + "' of robot '" + r.name + "' cannot be driven (" +
                    (J.mimic >= 0 ? "it follows another joint" : "it is fixed") + "); its movable joints are " + movable());
      if (findJoint(js, n) >= 0) throw Error("parameter 'joints' names joint '" + n + "' twice");
      add(J);
    }
  }
  if (js.empty()) throw Error("robot '" + r.name + "' has no movable joint to drive");
  std::vector<double> zero(js.size(), 0.0);
  for (std::size_t k = 0; k < js.size(); ++k)
    if (js[k].limited() && js[k].lower <= js[k].upper) zero[k] = std::clamp(0.0, js[k].lower, js[k].upper);
  std::string owner = "simulated device '" + name + "'";
  std::vector<double> start = jointValues(param<std::string>("start"), js, zero, "parameter 'start'", owner);
  std::vector<SimulatedDevice::Obstacle> obstacles;
  for (const auto& [k, v] : namedValues(param<std::string>("obstacle"), js, "parameter 'obstacle'", owner))
    obstacles.push_back({k, v});
  std::ostringstream key;
  key.precision(17);
  key << r.name << '\n' << r.file << '\n' << name << '\n';
  for (std::size_t k = 0; k < js.size(); ++k)
    key << js[k].name << ' ' << static_cast<int>(js[k].type) << ' ' << js[k].lower << ' ' << js[k].upper << ' '
        << js[k].velocity << ' ' << start[k] << '\n';
  if (!device_ || key.str() != key_) {
    // Checked like any move, so that a start outside the limits names its joint.
    auto dev = std::make_shared<SimulatedDevice>(name, js, start);
    try {
      device::checkTarget(*dev, start);
    } catch (const Error& e) {
      throw Error(std::string("parameter 'start': ") + e.what());
    }
    device_ = std::move(dev);
    key_ = key.str();
  }
  device_->configure(param<double>("speed"), std::move(obstacles));
  ctx.out(kDevice, RobotDeviceHandle(device_));
}

// ---- MoveToJoints ---------------------------------------------------------------------------

BlockInfo MoveToJoints::describe() {
  return withMoveParams(BlockInfo("Robot/MoveToJoints",
                 "Moves a robot device to joint values. The target comes from the 'target' input or the 'target' "
                 "parameter; a target outside a joint's limits fails the block naming the joint, before anything "
                 "moves. A move is sent only when the target differs from the device's last one, so a re-run of "
                 "the net does not move the robot again. With wait the block ends when the device is there "
                 "(a fault, a time-out or a cancelled run fail it; a cancelled run stops the device). Link 'after' "
                 "to order moves: a move waits for that value (the image taken at the previous position, say).")
      .in(kDevice, inet::type::RobotDevice, "The device to move (Robot/SimulatedDevice or a hardware driver)")
      .in(kTarget, inet::type::Numbers, "Optional: one value per device joint (rad or m); else the 'target' parameter",
          true)
      .in(kRobot, inet::type::Robot, "Optional: the robot model, output posed with the joints where the move ended", true)
      .in(kAfter, inet::type::Any, "Optional: any value; the move starts only once it is there", true)
      .out(kJoints, inet::type::Numbers, "Where the device's joints are when the block ends")
      .out(kRobotOut, inet::type::Robot, "The robot model posed with them (only when 'robot' is linked)")
      .out(kReached, inet::type::Bool, "true when every joint is within 'tolerance' of its target")
      .out(kMoved, inet::type::Bool, "true when this execution sent a move (false: the device already had this target)")
      .flag(Hardware)
      .param(ParamSpec::text("target", "")
                 .withDoc("The target when the input is unlinked: name=value items (e.g. \"elbow=0.5, wrist_1=-1\"; "
                          "the other joints keep the device's last target) or one value per joint")));
}

void MoveToJoints::process(ProcessContext& ctx) {
  RobotDevice& d = *deviceIn(ctx, kDevice);
  std::vector<double> target;
  if (ctx.has(kTarget)) {
    target = ctx.in<Numbers>(kTarget);
  } else {
    std::string text = param<std::string>("target");
    if (trimmed(text).empty()) throw Error("parameter 'target' is empty and input 'target' is not linked: give the joint values");
    target = jointValues(text, d.joints(), startingPoint(d), "parameter 'target'", d.name());
  }
  moveAndReport(ctx, *this, d, target, kRobot, kJoints, kRobotOut, kReached, kMoved);
}

// ---- Kinematics cache -----------------------------------------------------------------------

KinematicsCache::KinematicsCache() = default;
KinematicsCache::~KinematicsCache() = default;

const ChainKinematics& KinematicsCache::get(const RobotModel& model, const std::string& tip, const RobotDevice& device) {
  Key key{model.name, model.file, tip, model.values, model.base.matrix(), {}, {}};
  for (const auto& j : device.joints()) {
    key.joints.push_back(j.name);
    key.limits.push_back(j.lower);
    key.limits.push_back(j.upper);
  }
  if (!kin_ || !(key == key_)) {
    try {
      kin_ = std::make_unique<ChainKinematics>(model, tip, device.joints());
    } catch (const Error& e) {
      throw Error(std::string("parameter 'link': ") + e.what());
    }
    key_ = std::move(key);
  }
  return *kin_;
}

// ---- MoveToPose -----------------------------------------------------------------------------

BlockInfo MoveToPose::describe() {
  return withMoveParams(BlockInfo("Robot/MoveToPose",
                 "Moves a robot device so that a link (the gripper, the camera on it) reaches a pose in the world. "
                 "Inverse kinematics with the Levenberg-Marquardt solver of orocos KDL on the chain from the root "
                 "link to that link: it starts from where the device is (so the nearest solution wins), then "
                 "from other starting points, and accepts only joint values inside the limits that reach the "
                 "pose within the tolerances. A pose out of reach, or reachable only outside a joint's limits, "
                 "fails the block with the closest distance found or the joint. Joints of the chain that this "
                 "device does not drive keep the values the robot model was posed with. A re-run with the same "
                 "pose sends no move.")
      .in(kDevice, inet::type::RobotDevice, "The device to move")
      .in(kRobot, inet::type::Robot, "The robot model (from Robot/LoadRobot or posed by another block)")
      .in(kPose, inet::type::Pose, "The target: the world pose of the link (link-to-world)")
      .in(kAfter, inet::type::Any, "Optional: any value; the move starts only once it is there", true)
      .out(kJoints, inet::type::Numbers, "Where the device's joints are when the block ends")
      .out(kPoseOut, inet::type::Pose, "The link's world pose there (forward kinematics)")
      .out(kRobotOut, inet::type::Robot, "The robot model posed with the device's joints")
      .out(kReached, inet::type::Bool, "true when every joint is within 'tolerance' of the solution")
      .out(kMoved, inet::type::Bool, "true when this execution sent a move")
      .flag(Hardware)
      .param(ParamSpec::text("link", "gripper_link").withDoc("The link that is moved to the pose"))
      .param(ParamSpec::real("positionTolerance", 1e-4, 1e-7, 0.1, 1e-4)
                 .withDoc("How far from the pose's position the link may end, m, in [1e-7, 0.1]"))
      .param(ParamSpec::real("angleTolerance", 0.01, 1e-5, 10, 0.01)
                 .withDoc("How far from the pose's rotation, degrees, in [1e-5, 10]")));
}

void MoveToPose::process(ProcessContext& ctx) {
  RobotDevice& d = *deviceIn(ctx, kDevice);
  const RobotModel& r = requireRobot(ctx, kRobot);
  const Pose& goal = ctx.in<Pose>(kPose);
  if (!goal.matrix().allFinite()) throw Error("input 'pose' has non-finite entries");
  std::string link = trimmed(param<std::string>("link"));
  if (link.empty()) throw Error("parameter 'link' is empty: name the link to move, e.g. gripper_link");
  const ChainKinematics& kin = kin_.get(r, link, d);
  const double posTol = param<double>("positionTolerance"), angTol = param<double>("angleTolerance") * M_PI / 180;
  std::vector<double> seed = startingPoint(d);
  std::vector<double> target;
  // The device's target already reaches the pose: keep it (the same pose never moves twice).
  Pose there = kin.forward(seed);
  if ((there.translation() - goal.translation()).norm() <= posTol &&
      Eigen::AngleAxisd(there.linear().transpose() * goal.linear()).angle() <= angTol) {
    target = seed;
  } else {
    ChainKinematics::Solution s = kin.inverse(goal, seed, posTol, angTol);
    if (!s.ok) throw Error(s.why);
    target = s.q;
  }
  moveAndReport(ctx, *this, d, target, kRobot, kJoints, kRobotOut, kReached, kMoved);
  ctx.out(kPoseOut, kin.forward(target));
}

// ---- PanTilt --------------------------------------------------------------------------------

BlockInfo PanTilt::describe() {
  return withMoveParams(BlockInfo("Robot/PanTilt",
                 "Points a pan-tilt head: at the 'point' input or at the origin of the 'pose' input (a point in "
                 "the world: the head turns until the camera link's viewing axis goes through it), or else to "
                 "the 'pan' and 'tilt' angles. The device "
                 "is the head (two joints, pan first); the look-at angles are solved on the chain from the root "
                 "to 'link' and must lie inside the joints' limits, or the block fails naming the joint. A re-run "
                 "with the same point or angles sends no move.")
      .in(kDevice, inet::type::RobotDevice, "The pan-tilt head (a device with two joints: pan, then tilt)")
      .in(kRobot, inet::type::Robot, "The robot model the head belongs to")
      .in(kPoint, inet::type::Numbers, "Optional: x y z of the point to look at, world frame, m", true)
      .in(kPose, inet::type::Pose, "Optional: look at this pose's origin (the gripper, an object found)", true)
      .in(kAfter, inet::type::Any, "Optional: any value; the move starts only once it is there", true)
      .out(kJoints, inet::type::Numbers, "The head's pan and tilt when the block ends, rad")
      .out(kRobotOut, inet::type::Robot, "The robot model posed with them")
      .out(kReached, inet::type::Bool, "true when both joints are within 'tolerance' of their targets")
      .out(kMoved, inet::type::Bool, "true when this execution sent a move")
      .flag(Hardware)
      .param(ParamSpec::real("pan", 0, -6.3, 6.3, 0.05).withDoc("Pan angle when 'point' is unlinked, rad, in [-6.3, 6.3]"))
      .param(ParamSpec::real("tilt", 0, -6.3, 6.3, 0.05).withDoc("Tilt angle when 'point' is unlinked, rad, in [-6.3, 6.3]"))
      .param(ParamSpec::text("link", "head_camera").withDoc("The camera link that looks at the point"))
      .param(ParamSpec::choice("axis", {"z", "x"}, "z")
                 .withDoc("The link's viewing axis")
                 .withChoiceDocs({"+z: the optical convention of cameras (z forward, x right, y down)",
                                  "+x: the body convention of ROS (x forward, z up)"}))
      .param(ParamSpec::real("angleTolerance", 0.01, 1e-5, 10, 0.01)
                 .withDoc("How far off the point the axis may end, degrees, in [1e-5, 10]")));
}

void PanTilt::process(ProcessContext& ctx) {
  RobotDevice& d = *deviceIn(ctx, kDevice);
  const RobotModel& r = requireRobot(ctx, kRobot);
  if (d.joints().size() != 2)
    throw Error("input 'device': " + d.name() + " drives " + std::to_string(d.joints().size()) + " joints (" +
                jointNames(d.joints()) + "); a pan-tilt head has two, pan then tilt");
  std::vector<double> target;
  if (ctx.has(kPoint) || ctx.has(kPose)) {
    Eigen::Vector3d at;
    if (ctx.has(kPoint)) {
      const Numbers& p = ctx.in<Numbers>(kPoint);
      if (p.size() != 3 || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw Error("input 'point' must be three finite numbers x y z, not " + std::to_string(p.size()) + " values");
      at = {p[0], p[1], p[2]};
    } else {
      at = ctx.in<Pose>(kPose).translation();
      if (!at.allFinite()) throw Error("input 'pose' has non-finite entries");
    }
    std::string link = trimmed(param<std::string>("link"));
    const ChainKinematics& kin = kin_.get(r, link, d);
    Eigen::Vector3d axis = param<std::string>("axis") == "x" ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    ChainKinematics::Solution s = kin.aim(at, axis, startingPoint(d), param<double>("angleTolerance") * M_PI / 180);
    if (!s.ok) throw Error(s.why);
    target = s.q;
  } else {
    target = {param<double>("pan"), param<double>("tilt")};
  }
  moveAndReport(ctx, *this, d, target, kRobot, kJoints, kRobotOut, kReached, kMoved);
}

// ---- JointState -----------------------------------------------------------------------------

BlockInfo JointState::describe() {
  return BlockInfo("Robot/JointState",
                   "Reads where a robot device's joints are, every pass: a stream of joint states stamped with "
                   "the time they were read, with whether the device moves and its status (idle, moving, "
                   "reached, or fault with the device's reason). With the robot model linked it also outputs the "
                   "model posed with those joints, for the 3D view or forward kinematics.")
      .in(kDevice, inet::type::RobotDevice, "The device to read")
      .in(kRobot, inet::type::Robot, "Optional: the robot model to pose", true)
      .out(kJoints, inet::type::Numbers, "The joint positions, one per device joint (rad or m)")
      .out(kRobotOut, inet::type::Robot, "The robot model posed with them (only when 'robot' is linked)")
      .out(kMoving, inet::type::Bool, "true while the device moves")
      .out(kStatus, inet::type::String, "idle, moving, reached, or \"fault: \" and the reason")
      .flag(Stream | Hardware);
}

void JointState::process(ProcessContext& ctx) {
  RobotDevice& d = *deviceIn(ctx, kDevice);
  DeviceState s = d.read();
  ctx.setStamp(s.stamp);
  if (ctx.has(kRobot)) ctx.out(kRobotOut, poseWithDevice(requireRobot(ctx, kRobot), d, s.positions));
  ctx.out(kJoints, Numbers(s.positions));
  ctx.out(kMoving, s.motion == DeviceState::Motion::Moving);
  std::string status = motionName(s.motion);
  if (s.motion == DeviceState::Motion::Fault) status += ": " + s.fault;
  ctx.out(kStatus, status);
}

}  // namespace inet::robot
