#pragma once
// The device interface of robot hardware: an arm, a pan-tilt head, a gripper, anything that has
// joints which report where they are and move to a target. Blocks such as Robot/MoveToJoints
// and Robot/JointState drive a device through this interface only; a driver implements it.
// The simulated driver of the robot plug-in (Robot/SimulatedDevice) is one; a driver for a real
// arm is a plug-in with a class deriving from RobotDevice and a source block that outputs it as
// a value of type::RobotDevice (see docs/hardware.md).
//
// Header-only, the standard library and logicnet/RobotModel.h only.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "logicnet/Error.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Value.h"

namespace inet {

namespace type {
/// std::shared_ptr<inet::RobotDevice> (registered by the robot plug-in). A value of it is a
/// handle: every copy drives the same device.
inline constexpr const char* RobotDevice = "robotdevice";
}  // namespace type

/// One joint a device drives, with the limits the device enforces (from the URDF, or narrower).
struct DeviceJoint {
  std::string name;  ///< the joint's name in the robot model
  RobotJoint::Type type = RobotJoint::Type::Revolute;
  double lower = 0, upper = 0;  ///< rad or m; used when limited()
  double velocity = 0;          ///< the fastest it moves, rad/s or m/s
  bool limited() const { return type == RobotJoint::Type::Revolute || type == RobotJoint::Type::Prismatic; }
  const char* unit() const { return type == RobotJoint::Type::Prismatic ? "m" : "rad"; }
};

/// What a device reports about itself.
struct DeviceState {
  enum class Motion { Idle, Moving, Reached, Fault };
  std::vector<double> positions;  ///< one per DeviceJoint, in the device's order
  std::vector<double> target;     ///< the target of the last move, empty before the first
  Motion motion = Motion::Idle;   ///< Idle: never moved (or stopped); Reached: at the target
  std::string fault;              ///< Motion::Fault: what the device says is wrong
  Stamp stamp;                    ///< when the positions were read (ns since the epoch)
};

inline const char* motionName(DeviceState::Motion m) {
  switch (m) {
    case DeviceState::Motion::Idle: return "idle";
    case DeviceState::Motion::Moving: return "moving";
    case DeviceState::Motion::Reached: return "reached";
    case DeviceState::Motion::Fault: return "fault";
  }
  return "?";
}

/// A robot device. Every member may be called from any thread, concurrently: blocks of one
/// net run in parallel, and a Robot/JointState may read while a Robot/MoveToJoints moves.
class RobotDevice {
 public:
  virtual ~RobotDevice() = default;
  /// How messages name it: "simulated device 'arm'".
  virtual std::string name() const = 0;
  /// The joints it drives, in the order of every position and target vector.
  virtual const std::vector<DeviceJoint>& joints() const = 0;
  /// Where the joints are now, whether the device is moving, and a fault if it has one.
  virtual DeviceState read() = 0;
  /// Starts a move to `target` (one value per joint, within the limits: call checkTarget()
  /// first) and returns at once; read() tells when it is reached. A move replaces the one in
  /// progress. A device with a fault throws an inet::Error saying why.
  virtual void moveTo(const std::vector<double>& target) = 0;
  /// Stops where the joints are now and forgets the target (read().target is then empty, so
  /// the next move to the same target is sent again). A cancelled run stops the device.
  virtual void stop() = 0;
  /// How many moves moveTo() has started since the device was opened (shown in its summary;
  /// tests use it to check that a re-run repeats no move).
  virtual std::uint64_t moves() const = 0;

  /// The index of joint `jointName` in joints(), or -1.
  int jointIndex(const std::string& jointName) const {
    const auto& js = joints();
    for (std::size_t k = 0; k < js.size(); ++k)
      if (js[k].name == jointName) return static_cast<int>(k);
    return -1;
  }
};

using RobotDeviceHandle = std::shared_ptr<RobotDevice>;

namespace device {

inline std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

/// "shoulder_pan, elbow": the joints' names for messages ("none" for none).
inline std::string jointNames(const std::vector<DeviceJoint>& js) {
  std::string s;
  for (const auto& j : js) s += (s.empty() ? "" : ", ") + j.name;
  return s.empty() ? "none" : s;
}

/// Throws an inet::Error naming the device and the first joint whose target is not finite or
/// outside its limits, or when the number of values is not one per joint.
inline void checkTarget(const RobotDevice& d, const std::vector<double>& target) {
  const auto& js = d.joints();
  if (target.size() != js.size()) {
    const std::string names = jointNames(js);
    throw Error("the target has " + std::to_string(target.size()) + " values but " + d.name() + " drives " +
                std::to_string(js.size()) + " joints (" + names + ")");
  }
  for (std::size_t k = 0; k < js.size(); ++k) {
    const DeviceJoint& j = js[k];
    if (!std::isfinite(target[k])) throw Error("the target of joint '" + j.name + "' is not finite");
    if (!j.limited()) continue;
    const double tol = 1e-9 * std::max(1.0, j.upper - j.lower);
    if (target[k] < j.lower - tol || target[k] > j.upper + tol)
      throw Error("joint '" + j.name + "' of " + d.name() + ": target " + number(target[k]) + " " + j.unit() +
                  " is outside its limits [" + number(j.lower) + ", " + number(j.upper) + "]");
  }
}

/// The largest |target - position| over the joints, and the joint where it is.
inline double farthest(const std::vector<double>& target, const std::vector<double>& positions, std::size_t* joint = nullptr) {
  double d = 0;
  for (std::size_t k = 0; k < target.size() && k < positions.size(); ++k)
    if (std::abs(target[k] - positions[k]) > d) {
      d = std::abs(target[k] - positions[k]);
      if (joint) *joint = k;
    }
  return d;
}

/// Starts a move unless the device's last move already had this target (within `tolerance`):
/// a re-run of a net never sends a move twice. True when a move was sent.
inline bool moveOnce(RobotDevice& d, const std::vector<double>& target, double tolerance) {
  checkTarget(d, target);
  DeviceState s = d.read();
  if (s.motion == DeviceState::Motion::Fault) throw Error(d.name() + " has a fault: " + s.fault);
  if (s.target.size() == target.size() && farthest(target, s.target) <= tolerance) return false;
  d.moveTo(target);
  return true;
}

}  // namespace device
}  // namespace inet
