#pragma once
// Kinematics of one chain of a robot model, from its root link to a tip link, for the joints a
// device drives: forward kinematics, inverse kinematics (orocos KDL's Levenberg-Marquardt
// solver with restarts, inside the device's joint limits) and aiming an axis of the tip at a
// point (a pan-tilt head looking at something). KDL stays inside Kinematics.cpp.

#include <memory>
#include <string>
#include <vector>

#include "logicnet/Pose.h"
#include "logicnet/RobotDevice.h"
#include "logicnet/RobotModel.h"

namespace inet::robot {

class ChainKinematics {
 public:
  /// The chain from `model`'s root link to link `tip`. Its movable joints that `joints` names
  /// are solved for; the others (driven by another device, or mimic joints) keep the values the
  /// model was posed with. Throws an Error naming the link when the model has no such link, or
  /// when none of the chain's joints is among `joints`.
  ChainKinematics(const RobotModel& model, const std::string& tip, const std::vector<DeviceJoint>& joints);
  ~ChainKinematics();
  ChainKinematics(const ChainKinematics&) = delete;
  ChainKinematics& operator=(const ChainKinematics&) = delete;

  /// The world pose of the tip with the device's joints at `q` (one value per device joint).
  Pose forward(const std::vector<double>& q) const;

  struct Solution {
    bool ok = false;
    std::vector<double> q;   ///< one value per device joint (joints off the chain keep the seed's)
    double position = 0;     ///< |position error| of the best solution found, m
    double angle = 0;        ///< its rotation error, rad
    std::string why;         ///< when !ok: why no solution was accepted
    int attempts = 0;        ///< solver starts used
  };
  /// Joint values that put the tip at `target` (world frame) within `positionTolerance` (m)
  /// and `angleTolerance` (rad), inside the limits. Starts at `seed` (the device's positions:
  /// the nearest solution is preferred), then from up to `restarts` deterministic random seeds.
  Solution inverse(const Pose& target, const std::vector<double>& seed, double positionTolerance,
                   double angleTolerance, int restarts = 40) const;
  /// Joint values that point the tip's unit axis `axis` (in the tip frame) at `point` (world);
  /// for a pan-tilt head, whose two joints are solved for.
  Solution aim(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, const std::vector<double>& seed,
               double angleTolerance) const;

  /// Indices into the device joints of the chain's solved joints, root first.
  const std::vector<int>& solved() const;
  const std::string& tip() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace inet::robot
