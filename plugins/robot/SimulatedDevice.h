#pragma once
// The simulated driver of the robot plug-in: a device that moves its joints in real time at
// their URDF velocity limits (times a speed factor), all joints together on a straight line in
// joint space, arriving at the same moment. It can be told that a joint meets an obstacle at a
// value: the move stops there with a fault, as a real arm stops on a collision.

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "logicnet/RobotDevice.h"

namespace inet::robot {

class SimulatedDevice : public RobotDevice {
 public:
  /// Nanoseconds of a monotonic clock; tests pass their own.
  using Clock = std::function<std::int64_t()>;
  struct Obstacle {
    std::size_t joint = 0;  ///< index into joints()
    double at = 0;          ///< the joint value where it is blocked
  };

  /// `start`: one position per joint (within its limits).
  SimulatedDevice(std::string deviceName, std::vector<DeviceJoint> joints, std::vector<double> start, Clock clock = {});

  /// The speed factor on every joint's velocity (a joint with none moves at 1 rad/s or
  /// 0.25 m/s) and the obstacles; applies from the next move.
  void configure(double speed, std::vector<Obstacle> obstacles);
  /// The time a move from where the joints are now to `target` takes, in seconds.
  double duration(const std::vector<double>& target) const;

  std::string name() const override { return "simulated device '" + name_ + "'"; }
  const std::vector<DeviceJoint>& joints() const override { return joints_; }
  DeviceState read() override;
  void moveTo(const std::vector<double>& target) override;
  void stop() override;
  std::uint64_t moves() const override;

 private:
  std::int64_t now() const;
  /// Positions, motion and fault at time t; the caller holds the mutex.
  void evaluate(std::int64_t t, std::vector<double>& q, DeviceState::Motion& m, std::string& fault) const;
  double durationLocked(const std::vector<double>& from, const std::vector<double>& to) const;

  const std::string name_;
  const std::vector<DeviceJoint> joints_;
  const Clock clock_;
  mutable std::mutex mutex_;
  double speed_ = 1;
  std::vector<Obstacle> obstacles_;
  std::vector<double> from_;    ///< where the current move started (or where the joints rest)
  std::vector<double> target_;  ///< empty: resting at from_
  std::int64_t t0_ = 0;         ///< when the current move started
  std::int64_t length_ = 0;     ///< its duration, ns
  double blockedAt_ = 2;        ///< fraction of the move where an obstacle stops it (> 1: none)
  std::string blockedWhy_;
  std::uint64_t moves_ = 0, reads_ = 0;
};

}  // namespace inet::robot
