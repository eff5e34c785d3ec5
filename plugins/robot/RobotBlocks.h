#pragma once
// Blocks of the robot plug-in: robot models from URDF, forward kinematics, poses, a simulated arm.

#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/Payloads.h"
#include "logicnet/RobotModel.h"
#include "logicnet/TextList.h"

namespace inet::robot {

class LoadRobot : public Block {
  static constexpr Out kRobot{0, "robot"}, kJoints{1, "joints"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ForwardKinematics : public Block {
  static constexpr In kRobotIn{0, "robot"}, kJointsIn{1, "joints"}, kBase{2, "base"};
  static constexpr Out kRobotOut{0, "robot"}, kPose{1, "pose"}, kJointsOut{2, "joints"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ComposePose : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kPose{0, "pose"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class PoseFromValues : public Block {
  static constexpr Out kPose{0, "pose"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class PoseToValues : public Block {
  static constexpr In kPose{0, "pose"};
  static constexpr Out kValues{0, "values"}, kX{1, "x"}, kY{2, "y"}, kZ{3, "z"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class PoseFromMatrix : public Block {
  static constexpr In kMatrix{0, "matrix"};
  static constexpr Out kPose{0, "pose"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SimulatedArm : public Block {
  static constexpr In kTarget{0, "target"};
  static constexpr Out kJoints{0, "joints"}, kArrived{1, "arrived"}, kDistance{2, "distance"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { current_.clear(); }

 private:
  Numbers current_;
};

/// Input `i` as a robot model; throws when it has no links.
const RobotModel& requireRobot(const ProcessContext& ctx, int i);

/// "0.3, -1.2 0.5" -> {0.3, -1.2, 0.5}; throws naming `what` on a word that is not a number.
Numbers parseNumberList(const std::string& text, const std::string& what);

/// The roll, pitch and yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation.
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);
/// The rotation Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d fromRollPitchYaw(double roll, double pitch, double yaw);

}  // namespace inet::robot
