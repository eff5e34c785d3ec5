#pragma once
// Blocks of the robot plug-in: robot models from URDF, forward kinematics, poses, a simulated arm.

#include <string>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/Payloads.h"
#include "logicnet/RobotModel.h"

namespace inet::robot {

class LoadRobot : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ForwardKinematics : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class ComposePose : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class PoseFromValues : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class PoseToValues : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

class SimulatedArm : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override { current_.clear(); }

 private:
  Numbers current_;
};

/// "0.3, -1.2 0.5" -> {0.3, -1.2, 0.5}; throws naming `what` on a word that is not a number.
Numbers parseNumberList(const std::string& text, const std::string& what);

/// The roll, pitch and yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation.
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);
/// The rotation Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d fromRollPitchYaw(double roll, double pitch, double yaw);

}  // namespace inet::robot
