#include "SimulatedDevice.h"

#include <algorithm>
#include <cmath>

#include "logicnet/Clock.h"

namespace inet::robot {

SimulatedDevice::SimulatedDevice(std::string deviceName, std::vector<DeviceJoint> joints, std::vector<double> start,
                                 Clock clock)
    : name_(std::move(deviceName)), joints_(std::move(joints)), clock_(std::move(clock)), from_(std::move(start)) {
  from_.resize(joints_.size(), 0.0);
  t0_ = now();
}

std::int64_t SimulatedDevice::now() const { return clock_ ? clock_() : steadyClockNs(); }

void SimulatedDevice::configure(double speed, std::vector<Obstacle> obstacles) {
  std::lock_guard lock(mutex_);
  speed_ = speed > 0 ? speed : 1;
  obstacles_ = std::move(obstacles);
}

double SimulatedDevice::durationLocked(const std::vector<double>& from, const std::vector<double>& to) const {
  double t = 0;
  for (std::size_t k = 0; k < joints_.size() && k < to.size(); ++k) {
    double v = joints_[k].velocity > 0 ? joints_[k].velocity
                                       : (joints_[k].type == RobotJoint::Type::Prismatic ? 0.25 : 1.0);
    t = std::max(t, std::abs(to[k] - from[k]) / (v * speed_));
  }
  return t;
}

double SimulatedDevice::duration(const std::vector<double>& target) const {
  std::lock_guard lock(mutex_);
  std::vector<double> q;
  DeviceState::Motion m;
  std::string f;
  evaluate(now(), q, m, f);
  return durationLocked(q, target);
}

void SimulatedDevice::evaluate(std::int64_t t, std::vector<double>& q, DeviceState::Motion& m, std::string& fault) const {
  q = from_;
  if (target_.empty()) {
    m = DeviceState::Motion::Idle;
    return;
  }
  double f = length_ > 0 ? static_cast<double>(t - t0_) / static_cast<double>(length_) : 1.0;
  f = std::clamp(f, 0.0, 1.0);
  if (f >= blockedAt_) {
    f = blockedAt_;
    m = DeviceState::Motion::Fault;
    fault = blockedWhy_;
  } else {
    m = f >= 1.0 ? DeviceState::Motion::Reached : DeviceState::Motion::Moving;
  }
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = f >= 1.0 ? target_[k] : from_[k] + f * (target_[k] - from_[k]);
}

DeviceState SimulatedDevice::read() {
  std::lock_guard lock(mutex_);
  DeviceState s;
  evaluate(now(), s.positions, s.motion, s.fault);
  s.target = target_;
  s.stamp = Stamp{wallClockNs(), reads_++};
  return s;
}

void SimulatedDevice::moveTo(const std::vector<double>& target) {
  device::checkTarget(*this, target);
  std::lock_guard lock(mutex_);
  std::int64_t t = now();
  std::vector<double> q;
  DeviceState::Motion m;
  std::string fault;
  evaluate(t, q, m, fault);
  if (m == DeviceState::Motion::Fault) throw Error(name() + " has a fault: " + fault + "; reset the net to clear it");
  from_ = q;
  target_ = target;
  t0_ = t;
  length_ = static_cast<std::int64_t>(std::llround(durationLocked(from_, target_) * 1e9));
  ++moves_;
  // The first obstacle on the way (a joint reaching its obstacle's value) stops the move there.
  blockedAt_ = 2;
  blockedWhy_.clear();
  for (const Obstacle& o : obstacles_) {
    if (o.joint >= q.size()) continue;
    double a = from_[o.joint], b = target_[o.joint];
    if (a == b || (o.at - a) * (b - a) <= 0 || std::abs(o.at - a) > std::abs(b - a)) continue;  // not on the way
    double f = (o.at - a) / (b - a);
    if (f < blockedAt_) {
      blockedAt_ = f;
      blockedWhy_ = "joint '" + joints_[o.joint].name + "' is blocked at " + device::number(o.at) + " " +
                    joints_[o.joint].unit() + " (simulated obstacle)";
    }
  }
}

void SimulatedDevice::stop() {
  std::lock_guard lock(mutex_);
  std::vector<double> q;
  DeviceState::Motion m;
  std::string fault;
  evaluate(now(), q, m, fault);
  if (m == DeviceState::Motion::Fault) return;  // a fault stays until the device is reset
  from_ = q;
  target_.clear();
}

std::uint64_t SimulatedDevice::moves() const {
  std::lock_guard lock(mutex_);
  return moves_;
}

}  // namespace inet::robot
