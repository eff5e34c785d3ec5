#pragma once
// Blocks that drive robot devices (logicnet/RobotDevice.h): the simulated driver, moves in joint
// space and to a pose (inverse kinematics), a pan-tilt head, and the joint state as a stream.

#include <memory>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/RobotDevice.h"

namespace inet::robot {

class SimulatedDevice;
class ChainKinematics;

class SimulatedDeviceBlock : public Block {
  static constexpr In kRobot{0, "robot"};
  static constexpr Out kDevice{0, "device"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 private:
  std::shared_ptr<SimulatedDevice> device_;
  std::string key_;  ///< what the device was made from: a change makes a new one
};

class MoveToJoints : public Block {
  static constexpr In kDevice{0, "device"}, kTarget{1, "target"}, kRobot{2, "robot"}, kAfter{3, "after"};
  static constexpr Out kJoints{0, "joints"}, kRobotOut{1, "robot"}, kReached{2, "reached"}, kMoved{3, "moved"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Shared by the blocks that move to a pose: the chain's kinematics, kept while the robot
/// model, the link and the device stay the same.
class KinematicsCache {
 public:
  KinematicsCache();
  ~KinematicsCache();
  /// Throws an Error that starts with "parameter 'link': " when the chain cannot be built.
  const ChainKinematics& get(const RobotModel& model, const std::string& tip, const RobotDevice& device);

 private:
  /// What the chain was built from; compared member by member on every call (cheap, no text).
  struct Key {
    std::string name, file, tip;
    std::vector<double> values;
    Eigen::Matrix4d base = Eigen::Matrix4d::Identity();
    std::vector<std::string> joints;
    std::vector<double> limits;
    bool operator==(const Key&) const = default;
  };
  std::unique_ptr<ChainKinematics> kin_;
  Key key_;
};

class MoveToPose : public Block {
  static constexpr In kDevice{0, "device"}, kRobot{1, "robot"}, kPose{2, "pose"}, kAfter{3, "after"};
  static constexpr Out kJoints{0, "joints"}, kPoseOut{1, "pose"}, kRobotOut{2, "robot"}, kReached{3, "reached"},
      kMoved{4, "moved"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  KinematicsCache kin_;
};

class PanTilt : public Block {
  static constexpr In kDevice{0, "device"}, kRobot{1, "robot"}, kPoint{2, "point"}, kPose{3, "pose"},
      kAfter{4, "after"};
  static constexpr Out kJoints{0, "joints"}, kRobotOut{1, "robot"}, kReached{2, "reached"}, kMoved{3, "moved"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  KinematicsCache kin_;
};

class JointState : public Block {
  static constexpr In kDevice{0, "device"}, kRobot{1, "robot"};
  static constexpr Out kJoints{0, "joints"}, kRobotOut{1, "robot"}, kMoving{2, "moving"}, kStatus{3, "status"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// The robot model posed with the device's joints at `q`; its other joints keep their values.
RobotModel poseWithDevice(RobotModel model, const RobotDevice& device, const std::vector<double>& q);

}  // namespace inet::robot
