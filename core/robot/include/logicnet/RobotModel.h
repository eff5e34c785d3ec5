#pragma once
// The payload of the "robot" data type: a robot's links with their visual geometry, the
// joints between them, the current joint values and the world pose of every link.
// Header-only, Eigen and the standard library only: the 3D viewer draws it as it is.

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Pose.h"

namespace inet {

namespace type {
inline constexpr const char* Robot = "robot";  ///< inet::RobotModel (registered by the robot plug-in)
}  // namespace type

/// A triangle mesh in the frame of its visual, in metres (scale already applied).
struct RobotMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise seen from outside
  std::vector<Eigen::Vector3f> normals;    ///< one per vertex, or empty
};

/// One visual element of a link: a primitive or a mesh, with its colour and its pose in the link.
struct RobotVisual {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  Shape shape = Shape::Box;
  /// Box: edge lengths x y z. Cylinder: radius, radius, length (along z). Sphere: radius in all three.
  /// Mesh: the mesh's scale factors. In metres.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::shared_ptr<const RobotMesh> mesh;  ///< Shape::Mesh only; shared by all copies of the model
  std::string meshFile;                   ///< Shape::Mesh only: the resolved file it was read from
  Eigen::Vector4d color{0.7, 0.7, 0.7, 1.0};  ///< red green blue alpha, each in [0, 1]
  std::string texture;  ///< the material's image file, resolved (empty: none); Robot/SimulatedCamera shows it
  Pose origin = Pose::Identity();              ///< visual frame in the link frame
};

struct RobotLink {
  std::string name;
  std::vector<RobotVisual> visuals;
  int parentJoint = -1;  ///< index into RobotModel::joints, -1 for the root
};

struct RobotJoint {
  enum class Type { Fixed, Revolute, Continuous, Prismatic };
  std::string name;
  Type type = Type::Fixed;
  int parent = -1;  ///< index into RobotModel::links
  int child = -1;   ///< index into RobotModel::links
  Pose origin = Pose::Identity();                 ///< child frame at zero in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit axis in the joint frame
  double lower = 0, upper = 0;  ///< limits in rad (revolute) or m (prismatic); unused for fixed/continuous
  double velocity = 0, effort = 0;  ///< from <limit>, 0 when not given
  int mimic = -1;              ///< index of the joint this one follows, -1 when independent
  double multiplier = 1, offset = 0;  ///< mimic: q = multiplier * q(mimic) + offset

  bool movable() const { return type != Type::Fixed && mimic < 0; }
  bool limited() const { return type == Type::Revolute || type == Type::Prismatic; }
  /// The motion of the joint at value q, in the joint frame.
  Pose motion(double q) const {
    Pose m = Pose::Identity();
    if (type == Type::Revolute || type == Type::Continuous)
      m.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
    else if (type == Type::Prismatic)
      m.translation() = q * axis;
    return m;
  }
};

/// A robot: a tree of links connected by joints, as read from a URDF file.
struct RobotModel {
  std::string name;
  std::string file;  ///< the description it was read from
  std::vector<RobotLink> links;
  /// Ordered so that a joint's parent link is the root or the child of an earlier joint.
  std::vector<RobotJoint> joints;
  int root = 0;  ///< index of the root link
  /// Indices (into joints) of the independently movable joints, in the order of the URDF file:
  /// the order of joint-value vectors.
  std::vector<int> movable;
  std::vector<double> values;    ///< the value of every joint (0 for fixed), as last posed
  std::vector<Pose> linkPoses;   ///< the world pose of every link, as last posed
  Pose base = Pose::Identity();  ///< world pose of the root link

  int linkIndex(std::string_view n) const {
    for (std::size_t i = 0; i < links.size(); ++i)
      if (links[i].name == n) return static_cast<int>(i);
    return -1;
  }
  int jointIndex(std::string_view n) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == n) return static_cast<int>(i);
    return -1;
  }
  /// The names of the movable joints, in the order of joint-value vectors.
  std::vector<std::string> movableNames() const {
    std::vector<std::string> out;
    for (int j : movable) out.push_back(joints[static_cast<std::size_t>(j)].name);
    return out;
  }

  /// Forward kinematics: sets the movable joints to `q` (in the order of `movable`; the caller
  /// checks the size and the limits), derives the mimic joints and fills linkPoses.
  void pose(const std::vector<double>& q) {
    values.assign(joints.size(), 0.0);
    for (std::size_t k = 0; k < movable.size() && k < q.size(); ++k) values[static_cast<std::size_t>(movable[k])] = q[k];
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const RobotJoint& J = joints[j];
      if (J.mimic >= 0) values[j] = J.multiplier * values[static_cast<std::size_t>(J.mimic)] + J.offset;
    }
    linkPoses.assign(links.size(), Pose::Identity());
    if (root < 0 || static_cast<std::size_t>(root) >= links.size()) return;  // an empty model
    linkPoses[static_cast<std::size_t>(root)] = base;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const RobotJoint& J = joints[j];
      linkPoses[static_cast<std::size_t>(J.child)] =
          linkPoses[static_cast<std::size_t>(J.parent)] * J.origin * J.motion(values[j]);
    }
  }
};

}  // namespace inet
