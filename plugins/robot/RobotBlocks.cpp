#include "RobotBlocks.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <opencv2/core.hpp>

#include "UrdfLoader.h"
#include "logicnet/Pose.h"

namespace inet::robot {

namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool toDouble(const std::string& s, double& x) {
  const char* b = s.c_str();
  char* e = nullptr;
  x = std::strtod(b, &e);
  return e != b && *e == '\0' && std::isfinite(x);
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

const Pose& requirePose(const ProcessContext& ctx, int i, const char* port) {
  const Pose& p = ctx.in<Pose>(i);
  if (!p.matrix().allFinite()) throw Error(std::string("input '") + port + "' has non-finite entries");
  return p;
}

}  // namespace

const RobotModel& requireRobot(const ProcessContext& ctx, int i) {
  const RobotModel& r = ctx.in<RobotModel>(i);
  if (r.links.empty()) throw Error("input 'robot' is an empty robot model (no links)");
  return r;
}

Numbers parseNumberList(const std::string& text, const std::string& what) {
  Numbers out;
  std::string t = text;
  std::replace(t.begin(), t.end(), ' ', ',');
  std::replace(t.begin(), t.end(), '\t', ',');
  for (const auto& w : splitItems(t)) {
    double x = 0;
    if (!toDouble(w, x)) throw Error(what + ": '" + w + "' is not a number");
    out.push_back(x);
  }
  return out;
}

Eigen::Matrix3d fromRollPitchYaw(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put all of the rotation about z into yaw
    roll = 0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

// ---- LoadRobot ------------------------------------------------------------------------------

BlockInfo LoadRobot::describe() {
  return BlockInfo("Robot/LoadRobot",
                   "Reads a robot description in URDF (the Unified Robot Description Format of ROS): its links with "
                   "their visual shapes (boxes, cylinders, spheres and STL/Collada meshes) and colours, and the "
                   "revolute, continuous, prismatic and fixed joints between them with their axes and limits. The "
                   "file is checked before use: malformed XML, a joint whose parent or child link does not exist, a "
                   "link with two parents (a kinematic loop), several root links, an unsupported geometry or joint "
                   "type and a missing mesh file each fail with the file, the line and the link or joint. The model "
                   "comes out posed at zero joint values.")
      .out(kRobot, inet::type::Robot, "The robot model, posed with every joint at 0")
      .out(kJoints, inet::type::Int, "Number of movable joints (not counting fixed and mimic joints)")
      .flag(Source)
      .param(ParamSpec::path("path", "robots/imagenets-arm.urdf", "URDF files (*.urdf *.xml)")
                 .withDoc("The URDF file; a relative path is taken from the net's folder. Mesh file names in it "
                          "are taken from the URDF's own folder"))
      .param(ParamSpec::path("packages", "")
                 .withDoc("The folder that holds the package folders of package://NAME/... mesh names: they are "
                          "read from PACKAGES/NAME/...; a relative path is taken from the net's folder. Needed only "
                          "when the URDF uses package://"));
}

void LoadRobot::process(ProcessContext& ctx) {
  std::string path = param<std::string>("path");
  if (path.empty()) throw Error("parameter 'path' is empty: name a URDF file");
  std::string packages = param<std::string>("packages");
  if (!packages.empty()) packages = resolvePath(baseDir(), packages);
  RobotModel r = loadUrdf(resolvePath(baseDir(), path), packages);
  auto n = static_cast<std::int64_t>(r.movable.size());
  ctx.out(kRobot, std::move(r));
  ctx.out<std::int64_t>(kJoints, n);
}

// ---- ForwardKinematics ----------------------------------------------------------------------

BlockInfo ForwardKinematics::describe() {
  return BlockInfo("Robot/ForwardKinematics",
                   "Forward kinematics: sets the robot's joints and computes where every link is. Each link's world "
                   "pose is its parent's pose times the joint's fixed origin times the joint's motion (a rotation "
                   "by the joint value about the axis for revolute and continuous joints, a shift along the axis "
                   "for prismatic ones); mimic joints follow their joint. The joint values come from the 'joints' "
                   "input (all movable joints, in the URDF's order) and/or the 'joints' parameter (some joints by "
                   "name; these win), the rest are 0. Values outside a joint's limits fail the block, or with "
                   "limits=clamp are clamped to the limit with a warning in the log.")
      .in(kRobotIn, inet::type::Robot, "The robot model (from Robot/LoadRobot)")
      .in(kJointsIn, inet::type::Numbers,
          "Optional: one value for every movable joint, in the order of the URDF file (rad for revolute and "
          "continuous joints, m for prismatic ones)",
          true)
      .in(kBase, inet::type::Pose, "Optional: the world pose of the robot's root link (identity when unlinked)", true)
      .out(kRobotOut, inet::type::Robot, "The robot model posed: joint values and world poses of all links filled")
      .out(kPose, inet::type::Pose, "The world pose of the link named by 'link' (link-to-world, in metres)")
      .out(kJointsOut, inet::type::Numbers, "The values of the movable joints that were used, in the URDF's order")
      .param(ParamSpec::text("joints", "")
                 .withDoc("Joint values by name, e.g. \"shoulder_lift=0.3, elbow=-1.2\" (rad, or m for prismatic "
                          "joints); they override the 'joints' input; joints named nowhere are 0"))
      .param(ParamSpec::text("link", "")
                 .withDoc("The link whose world pose is output at 'pose', e.g. gripper_camera; empty: the last link "
                          "of the URDF file"))
      .param(ParamSpec::choice("limits", {"error", "clamp"}, "error")
                 .withDoc("What to do with a value outside a joint's [lower, upper] limits")
                 .withChoiceDocs({"fail the block, naming the joint, the value and the limits",
                                  "clamp it to the nearest limit and log a warning"}));
}

void ForwardKinematics::process(ProcessContext& ctx) {
  RobotModel r = requireRobot(ctx, kRobotIn);
  std::vector<std::string> names = r.movableNames();
  Numbers q(r.movable.size(), 0.0);
  if (ctx.has(kJointsIn)) {
    const Numbers& in = ctx.in<Numbers>(kJointsIn);
    if (in.size() != q.size())
      throw Error("input 'joints' has " + std::to_string(in.size()) + " values, robot '" + r.name + "' has " +
                  std::to_string(q.size()) + " movable joints (" + joinNames(names) + ")");
    for (std::size_t k = 0; k < in.size(); ++k)
      if (!std::isfinite(in[k])) throw Error("input 'joints': value " + std::to_string(k) + " (" + names[k] + ") is not finite");
    q = in;
  }
  for (const auto& item : splitItems(param<std::string>("joints"))) {
    auto eq = item.find('=');
    if (eq == std::string::npos) throw Error("parameter 'joints': '" + item + "' is not name=value");
    std::string name = trimmed(item.substr(0, eq));
    double x = 0;
    if (!toDouble(trimmed(item.substr(eq + 1)), x))
      throw Error("parameter 'joints': the value of '" + name + "' is not a number: '" + trimmed(item.substr(eq + 1)) + "'");
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      int j = r.jointIndex(name);
      std::string why = j < 0 ? "has no joint '" + name + "'"
                              : "cannot set joint '" + name + "' (" +
                                    (r.joints[static_cast<std::size_t>(j)].mimic >= 0 ? "it follows another joint" : "it is fixed") + ")";
      throw Error("parameter 'joints': robot '" + r.name + "' " + why + "; its movable joints are " + joinNames(names));
    }
    q[static_cast<std::size_t>(it - names.begin())] = x;
  }
  bool clamp = param<std::string>("limits") == "clamp";
  auto check = [&](const RobotJoint& J, double& v) {
    if (!J.limited()) return;
    const double tol = 1e-12 * std::max(1.0, std::abs(J.upper - J.lower));
    if (v >= J.lower - tol && v <= J.upper + tol) return;
    std::string text = "joint '" + J.name + "' = " + fmt(v) + " is outside its limits [" + fmt(J.lower) + ", " +
                       fmt(J.upper) + "]";
    if (!clamp) throw Error(text + " (set limits=clamp to clamp instead)");
    v = std::clamp(v, J.lower, J.upper);
    ctx.log(LogLevel::Warning, text + "; clamped to " + fmt(v));
  };
  for (std::size_t k = 0; k < q.size(); ++k) check(r.joints[static_cast<std::size_t>(r.movable[k])], q[k]);
  if (ctx.has(kBase)) r.base = requirePose(ctx, kBase, "base");
  r.pose(q);
  for (std::size_t j = 0; j < r.joints.size(); ++j) {  // mimic joints have limits too
    const RobotJoint& J = r.joints[j];
    if (J.mimic < 0 || !J.limited()) continue;
    double v = r.values[j];
    check(J, v);
    if (v != r.values[j]) throw Error("joint '" + J.name + "' follows joint '" + r.joints[static_cast<std::size_t>(J.mimic)].name +
                                      "' outside its own limits; clamp that joint instead");
  }

  std::string link = param<std::string>("link");
  int li = link.empty() ? static_cast<int>(r.links.size()) - 1 : r.linkIndex(link);
  if (li < 0) {
    std::vector<std::string> all;
    for (const auto& l : r.links) all.push_back(l.name);
    throw Error("parameter 'link': robot '" + r.name + "' has no link '" + link + "'; its links are " + joinNames(all));
  }
  Pose p = r.linkPoses[static_cast<std::size_t>(li)];
  ctx.out(kRobotOut, std::move(r));
  ctx.out(kPose, p);
  ctx.out(kJointsOut, std::move(q));
}

// ---- ComposePose ----------------------------------------------------------------------------

BlockInfo ComposePose::describe() {
  return BlockInfo("Robot/ComposePose",
                   "Chains two rigid transforms: pose = a * b, so a point p in the frame of b goes to a * (b * p). "
                   "With a = the gripper's world pose and b = the camera's pose on the gripper, the result is the "
                   "camera's world pose. Either factor can be inverted first (a^-1 * b gives b relative to a).")
      .in(kA, inet::type::Pose, "The left factor (e.g. gripper-to-world)")
      .in(kB, inet::type::Pose, "The right factor (e.g. camera-to-gripper)")
      .out(kPose, inet::type::Pose, "a * b (with the chosen inversions)")
      .param(ParamSpec::boolean("invertA", false).withDoc("true: use a^-1 instead of a"))
      .param(ParamSpec::boolean("invertB", false).withDoc("true: use b^-1 instead of b"));
}

void ComposePose::process(ProcessContext& ctx) {
  Pose a = requirePose(ctx, kA, "a"), b = requirePose(ctx, kB, "b");
  if (param<bool>("invertA")) a = a.inverse();
  if (param<bool>("invertB")) b = b.inverse();
  ctx.out(kPose, Pose(a * b));
}

// ---- PoseFromValues -------------------------------------------------------------------------

BlockInfo PoseFromValues::describe() {
  return BlockInfo("Robot/PoseFromValues",
                   "Makes a fixed rigid transform from a translation x y z and a rotation roll pitch yaw, as in a "
                   "URDF <origin>: R = Rz(yaw) * Ry(pitch) * Rx(roll), that is roll about x first, then pitch about "
                   "y, then yaw about z, all about the fixed axes. Use it for a camera mounted on a gripper or for "
                   "the second camera of a stereo rig.")
      .out(kPose, inet::type::Pose, "The transform (child-to-parent: p_parent = pose * p_child)")
      .flag(Source)
      .param(ParamSpec::real("x", 0, -1000, 1000, 0.01).withDoc("Translation along x in m, in [-1000, 1000]"))
      .param(ParamSpec::real("y", 0, -1000, 1000, 0.01).withDoc("Translation along y in m, in [-1000, 1000]"))
      .param(ParamSpec::real("z", 0, -1000, 1000, 0.01).withDoc("Translation along z in m, in [-1000, 1000]"))
      .param(ParamSpec::real("roll", 0, -6.3, 6.3, 0.01).withDoc("Rotation about x in rad, in [-6.3, 6.3]"))
      .param(ParamSpec::real("pitch", 0, -6.3, 6.3, 0.01).withDoc("Rotation about y in rad, in [-6.3, 6.3]"))
      .param(ParamSpec::real("yaw", 0, -6.3, 6.3, 0.01).withDoc("Rotation about z in rad, in [-6.3, 6.3]"));
}

void PoseFromValues::process(ProcessContext& ctx) {
  Pose p = Pose::Identity();
  p.linear() = fromRollPitchYaw(param<double>("roll"), param<double>("pitch"), param<double>("yaw"));
  p.translation() = Eigen::Vector3d(param<double>("x"), param<double>("y"), param<double>("z"));
  ctx.out(kPose, p);
}

// ---- PoseToValues ---------------------------------------------------------------------------

BlockInfo PoseToValues::describe() {
  return BlockInfo("Robot/PoseToValues",
                   "Splits a rigid transform into its translation x y z and its rotation as roll pitch yaw (the URDF "
                   "convention, R = Rz(yaw) * Ry(pitch) * Rx(roll)), the inverse of Robot/PoseFromValues. At pitch "
                   "= +-pi/2 roll and yaw are not unique; roll is then 0.")
      .in(kPose, inet::type::Pose, "The transform")
      .out(kValues, inet::type::Numbers,
           "x y z in m, roll pitch yaw in rad (roll, yaw in [-pi, pi], pitch in [-pi/2, pi/2])")
      .out(kX, inet::type::Double, "Translation along x, m")
      .out(kY, inet::type::Double, "Translation along y, m")
      .out(kZ, inet::type::Double, "Translation along z, m");
}

void PoseToValues::process(ProcessContext& ctx) {
  const Pose& p = requirePose(ctx, kPose, "pose");
  Eigen::Vector3d t = p.translation(), rpy = rollPitchYaw(p.linear());
  ctx.out(kValues, Numbers{t.x(), t.y(), t.z(), rpy.x(), rpy.y(), rpy.z()});
  ctx.out(kX, t.x());
  ctx.out(kY, t.y());
  ctx.out(kZ, t.z());
}

// ---- PoseFromMatrix -------------------------------------------------------------------------

BlockInfo PoseFromMatrix::describe() {
  return BlockInfo("Robot/PoseFromMatrix",
                   "Makes a pose from a matrix that OpenCV gives: a 3x3 rotation (the R1 or R2 of "
                   "Calibration/StereoRectify, a cv::Rodrigues result), a 3x4 [R | t] or a 4x4 homogeneous "
                   "transform. The rotation must be orthonormal with determinant +1 (within 1e-6), a 4x4's last "
                   "row 0 0 0 1. With 'invert' the inverse comes out, e.g. the rectified camera frame in the "
                   "camera's frame from R1.")
      .in(kMatrix, inet::type::Matrix, "The matrix, CV_64F or CV_32F, one channel")
      .out(kPose, inet::type::Pose, "The transform (translation 0 for a 3x3)")
      .param(ParamSpec::boolean("invert", false).withDoc("true: output the inverse transform"));
}

void PoseFromMatrix::process(ProcessContext& ctx) {
  const cv::Mat& in = ctx.in<cv::Mat>(kMatrix);
  auto shape = std::to_string(in.rows) + "x" + std::to_string(in.cols);
  if (in.channels() != 1 || (in.depth() != CV_64F && in.depth() != CV_32F))
    throw Error("input 'matrix' must be a one-channel CV_64F or CV_32F matrix");
  if (!((in.rows == 3 && (in.cols == 3 || in.cols == 4)) || (in.rows == 4 && in.cols == 4)))
    throw Error("input 'matrix' is " + shape + "; give a 3x3 rotation, a 3x4 [R | t] or a 4x4 transform");
  cv::Mat m;
  in.convertTo(m, CV_64F);
  if (!cv::checkRange(m)) throw Error("input 'matrix' has non-finite entries");
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = m.at<double>(r, c);
    if (m.cols == 4) p.translation()(r) = m.at<double>(r, 3);
  }
  if (m.rows == 4 && (std::abs(m.at<double>(3, 0)) > 1e-9 || std::abs(m.at<double>(3, 1)) > 1e-9 ||
                      std::abs(m.at<double>(3, 2)) > 1e-9 || std::abs(m.at<double>(3, 3) - 1) > 1e-9))
    throw Error("input 'matrix': the last row of a 4x4 transform must be 0 0 0 1");
  const Eigen::Matrix3d& R = p.linear();
  double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-6 || R.determinant() < 0)
    throw Error("input 'matrix': its 3x3 part is not a rotation (R^T R differs from I by " + fmt(orth) +
                ", det " + fmt(R.determinant()) + ")");
  ctx.out(kPose, Pose(param<bool>("invert") ? p.inverse() : p));
}

// ---- SimulatedArm ---------------------------------------------------------------------------

BlockInfo SimulatedArm::describe() {
  return BlockInfo("Robot/SimulatedArm",
                   "A simulated robot arm, standing in for the hardware block that drives a real one. Every pass "
                   "(frame) it moves its joints from where they are toward the target joint values, all joints "
                   "together on a straight line in joint space, the joint with the farthest to go at 'speed' per "
                   "pass, and outputs where the joints are now. The first pass outputs the start configuration; "
                   "a target at distance d is reached in pass ceil(d / speed). The target may change between "
                   "passes; the arm then heads for the new one from where it is. Reset brings it back to 'start'.")
      .in(kTarget, inet::type::Numbers,
          "Optional: the target joint values (rad or m, one per joint); when unlinked, the 'target' parameter", true)
      .out(kJoints, inet::type::Numbers, "The current joint values (rad or m)")
      .out(kArrived, inet::type::Bool, "true once every joint is at its target")
      .out(kDistance, inet::type::Double, "The largest remaining |target - current| over the joints (rad or m)")
      .flag(Stream)
      .param(ParamSpec::text("target", "0, 0, 0, 0, 0, 0")
                 .withDoc("Target joint values separated by commas or spaces, e.g. \"0.3, -1.2, 0.5, 0, 0, 0\" (rad "
                          "or m), used when the 'target' input is unlinked"))
      .param(ParamSpec::text("start", "")
                 .withDoc("Start joint values in the same form; empty: all 0, as many as the target has"))
      .param(ParamSpec::real("speed", 0.05, 0.0001, 10, 0.01)
                 .withDoc("Maximum joint motion per pass, rad (or m) per pass, in [0.0001, 10]"))
      .param(ParamSpec::boolean("stopWhenArrived", false)
                 .withDoc("true: end the stream in the pass that reaches the target (a run then stops there)"));
}

void SimulatedArm::process(ProcessContext& ctx) {
  Numbers target;
  if (ctx.has(kTarget)) {
    target = ctx.in<Numbers>(kTarget);
    if (target.empty()) throw Error("input 'target' has no values");
    for (std::size_t k = 0; k < target.size(); ++k)
      if (!std::isfinite(target[k])) throw Error("input 'target': value " + std::to_string(k) + " is not finite");
  } else {
    target = parseNumberList(param<std::string>("target"), "parameter 'target'");
    if (target.empty()) throw Error("parameter 'target' has no values; give one per joint, e.g. \"0.3, -1.2\"");
  }
  bool first = current_.empty();
  if (first) {
    current_ = parseNumberList(param<std::string>("start"), "parameter 'start'");
    if (current_.empty()) current_.assign(target.size(), 0.0);
  }
  if (current_.size() != target.size()) {
    std::size_t n = current_.size();
    if (first) current_.clear();
    throw Error("the target has " + std::to_string(target.size()) + " joint values but the arm has " +
                std::to_string(n) + " (from 'start' or the earlier passes)");
  }
  double speed = param<double>("speed");
  auto distance = [&] {
    double d = 0;
    for (std::size_t k = 0; k < target.size(); ++k) d = std::max(d, std::abs(target[k] - current_[k]));
    return d;
  };
  if (!first) {
    double d = distance();
    // Within rounding of the last step (1.2 rad at 0.1 rad per pass arrives in pass 12, not 13).
    if (d <= speed * (1 + 1e-9)) {
      current_ = target;
    } else {
      double f = speed / d;
      for (std::size_t k = 0; k < target.size(); ++k) current_[k] += f * (target[k] - current_[k]);
    }
  }
  double d = distance();
  bool arrived = d == 0.0;
  ctx.out(kJoints, current_);
  ctx.out(kArrived, arrived);
  ctx.out(kDistance, d);
  if (arrived && param<bool>("stopWhenArrived")) ctx.endOfStream();
}

}  // namespace inet::robot
