#include "Kinematics.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/QR>

#include "logicnet/Error.h"

namespace inet::robot {

namespace {

KDL::Frame toKdl(const Pose& p) {
  const Eigen::Matrix3d& R = p.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(p.translation().x(), p.translation().y(), p.translation().z()));
}

Pose fromKdl(const KDL::Frame& f) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = f.M(r, c);
  p.translation() = Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  return p;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

struct ChainKinematics::Impl {
  KDL::Chain chain;
  Pose base = Pose::Identity();
  std::vector<int> solved;              ///< device joint index of each chain joint, root first
  std::vector<DeviceJoint> joints;      ///< the device's joints
  std::string tip;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;

  KDL::JntArray chainValues(const std::vector<double>& q) const {
    KDL::JntArray a(static_cast<unsigned>(solved.size()));
    for (std::size_t i = 0; i < solved.size(); ++i) a(static_cast<unsigned>(i)) = q[static_cast<std::size_t>(solved[i])];
    return a;
  }
  Pose forward(const std::vector<double>& q) const {
    KDL::Frame f;
    fk->JntToCart(chainValues(q), f);
    return base * fromKdl(f);
  }
  /// Brings each angle of `q` within 2 pi of where it may be: into the limits when a turn by
  /// 2 pi k gets it there (the one nearest the seed), continuous joints nearest the seed.
  void normalise(std::vector<double>& q, const std::vector<double>& seed) const {
    for (int k : solved) {
      const DeviceJoint& j = joints[static_cast<std::size_t>(k)];
      double& v = q[static_cast<std::size_t>(k)];
      if (j.type == RobotJoint::Type::Prismatic || !std::isfinite(v)) continue;
      double s = seed[static_cast<std::size_t>(k)];
      double best = v, bestCost = INFINITY;
      for (int turn = -3; turn <= 3; ++turn) {
        double c = v + 2 * M_PI * turn;
        bool inside = !j.limited() || (c >= j.lower - 1e-9 && c <= j.upper + 1e-9);
        double cost = std::abs(c - s) + (inside ? 0 : 1e6);
        if (cost < bestCost) bestCost = cost, best = c;
      }
      v = best;
    }
  }
  /// The first solved joint outside its limits, or -1.
  int outside(const std::vector<double>& q) const {
    for (int k : solved) {
      const DeviceJoint& j = joints[static_cast<std::size_t>(k)];
      double v = q[static_cast<std::size_t>(k)];
      if (j.limited() && (v < j.lower - 1e-9 || v > j.upper + 1e-9)) return k;
    }
    return -1;
  }
  std::string limitText(const std::vector<double>& q, int k) const {
    const DeviceJoint& j = joints[static_cast<std::size_t>(k)];
    return "joint '" + j.name + "' at " + device::number(q[static_cast<std::size_t>(k)]) + " " + j.unit() +
           ", outside its limits [" + device::number(j.lower) + ", " + device::number(j.upper) + "]";
  }
  std::vector<double> randomSeed(std::mt19937& rng, const std::vector<double>& seed) const {
    std::vector<double> q = seed;
    for (int k : solved) {
      const DeviceJoint& j = joints[static_cast<std::size_t>(k)];
      double lo = j.limited() ? j.lower : -M_PI, hi = j.limited() ? j.upper : M_PI;
      q[static_cast<std::size_t>(k)] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
  }
};

ChainKinematics::ChainKinematics(const RobotModel& model, const std::string& tip, const std::vector<DeviceJoint>& joints)
    : d_(std::make_unique<Impl>()) {
  d_->joints = joints;
  d_->tip = tip;
  d_->base = model.base;
  int link = model.linkIndex(tip);
  if (link < 0) {
    std::string names;
    for (const auto& l : model.links) names += (names.empty() ? "" : ", ") + l.name;
    throw Error("robot '" + model.name + "' has no link '" + tip + "'; its links are " + names);
  }
  std::vector<int> path;  // joints from the root to the tip
  for (int l = link; model.links[static_cast<std::size_t>(l)].parentJoint >= 0;) {
    int j = model.links[static_cast<std::size_t>(l)].parentJoint;
    path.push_back(j);
    l = model.joints[static_cast<std::size_t>(j)].parent;
  }
  std::reverse(path.begin(), path.end());
  for (int ji : path) {
    const RobotJoint& J = model.joints[static_cast<std::size_t>(ji)];
    const std::string& child = model.links[static_cast<std::size_t>(J.child)].name;
    KDL::Frame origin = toKdl(J.origin);
    int k = -1;
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == J.name) k = static_cast<int>(i);
    if (J.movable() && k >= 0) {
      // As the URDF-to-KDL conversion of ROS does it: the axis in the parent frame through the
      // joint's origin, then the origin as the segment's tip frame.
      KDL::Vector axis = origin.M * KDL::Vector(J.axis.x(), J.axis.y(), J.axis.z());
      auto type = J.type == RobotJoint::Type::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
      d_->chain.addSegment(KDL::Segment(child, KDL::Joint(J.name, origin.p, axis, type), origin));
      d_->solved.push_back(k);
    } else {
      double v = static_cast<std::size_t>(ji) < model.values.size() ? model.values[static_cast<std::size_t>(ji)] : 0.0;
      d_->chain.addSegment(KDL::Segment(child, KDL::Joint(J.name + "_held", KDL::Joint::None), toKdl(J.origin * J.motion(v))));
    }
  }
  if (d_->solved.empty()) {
    std::string names;
    for (const auto& j : joints) names += (names.empty() ? "" : ", ") + j.name;
    throw Error("no joint between link '" + model.links[static_cast<std::size_t>(model.root)].name + "' and link '" +
                tip + "' is driven by the device (it drives " + (names.empty() ? "none" : names) + ")");
  }
  d_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(d_->chain);
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, 0.1, 0.1, 0.1;  // 1 rad of rotation weighs as 0.1 m of translation
  d_->ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(d_->chain, L, 1e-10, 500, 1e-15);
}

ChainKinematics::~ChainKinematics() = default;

Pose ChainKinematics::forward(const std::vector<double>& q) const { return d_->forward(q); }
const std::vector<int>& ChainKinematics::solved() const { return d_->solved; }
const std::string& ChainKinematics::tip() const { return d_->tip; }

ChainKinematics::Solution ChainKinematics::inverse(const Pose& target, const std::vector<double>& seed,
                                                   double positionTolerance, double angleTolerance, int restarts) const {
  Solution best;
  best.position = INFINITY;
  std::string limitWhy;
  const KDL::Frame goal = toKdl(d_->base.inverse() * target);
  std::mt19937 rng(20261222u);
  const auto n = static_cast<unsigned>(d_->solved.size());
  KDL::JntArray out(n);
  for (int attempt = 0; attempt <= restarts; ++attempt) {
    std::vector<double> start = attempt == 0 ? seed : d_->randomSeed(rng, seed);
    d_->ik->CartToJnt(d_->chainValues(start), goal, out);  // the residual below decides, not the code
    std::vector<double> q = seed;
    for (unsigned i = 0; i < n; ++i) q[static_cast<std::size_t>(d_->solved[i])] = out(i);
    d_->normalise(q, seed);
    Pose reached = d_->forward(q);
    double pos = (reached.translation() - target.translation()).norm();
    double ang = angleBetween(reached.linear(), target.linear());
    bool close = pos <= positionTolerance && ang <= angleTolerance;
    int off = d_->outside(q);
    if (close && off < 0) return Solution{true, q, pos, ang, {}, attempt + 1};
    if (close && limitWhy.empty()) limitWhy = d_->limitText(q, off);
    if (pos + 0.1 * ang < best.position + 0.1 * best.angle) {
      best.q = q;
      best.position = pos;
      best.angle = ang;
    }
  }
  best.attempts = restarts + 1;
  if (!limitWhy.empty())
    best.why = "the pose is reachable only with " + limitWhy;
  else
    best.why = "the pose is out of reach of link '" + d_->tip + "': the closest found is " +
               device::number(best.position * 1000) + " mm and " + device::number(best.angle * 180 / M_PI) + " deg away";
  return best;
}

ChainKinematics::Solution ChainKinematics::aim(const Eigen::Vector3d& point, const Eigen::Vector3d& axisIn,
                                               const std::vector<double>& seed, double angleTolerance) const {
  const Eigen::Vector3d axis = axisIn.normalized();
  const std::size_t n = d_->solved.size();
  // The residual: direction-to-the-point minus the axis, in the tip frame (zero when aligned).
  auto residual = [&](const std::vector<double>& q, double* angle) {
    Pose p = d_->forward(q);
    Eigen::Vector3d dir = p.linear().transpose() * (point - p.translation());
    double len = dir.norm();
    if (len < 1e-9) throw Error("the point to look at is at the origin of link '" + d_->tip + "'");
    dir /= len;
    if (angle) *angle = std::atan2(axis.cross(dir).norm(), axis.dot(dir));
    return Eigen::Vector3d(dir - axis);
  };
  Solution best;
  best.angle = INFINITY;
  std::string limitWhy;
  std::mt19937 rng(20261222u);
  for (int attempt = 0; attempt <= 12; ++attempt) {
    std::vector<double> q = attempt == 0 ? seed : d_->randomSeed(rng, seed);
    double ang = 0;
    for (int it = 0; it < 100; ++it) {
      Eigen::Vector3d e = residual(q, &ang);
      if (ang <= angleTolerance * 0.01) break;
      Eigen::MatrixXd J(3, static_cast<Eigen::Index>(n));
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> qh = q;
        const double h = 1e-7;
        qh[static_cast<std::size_t>(d_->solved[i])] += h;
        J.col(static_cast<Eigen::Index>(i)) = (residual(qh, nullptr) - e) / h;
      }
      Eigen::VectorXd step = J.completeOrthogonalDecomposition().solve(-e);
      double scale = std::min(1.0, 0.5 / std::max(1e-12, step.cwiseAbs().maxCoeff()));  // at most 0.5 rad a step
      for (std::size_t i = 0; i < n; ++i) q[static_cast<std::size_t>(d_->solved[i])] += scale * step(static_cast<Eigen::Index>(i));
    }
    residual(q, &ang);
    d_->normalise(q, seed);
    int off = d_->outside(q);
    if (ang <= angleTolerance && off < 0) return Solution{true, q, 0, ang, {}, attempt + 1};
    if (ang <= angleTolerance && limitWhy.empty()) limitWhy = d_->limitText(q, off);
    if (ang < best.angle) {
      best.q = q;
      best.angle = ang;
    }
  }
  best.why = !limitWhy.empty() ? "looking at the point needs " + limitWhy
                               : "link '" + d_->tip + "' cannot be pointed at the point: the closest is " +
                                     device::number(best.angle * 180 / M_PI) + " deg off";
  return best;
}

}  // namespace inet::robot
