// The robot plug-in: forward kinematics of nets/robots/imagenets-arm.urdf against the chain of
// transforms written out by hand from the URDF's numbers, the URDF checks, the pose blocks
// against Eigen, the simulated arm's passes, and nets/robot-scene.inet against its own camera
// cloud moved by the forward-kinematics pose.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include "BlockHarness.h"
#include "RobotTestUtil.h"
#include "TestUtil.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Pose.h"
#include "logicnet/RobotModel.h"

using namespace inet;
using namespace inet::test;

namespace {

const std::string kArm = armUrdf();

Pose T(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}
Pose R(const Eigen::Vector3d& axis, double q) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  return p;
}
Pose Rz(double q) { return R(Eigen::Vector3d::UnitZ(), q); }
Pose Ry(double q) { return R(Eigen::Vector3d::UnitY(), q); }
Pose Rx(double q) { return R(Eigen::Vector3d::UnitX(), q); }

/// The arm's chain from the URDF's <joint> numbers, by hand: q = the six arm joints, f = finger.
Pose handWrist3(const std::vector<double>& q) {
  return T(0, 0, 0.1) * Rz(q[0]) * T(0, 0, 0.15) * Ry(q[1]) * T(0, 0, 0.45) * Ry(q[2]) * T(0, 0, 0.4) * Ry(q[3]) *
         T(0, 0, 0.08) * Rz(q[4]) * T(0, 0, 0.06) * Ry(q[5]);
}
Pose handGripper(const std::vector<double>& q) { return handWrist3(q) * T(0, 0, 0.03); }
Pose handCamera(const std::vector<double>& q) { return handGripper(q) * T(-0.08, 0.06, 0.03); }
Pose handFingerLeft(const std::vector<double>& q, double f) { return handGripper(q) * T(-0.01, 0, 0.04) * T(-f, 0, 0); }
Pose handFingerRight(const std::vector<double>& q, double f) { return handGripper(q) * T(0.01, 0, 0.04) * T(f, 0, 0); }
/// The pan-tilt head's camera: mast, pan about z, tilt about y, then the optical frame.
Pose handHeadCamera(double pan, double tilt) {
  return T(-0.3, 0, 0) * T(0, 0, 0.85) * Rz(pan) * T(0, 0, 0.08) * Ry(tilt) * T(0.05, 0, 0) * Rz(-M_PI / 2) * Rx(-M_PI / 2);
}

double maxDiff(const Pose& a, const Pose& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

/// Runs ForwardKinematics on the arm; `joints` is its text parameter.
struct Fk {
  Harness h{"Robot/ForwardKinematics"};
  Fk(const std::string& joints, const std::string& link, const Numbers* in = nullptr) {
    h.input("robot", shippedArm());
    if (in) h.input("joints", *in);
    h.set("joints", joints).set("link", link);
  }
};

std::string loadError(const std::string& file, const std::string& packages = {}) {
  Harness h("Robot/LoadRobot");
  h.set("path", file);
  if (!packages.empty()) h.set("packages", packages);
  EXPECT_FALSE(h.run()) << file << " was accepted";
  return h.error();
}

const char* kBox = R"(<visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>)";

std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n"; }
std::string linkXml(const std::string& n, const std::string& visual = kBox) {
  return "  <link name=\"" + n + "\">" + visual + "</link>\n";
}
std::string jointXml(const std::string& n, const std::string& parent, const std::string& child,
                  const std::string& type = "fixed", const std::string& extra = "") {
  return "  <joint name=\"" + n + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/>" + extra + "</joint>\n";
}

}  // namespace

// ---- LoadRobot ------------------------------------------------------------------------------

TEST(LoadRobot, ReadsTheArm) {
  const RobotModel& m = shippedArm();
  EXPECT_EQ(m.name, "imagenets_arm");
  EXPECT_EQ(m.links.size(), 15u);
  EXPECT_EQ(m.joints.size(), 14u);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.root)].name, "base_link");
  std::vector<std::string> want{"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3",
                                "finger_left_joint", "head_pan", "head_tilt"};
  EXPECT_EQ(m.movableNames(), want);
  // Every joint comes after the joint that poses its parent link.
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    int pj = m.links[static_cast<std::size_t>(m.joints[j].parent)].parentJoint;
    EXPECT_LT(pj, static_cast<int>(j)) << m.joints[j].name;
  }
  const RobotJoint& elbow = m.joints[static_cast<std::size_t>(m.jointIndex("elbow"))];
  EXPECT_EQ(elbow.type, RobotJoint::Type::Revolute);
  EXPECT_DOUBLE_EQ(elbow.lower, -2.6);
  EXPECT_DOUBLE_EQ(elbow.upper, 2.6);
  EXPECT_TRUE(elbow.axis.isApprox(Eigen::Vector3d::UnitY()));
  const RobotJoint& right = m.joints[static_cast<std::size_t>(m.jointIndex("finger_right_joint"))];
  EXPECT_EQ(right.mimic, m.jointIndex("finger_left_joint"));
  EXPECT_EQ(right.type, RobotJoint::Type::Prismatic);
  // Shapes and colours as written in the file.
  const RobotLink& upper = m.links[static_cast<std::size_t>(m.linkIndex("upper_arm_link"))];
  ASSERT_EQ(upper.visuals.size(), 2u);
  EXPECT_EQ(upper.visuals[0].shape, RobotVisual::Shape::Cylinder);
  EXPECT_TRUE(upper.visuals[0].size.isApprox(Eigen::Vector3d(0.065, 0.065, 0.13)));
  EXPECT_TRUE(upper.visuals[0].origin.linear().isApprox(Rx(M_PI / 2).linear(), 1e-12));
  EXPECT_EQ(upper.visuals[1].shape, RobotVisual::Shape::Box);
  EXPECT_TRUE(upper.visuals[1].size.isApprox(Eigen::Vector3d(0.08, 0.08, 0.45)));
  EXPECT_TRUE(upper.visuals[1].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.225)));
  EXPECT_TRUE(upper.visuals[1].color.isApprox(Eigen::Vector4d(0.75, 0.75, 0.78, 1), 1e-6)) << upper.visuals[1].color.transpose();
  // The STL finger pad: a wedge of 6 corners and 8 flat triangles, 6 mm x 30 mm x 30 mm.
  const RobotLink& finger = m.links[static_cast<std::size_t>(m.linkIndex("finger_left"))];
  ASSERT_EQ(finger.visuals.size(), 2u);
  const RobotVisual& pad = finger.visuals[1];
  ASSERT_EQ(pad.shape, RobotVisual::Shape::Mesh);
  ASSERT_TRUE(pad.mesh);
  EXPECT_EQ(pad.mesh->triangles.size(), 8u);
  std::set<std::tuple<float, float, float>> corners;
  for (const auto& v : pad.mesh->vertices) corners.insert({v.x(), v.y(), v.z()});
  EXPECT_EQ(corners.size(), 6u);
  Eigen::Vector3f lo = pad.mesh->vertices[0], hi = lo;
  for (const auto& v : pad.mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3f(0.006f, 0.03f, 0.03f), 1e-5f)) << (hi - lo).transpose();
  for (const auto& t : pad.mesh->triangles)
    for (int k = 0; k < 3; ++k) EXPECT_LT(t[k], static_cast<int>(pad.mesh->vertices.size()));
}

TEST(LoadRobot, MeshEqualsTheStlFileTriangleByTriangle) {
  // The triangles of the ASCII STL file, read here by hand, against those Assimp gave the model.
  std::ifstream f(sourceDir() + "/nets/robots/meshes/finger_pad.stl");
  ASSERT_TRUE(f);
  std::vector<Eigen::Vector3f> corners;
  std::string word;
  while (f >> word)
    if (word == "vertex") {
      Eigen::Vector3f v;
      f >> v.x() >> v.y() >> v.z();
      corners.push_back(v);
    }
  ASSERT_EQ(corners.size() % 3, 0u);
  const RobotMesh& mesh = *shippedArm().links[static_cast<std::size_t>(shippedArm().linkIndex("finger_right"))].visuals[1].mesh;
  ASSERT_EQ(mesh.triangles.size(), corners.size() / 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_LT((mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])] - corners[3 * t + static_cast<std::size_t>(k)]).norm(), 1e-7f)
          << "triangle " << t << " corner " << k;
  ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {  // flat triangles: each corner has the face normal
    const auto& tri = mesh.triangles[t];
    Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(tri[0])], b = mesh.vertices[static_cast<std::size_t>(tri[1])],
                    c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    EXPECT_GT(n.dot(mesh.normals[static_cast<std::size_t>(tri[0])]), 0.999f) << "triangle " << t;
  }
}

/// A Collada file with one triangle (0 0 0, 1 0 0, 0 2 0) in a node translated by (0 0 5), in
/// units of `meter` metres, with the given up axis.
std::string colladaTriangle(const std::string& upAxis, double meter) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" + std::to_string(meter) + R"("/><up_axis>)" + upAxis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos"><float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 2 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n" name="n"><translate>0 0 5</translate><instance_geometry url="#tri"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

TEST(LoadRobot, ColladaMeshKeepsUnitsAndNodeTransformsAndIgnoresTheUpAxis) {
  // URDF frames are z-up whatever a mesh file's <up_axis> says (the convention of the ROS
  // tools: a file's up axis is not applied); its <unit> and node transforms are.
  for (std::string up : {"Z_UP", "Y_UP"}) {
    TempDir t;
    t.write("tri.dae", colladaTriangle(up, 0.01));
    Harness h("Robot/LoadRobot");
    h.set("path", t.write("c.urdf", robot(linkXml("a", R"(<visual><geometry><mesh filename="tri.dae" scale="2 2 2"/></geometry></visual>)"))));
    ASSERT_TRUE(h.run()) << h.error();
    const RobotVisual& v = h.out<RobotModel>("robot").links[0].visuals[0];
    ASSERT_TRUE(v.mesh);
    ASSERT_EQ(v.mesh->triangles.size(), 1u) << up;
    // (corner + node translation) * unit * URDF scale, in metres.
    std::vector<Eigen::Vector3f> want{{0, 0, 0.1f}, {0.02f, 0, 0.1f}, {0, 0.04f, 0.1f}};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3f got = v.mesh->vertices[static_cast<std::size_t>(v.mesh->triangles[0][k])];
      EXPECT_LT((got - want[static_cast<std::size_t>(k)]).norm(), 1e-6f) << up << " corner " << k << ": " << got.transpose();
    }
  }
}

TEST(LoadRobot, CountsMovableJointsAndPosesAtZero) {
  Harness h("Robot/LoadRobot");
  h.set("path", kArm);
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.number("joints"), 9);
  const RobotModel& m = h.out<RobotModel>("robot");
  std::vector<double> zero(6, 0.0);
  EXPECT_LT(maxDiff(m.linkPoses[static_cast<std::size_t>(m.linkIndex("gripper_camera"))], handCamera(zero)), 1e-12);
  EXPECT_TRUE(handCamera(zero).translation().isApprox(Eigen::Vector3d(-0.08, 0.06, 1.3)));
}

TEST(LoadRobot, RelativePathsAndPackageMeshes) {
  TempDir t;
  std::filesystem::create_directories(t.path / "pkgs" / "my_robot" / "meshes");
  std::filesystem::copy_file(sourceDir() + "/nets/robots/meshes/finger_pad.stl",
                             t.path / "pkgs" / "my_robot" / "meshes" / "pad.stl");
  std::string file = t.write("pkg.urdf", robot(linkXml("a", R"(<visual><geometry><mesh filename="package://my_robot/meshes/pad.stl" scale="2 2 2"/></geometry></visual>)")));
  // Without the packages folder the mesh cannot be found, and the message says what to set.
  std::string e = loadError(file);
  EXPECT_TRUE(contains(e, "package://my_robot/meshes/pad.stl") && contains(e, "'packages'")) << e;
  Harness h("Robot/LoadRobot");
  h.block().setBaseDir(t.path.string());
  h.set("path", std::string("pkg.urdf")).set("packages", std::string("pkgs"));
  ASSERT_TRUE(h.run()) << h.error();
  const RobotVisual& v = h.out<RobotModel>("robot").links[0].visuals[0];
  ASSERT_TRUE(v.mesh);
  EXPECT_EQ(v.meshFile, (t.path / "pkgs/my_robot/meshes/pad.stl").lexically_normal().string());
  float dx = 0;
  for (const auto& p : v.mesh->vertices) dx = std::min(dx, p.x());
  EXPECT_NEAR(dx, -0.012f, 1e-6f) << "scale 2 applied to the 6 mm wedge";
}

TEST(LoadRobot, MalformedXmlNamesFileAndLine) {
  TempDir t;
  std::string file = t.write("bad.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  std::string e = loadError(file);
  EXPECT_TRUE(contains(e, file + ":") && contains(e, "malformed XML")) << e;
}

TEST(LoadRobot, MissingFile) {
  std::string e = loadError("/no/such/robot.urdf");
  EXPECT_TRUE(contains(e, "/no/such/robot.urdf")) << e;
}

TEST(LoadRobot, JointWithUnknownParentOrChild) {
  TempDir t;
  std::string e = loadError(t.write("p.urdf", robot(linkXml("a") + linkXml("b") + jointXml("j1", "nope", "b"))));
  EXPECT_TRUE(contains(e, "parent link 'nope'") && contains(e, "joint 'j1'") && contains(e, "p.urdf:")) << e;
  e = loadError(t.write("c.urdf", robot(linkXml("a") + linkXml("b") + jointXml("j1", "a", "b") + jointXml("j2", "b", "ghost"))));
  EXPECT_TRUE(contains(e, "child link 'ghost'") && contains(e, "joint 'j2'")) << e;
}

TEST(LoadRobot, LinkWithTwoParentsIsALoop) {
  TempDir t;
  std::string e = loadError(
      t.write("loop.urdf", robot(linkXml("a") + linkXml("b") + linkXml("c") + jointXml("ab", "a", "b") + jointXml("bc", "b", "c") +
                                 jointXml("ac", "a", "c"))));
  EXPECT_TRUE(contains(e, "link 'c' has two parents") && contains(e, "'bc'") && contains(e, "'ac'")) << e;
  // A closed ring apart from the root: every link of the ring has one parent.
  e = loadError(t.write("ring.urdf", robot(linkXml("root") + linkXml("b") + linkXml("c") + jointXml("bc", "b", "c") +
                                          jointXml("cb", "c", "b"))));
  EXPECT_TRUE(contains(e, "kinematic loop")) << e;
}

TEST(LoadRobot, SeveralRoots) {
  TempDir t;
  std::string e = loadError(t.write("roots.urdf", robot(linkXml("a") + linkXml("b") + linkXml("c") + jointXml("ab", "a", "b"))));
  EXPECT_TRUE(contains(e, "several root links") && contains(e, "'a'") && contains(e, "'c'")) << e;
}

TEST(LoadRobot, MissingMeshFile) {
  TempDir t;
  std::string e = loadError(t.write(
      "m.urdf", robot(linkXml("hand", R"(<visual><geometry><mesh filename="meshes/none.stl"/></geometry></visual>)"))));
  EXPECT_TRUE(contains(e, "link 'hand'") && contains(e, "none.stl") && contains(e, "does not exist")) << e;
}

TEST(LoadRobot, UnreadableMeshFile) {
  TempDir t;
  t.write("junk.stl", "this is not a mesh\n");
  std::string e = loadError(
      t.write("j.urdf", robot(linkXml("hand", R"(<visual><geometry><mesh filename="junk.stl"/></geometry></visual>)"))));
  EXPECT_TRUE(contains(e, "link 'hand'") && contains(e, "junk.stl")) << e;
}

TEST(LoadRobot, UnsupportedGeometryAndJointType) {
  TempDir t;
  std::string e = loadError(
      t.write("g.urdf", robot(linkXml("pill", R"(<visual><geometry><capsule radius="0.1" length="0.2"/></geometry></visual>)"))));
  EXPECT_TRUE(contains(e, "link 'pill'") && contains(e, "<capsule>") && contains(e, "g.urdf:3")) << e;
  e = loadError(t.write("f.urdf", robot(linkXml("a") + linkXml("b") + jointXml("free", "a", "b", "floating"))));
  EXPECT_TRUE(contains(e, "joint 'free'") && contains(e, "'floating'")) << e;
}

TEST(LoadRobot, LimitsAndMaterials) {
  TempDir t;
  std::string e = loadError(t.write("l.urdf", robot(linkXml("a") + linkXml("b") + jointXml("j", "a", "b", "revolute",
                                                                                   "<axis xyz=\"0 0 1\"/>"))));
  EXPECT_TRUE(contains(e, "joint 'j'") && contains(e, "<limit")) << e;
  e = loadError(t.write("u.urdf", robot(linkXml("a") + linkXml("b") + jointXml("j", "a", "b", "revolute",
                                                                       "<limit lower=\"1\" upper=\"-1\"/>"))));
  EXPECT_TRUE(contains(e, "joint 'j'") && contains(e, "lower limit 1")) << e;
  e = loadError(t.write("mat.urdf", robot(linkXml("a", R"(<visual><geometry><sphere radius="0.1"/></geometry><material name="gold"/></visual>)"))));
  EXPECT_TRUE(contains(e, "link 'a'") && contains(e, "material 'gold'")) << e;
}

TEST(LoadRobot, UrdfdomReasonIsPassedOn) {
  TempDir t;  // well-formed XML and a valid tree, but a box size urdfdom cannot read
  std::string e = loadError(t.write("n.urdf", robot(linkXml("a", R"(<visual><geometry><box size="1 x 1"/></geometry></visual>)"))));
  EXPECT_TRUE(contains(e, "n.urdf") && contains(e, "urdfdom")) << e;
}

// ---- ForwardKinematics ----------------------------------------------------------------------

TEST(ForwardKinematics, MatchesTheHandWrittenChainForThreeConfigurations) {
  const std::vector<std::vector<double>> configs{
      {0, 0, 0, 0, 0, 0, 0, 0, 0},
      {0.3, -0.7, 1.1, 0.4, -1.2, 2.0, 0.02, 0.4, -0.3},
      {-2.5, 1.9, -2.4, 3.0, 0.5, -3.0, 0.05, -2.8, 1.1},
  };
  const char* names[] = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3", "finger_left_joint",
                         "head_pan", "head_tilt"};
  for (const auto& c : configs) {
    std::vector<double> q(c.begin(), c.begin() + 6);
    double f = c[6];
    // Once from the text parameter, once from the numbers input.
    std::string text;
    for (int k = 0; k < 9; ++k) text += std::string(k ? ", " : "") + names[k] + "=" + formatParam(c[static_cast<std::size_t>(k)]);
    Fk byName(text, "gripper_camera");
    ASSERT_TRUE(byName.h.run()) << byName.h.error();
    Numbers in = c;
    Fk byInput("", "gripper_camera", &in);
    ASSERT_TRUE(byInput.h.run()) << byInput.h.error();
    for (Fk* fk : {&byName, &byInput}) {
      EXPECT_LT(maxDiff(fk->h.out<Pose>("pose"), handCamera(q)), 1e-9) << text;
      const RobotModel& m = fk->h.out<RobotModel>("robot");
      auto at = [&](const char* l) { return m.linkPoses[static_cast<std::size_t>(m.linkIndex(l))]; };
      EXPECT_LT(maxDiff(at("wrist_3_link"), handWrist3(q)), 1e-9);
      EXPECT_LT(maxDiff(at("gripper_link"), handGripper(q)), 1e-9);
      EXPECT_LT(maxDiff(at("finger_left"), handFingerLeft(q, f)), 1e-9);
      EXPECT_LT(maxDiff(at("finger_right"), handFingerRight(q, f)), 1e-9) << "the mimic joint follows";
      EXPECT_LT(maxDiff(at("base_link"), Pose::Identity()), 1e-15);
      EXPECT_LT(maxDiff(at("head_camera"), handHeadCamera(c[7], c[8])), 1e-9);
      EXPECT_EQ(fk->h.out<Numbers>("joints"), c);
    }
  }
}

TEST(ForwardKinematics, TextOverridesInputAndBaseMovesEverything) {
  Numbers in{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.01, 0, 0};
  Fk fk("elbow=-1", "wrist_3_link", &in);
  Pose base = T(1, 2, 0.5) * Rz(0.7);
  fk.h.input("base", base);
  ASSERT_TRUE(fk.h.run()) << fk.h.error();
  EXPECT_LT(maxDiff(fk.h.out<Pose>("pose"), base * handWrist3({0.1, 0.2, -1, 0.4, 0.5, 0.6})), 1e-9);
  // Empty link: the last link of the file, gripper_camera.
  Fk last("", "");
  ASSERT_TRUE(last.h.run()) << last.h.error();
  EXPECT_LT(maxDiff(last.h.out<Pose>("pose"), handCamera(std::vector<double>(6, 0.0))), 1e-12);
}

TEST(ForwardKinematics, Errors) {
  {
    Fk fk("wrist_9=1", "gripper_camera");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "no joint 'wrist_9'") && contains(fk.h.error(), "shoulder_pan")) << fk.h.error();
  }
  {
    Fk fk("camera_mount=1", "gripper_camera");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "'camera_mount'") && contains(fk.h.error(), "fixed")) << fk.h.error();
  }
  {
    Fk fk("finger_right_joint=0.01", "gripper_camera");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "follows another joint")) << fk.h.error();
  }
  {
    Fk fk("elbow=abc", "gripper_camera");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "'elbow'") && contains(fk.h.error(), "not a number")) << fk.h.error();
  }
  {
    Fk fk("elbow", "gripper_camera");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "name=value")) << fk.h.error();
  }
  {
    Fk fk("", "tool0");
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "no link 'tool0'") && contains(fk.h.error(), "gripper_camera")) << fk.h.error();
  }
  {
    Numbers three{1, 2, 3};
    Fk fk("", "gripper_camera", &three);
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "3 values") && contains(fk.h.error(), "9 movable joints")) << fk.h.error();
  }
  {
    Numbers nan{0, 0, std::nan(""), 0, 0, 0, 0, 0, 0};
    Fk fk("", "gripper_camera", &nan);
    EXPECT_FALSE(fk.h.run());
    EXPECT_TRUE(contains(fk.h.error(), "elbow") && contains(fk.h.error(), "not finite")) << fk.h.error();
  }
  {
    Harness h("Robot/ForwardKinematics");
    h.input("robot", RobotModel{});
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "input 'robot'")) << h.error();
  }
  {
    Harness h("Robot/ForwardKinematics");
    h.input("robot", 3.0, inet::type::Double);
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "robot")) << h.error();
  }
}

TEST(ForwardKinematics, LimitsFailOrClamp) {
  Fk fail("elbow=2.7", "forearm_link");
  EXPECT_FALSE(fail.h.run());
  EXPECT_TRUE(contains(fail.h.error(), "joint 'elbow' = 2.7") && contains(fail.h.error(), "[-2.6, 2.6]")) << fail.h.error();
  Fk finger("finger_left_joint=-0.01", "finger_left");
  EXPECT_FALSE(finger.h.run());
  EXPECT_TRUE(contains(finger.h.error(), "finger_left_joint")) << finger.h.error();
  // A value exactly at the limit passes.
  Fk edge("elbow=2.6", "forearm_link");
  EXPECT_TRUE(edge.h.run()) << edge.h.error();

  EventLog log;
  Harness clamp("Robot/ForwardKinematics", RunOptions{.log = &log});
  clamp.input("robot", shippedArm()).set("joints", std::string("elbow=2.7, shoulder_lift=-3"));
  clamp.set("link", std::string("gripper_camera")).set("limits", std::string("clamp"));
  ASSERT_TRUE(clamp.run()) << clamp.error();
  EXPECT_LT(maxDiff(clamp.out<Pose>("pose"), handCamera({0, -2.0, 2.6, 0, 0, 0})), 1e-9);
  EXPECT_EQ(clamp.out<Numbers>("joints"), (Numbers{0, -2.0, 2.6, 0, 0, 0, 0, 0, 0}));
  int warnings = 0;
  for (const auto& ev : log.events())
    if (ev.level == LogLevel::Warning && contains(ev.text, "clamped")) ++warnings;
  EXPECT_EQ(warnings, 2) << "one warning for each clamped joint";
}

TEST(ForwardKinematics, ContinuousJointHasNoLimits) {
  TempDir t;
  std::string file = t.write("c.urdf", robot(linkXml("a") + linkXml("b") +
                                              jointXml("spin", "a", "b", "continuous",
                                                    "<origin xyz=\"0 0 1\" rpy=\"0 0 0\"/><axis xyz=\"1 1 0\"/>")));
  Harness load("Robot/LoadRobot");
  load.set("path", file);
  ASSERT_TRUE(load.run()) << load.error();
  Harness h("Robot/ForwardKinematics");
  h.input("robot", load.out<RobotModel>("robot")).set("joints", std::string("spin=7.5")).set("link", std::string("b"));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_LT(maxDiff(h.out<Pose>("pose"), T(0, 0, 1) * R(Eigen::Vector3d(1, 1, 0).normalized(), 7.5)), 1e-12);
}

// ---- Poses ----------------------------------------------------------------------------------

TEST(Poses, PoseFromValuesFollowsUrdfRollPitchYaw) {
  const double x = 0.1, y = -0.2, z = 0.3, roll = 0.4, pitch = -0.5, yaw = 2.5;
  Harness h("Robot/PoseFromValues");
  h.set("x", x).set("y", y).set("z", z).set("roll", roll).set("pitch", pitch).set("yaw", yaw);
  ASSERT_TRUE(h.run()) << h.error();
  const Pose& p = h.out<Pose>("pose");
  EXPECT_LT(maxDiff(p, T(x, y, z) * Rz(yaw) * Ry(pitch) * Rx(roll)), 1e-12);
  // urdfdom reads the same numbers in a fixed joint's <origin> to the same transform.
  TempDir t;
  std::string file = t.write("o.urdf", robot(linkXml("a") + linkXml("b") +
                                              jointXml("j", "a", "b", "fixed",
                                                    "<origin xyz=\"0.1 -0.2 0.3\" rpy=\"0.4 -0.5 2.5\"/>")));
  Harness load("Robot/LoadRobot");
  load.set("path", file);
  ASSERT_TRUE(load.run()) << load.error();
  const RobotModel& m = load.out<RobotModel>("robot");
  EXPECT_LT(maxDiff(m.linkPoses[1], p), 1e-12);

  Harness back("Robot/PoseToValues");
  back.input("pose", p);
  ASSERT_TRUE(back.run()) << back.error();
  const Numbers& v = back.out<Numbers>("values");
  ASSERT_EQ(v.size(), 6u);
  Numbers want{x, y, z, roll, pitch, yaw};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(v[k], want[k], 1e-12) << k;
  EXPECT_DOUBLE_EQ(back.number("z"), z);
}

TEST(Poses, PoseFromValuesRefusesOutOfRange) {
  Harness h("Robot/PoseFromValues");
  EXPECT_THROW(h.set("roll", 7.0), ParamError);
  EXPECT_THROW(h.set("x", 2000.0), ParamError);
}

TEST(Poses, ComposePoseWithInversions) {
  Pose a = T(1, 2, 3) * Rz(0.3) * Rx(-1.1), b = T(-0.5, 0.1, 0.2) * Ry(2.0);
  for (bool ia : {false, true})
    for (bool ib : {false, true}) {
      Harness h("Robot/ComposePose");
      h.input("a", a).input("b", b).set("invertA", ia).set("invertB", ib);
      ASSERT_TRUE(h.run()) << h.error();
      Pose want = (ia ? a.inverse() : a) * (ib ? b.inverse() : b);
      EXPECT_LT(maxDiff(h.out<Pose>("pose"), want), 1e-12);
    }
  Pose bad = a;
  bad.matrix()(0, 3) = std::nan("");
  Harness h("Robot/ComposePose");
  h.input("a", a).input("b", bad);
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'b'") && contains(h.error(), "non-finite")) << h.error();
}

// ---- SimulatedArm ---------------------------------------------------------------------------

TEST(SimulatedArm, ReachesTheTargetInCeilDistanceOverSpeedPasses) {
  const Numbers start{0.5, 0, -0.2}, target{-0.5, 0.3, 0.1};  // farthest joint: 1.0 rad
  const double speed = 0.15;                                  // ceil(1.0 / 0.15) = 7 passes
  Harness h("Robot/SimulatedArm");
  h.set("start", std::string("0.5, 0, -0.2")).set("target", std::string("-0.5 0.3 0.1")).set("speed", speed);
  for (int pass = 0; pass <= 9; ++pass) {
    ASSERT_TRUE(h.run()) << h.error();
    const Numbers& q = h.out<Numbers>("joints");
    ASSERT_EQ(q.size(), 3u);
    double s = std::min(1.0, pass * speed / 1.0);  // fraction of the straight line in joint space
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(q[k], start[k] + s * (target[k] - start[k]), 1e-12) << pass;
    EXPECT_EQ(h.output("arrived").get<bool>(), pass >= 7) << pass;
    EXPECT_NEAR(h.number("distance"), std::max(0.0, 1.0 - pass * speed), 1e-12) << pass;
    EXPECT_FALSE(h.result().endOfStream);
  }
  if (HasFailure()) return;
  EXPECT_EQ(h.out<Numbers>("joints"), target) << "exactly at the target";
  // Reset goes back to the start.
  h.block().reset();
  ASSERT_TRUE(h.run());
  EXPECT_EQ(h.out<Numbers>("joints"), start);
}

TEST(SimulatedArm, FollowsTheTargetInputAndStopsWhenArrived) {
  Harness h("Robot/SimulatedArm");
  h.set("speed", 0.25).set("stopWhenArrived", true).input("target", Numbers{1.0, -0.5});
  int passes = 0;
  for (; passes < 20; ++passes) {
    ASSERT_TRUE(h.run()) << h.error();
    if (h.result().endOfStream) break;
  }
  EXPECT_EQ(passes, 4) << "1 rad at 0.25 rad per pass";
  EXPECT_EQ(h.out<Numbers>("joints"), (Numbers{1.0, -0.5}));
  // A new target: from where the arm is.
  h.input("target", Numbers{0.5, -0.5});
  ASSERT_TRUE(h.run());
  EXPECT_NEAR(h.out<Numbers>("joints")[0], 0.75, 1e-12);
  EXPECT_FALSE(h.output("arrived").get<bool>());
}

TEST(SimulatedArm, Errors) {
  {
    Harness h("Robot/SimulatedArm");
    h.set("target", std::string("0.1, x"));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "parameter 'target'") && contains(h.error(), "'x'")) << h.error();
  }
  {
    Harness h("Robot/SimulatedArm");
    h.set("target", std::string("0.1, 0.2")).set("start", std::string("0 0 0"));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "2 joint values") && contains(h.error(), "3")) << h.error();
  }
  {
    Harness h("Robot/SimulatedArm");
    h.input("target", Numbers{});
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "input 'target'")) << h.error();
  }
  {
    Harness h("Robot/SimulatedArm");
    EXPECT_THROW(h.set("speed", 0.0), ParamError);
    h.set("target", std::string(""));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "parameter 'target'")) << h.error();
  }
}

TEST(SimulatedArm, DrivesForwardKinematicsPassByPass) {
  // SimulatedArm -> ForwardKinematics in one net: each pass poses the arm where it is now.
  Net net;
  int load = net.addBlock("Robot/LoadRobot", "robot");
  net.block(load)->setParam("path", kArm);
  int sim = net.addBlock("Robot/SimulatedArm", "arm");
  net.block(sim)->setParam("target", std::string("0.5, -0.4, 1.2, 0, 0.8, 0, 0.03, 0, 0"));
  net.block(sim)->setParam("speed", 0.1);
  net.block(sim)->setParam("stopWhenArrived", true);
  int fk = net.addBlock("Robot/ForwardKinematics", "kinematics");
  net.block(fk)->setParam("link", std::string("gripper_camera"));
  link(net, load, "robot", fk, "robot");
  link(net, sim, "joints", fk, "joints");
  Executor ex(net);
  int pass = 0;
  for (; pass < 50; ++pass) {
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures[0].text);
    const Numbers& q = net.block(sim)->output("joints").get<Numbers>();
    EXPECT_LT(maxDiff(net.block(fk)->output("pose").get<Pose>(), handCamera({q.begin(), q.begin() + 6})), 1e-9) << pass;
    if (r.endOfStream) break;
  }
  EXPECT_EQ(pass, 12) << "1.2 rad at 0.1 rad per pass";
  EXPECT_LT(maxDiff(net.block(fk)->output("pose").get<Pose>(), handCamera({0.5, -0.4, 1.2, 0, 0.8, 0})), 1e-9);
}

// ---- nets/robot-scene.inet ------------------------------------------------------------------

TEST(RobotSceneNet, WorldCloudIsTheCameraCloudMovedByTheGripperCameraPose) {
  auto net = loadNet(sourceDir() + "/nets/robot-scene.inet");
  Executor ex(*net);
  RunResult r = ex.run();
  ASSERT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures[0].text);
  Block* fk = net->blockByName("kinematics");
  Block* cam = net->blockByName("cloud");
  Block* world = net->blockByName("world");
  ASSERT_TRUE(fk && cam && world);
  // The pose by hand from the net's joint values.
  const Numbers& q = fk->output("joints").get<Numbers>();
  ASSERT_EQ(q.size(), 9u);
  Pose want = handCamera(std::vector<double>(q.begin(), q.begin() + 6));
  const Pose& pose = fk->output("pose").get<Pose>();
  EXPECT_LT(maxDiff(pose, want), 1e-9);
  // The camera looks along world +x, image rows downwards (world -z).
  EXPECT_GT(pose.linear().col(2).dot(Eigen::Vector3d::UnitX()), 0.99);
  EXPECT_GT(pose.linear().col(1).dot(-Eigen::Vector3d::UnitZ()), 0.99);

  const PointCloud& c = cam->output("cloud").get<PointCloud>();
  const PointCloud& w = world->output("cloud").get<PointCloud>();
  ASSERT_GT(c.size(), 10000u);
  ASSERT_EQ(w.size(), c.size());
  double worst = 0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < c.size(); i += 97) {
    Eigen::Vector3d p(c[i].x, c[i].y, c[i].z);
    if (!p.allFinite()) continue;
    Eigen::Vector3d got(w[i].x, w[i].y, w[i].z), ref = want * p;
    worst = std::max(worst, (got - ref).norm());
    EXPECT_EQ(w[i].rgba, c[i].rgba);
    ++checked;
  }
  EXPECT_GT(checked, 100u);
  EXPECT_LT(worst, 1e-5) << "float coordinates of points a few metres away";
  std::cout << "[ robot-scene ] " << c.size() << " points, " << checked << " checked, worst |world - pose*camera| = "
            << worst << " m\n";
}

TEST(RobotSceneNet, RunsWithInetRun) {
  TempDir t;
  std::filesystem::copy(sourceDir() + "/nets", t.path / "nets", std::filesystem::copy_options::recursive);
  std::filesystem::create_directories(t.path / "out");
  std::string cmd = std::string(INET_RUN) + " " + (t.path / "nets" / "robot-scene.inet").string() + " --frames 3 --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(LoadRobot, InputsTheFuzzerFoundAreRefusedWithTheFileNamed) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(sourceDir() + "/tests/fuzz/regressions/fuzz_urdf")) {
    Harness h("Robot/LoadRobot");
    h.set("path", e.path().string());
    EXPECT_FALSE(h.run()) << e.path();
    EXPECT_TRUE(contains(h.error(), e.path().string())) << h.error();
    ++n;
  }
  EXPECT_GE(n, 1);
}
