// Robot models to and from the service's messages: links with their visuals (meshes too),
// joints, and the pose the robot is in. A model that came over is checked index by index before
// it is trusted: the 3D view follows its indices.
#include "Codec.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"

namespace inet::remote {

namespace {

constexpr std::size_t kMaxParts = 1u << 16;    // links, joints, visuals of one model
constexpr std::size_t kMaxVertices = 1u << 24;  // of one mesh

template <class Field>
void put(Field* f, std::initializer_list<double> xs) {
  for (double x : xs) f->Add(x);
}

bool inRange(int i, std::size_t n, bool noneAllowed = false) {
  return (noneAllowed && i == -1) || (i >= 0 && static_cast<std::size_t>(i) < n);
}

}  // namespace

bool encodeRobotView(const Value& payload, pb::View& out) {
  if (!payload.is<RobotModel>()) return false;
  const RobotModel& m = payload.get<RobotModel>();
  pb::Robot* r = out.mutable_robot();
  r->set_name(m.name);
  r->set_file(m.file);
  for (const RobotLink& l : m.links) {
    pb::Robot::Link* pl = r->add_links();
    pl->set_name(l.name);
    pl->set_parent_joint(l.parentJoint);
    for (const RobotVisual& v : l.visuals) {
      pb::Robot::Visual* pv = pl->add_visuals();
      pv->set_shape(static_cast<int>(v.shape));
      put(pv->mutable_size(), {v.size.x(), v.size.y(), v.size.z()});
      if (v.mesh) {
        pb::Robot::Mesh* pm = pv->mutable_mesh();
        for (const auto& p : v.mesh->vertices) put(pm->mutable_vertices(), {p.x(), p.y(), p.z()});
        for (const auto& t : v.mesh->triangles) {
          pm->add_triangles(t.x());
          pm->add_triangles(t.y());
          pm->add_triangles(t.z());
        }
        for (const auto& n : v.mesh->normals) put(pm->mutable_normals(), {n.x(), n.y(), n.z()});
      }
      pv->set_mesh_file(v.meshFile);
      put(pv->mutable_color(), {v.color[0], v.color[1], v.color[2], v.color[3]});
      pv->set_texture(v.texture);
      putPose(v.origin, *pv->mutable_origin());
    }
  }
  for (const RobotJoint& j : m.joints) {
    pb::Robot::Joint* pj = r->add_joints();
    pj->set_name(j.name);
    pj->set_type(static_cast<int>(j.type));
    pj->set_parent(j.parent);
    pj->set_child(j.child);
    putPose(j.origin, *pj->mutable_origin());
    put(pj->mutable_axis(), {j.axis.x(), j.axis.y(), j.axis.z()});
    pj->set_lower(j.lower);
    pj->set_upper(j.upper);
    pj->set_velocity(j.velocity);
    pj->set_effort(j.effort);
    pj->set_mimic(j.mimic);
    pj->set_multiplier(j.multiplier);
    pj->set_offset(j.offset);
  }
  r->set_root(m.root);
  for (int i : m.movable) r->add_movable(i);
  for (double v : m.values) r->add_values(v);
  for (const Pose& p : m.linkPoses) putPose(p, *r->add_link_poses());
  putPose(m.base, *r->mutable_base());
  return true;
}

Value decodeRobotView(const pb::View& view, std::string& error) {
  const pb::Robot& r = view.robot();
  const std::size_t links = static_cast<std::size_t>(r.links_size()), joints = static_cast<std::size_t>(r.joints_size());
  auto fail = [&](const std::string& why) {
    error = "a robot model with " + why;
    return Value();
  };
  if (links > kMaxParts || joints > kMaxParts) return fail("too many links or joints");
  RobotModel m;
  m.name = r.name();
  m.file = r.file();
  for (const pb::Robot::Link& pl : r.links()) {
    RobotLink& l = m.links.emplace_back();
    l.name = pl.name();
    if (!inRange(pl.parent_joint(), joints, true)) return fail("a link whose parent joint is not one of its joints");
    l.parentJoint = pl.parent_joint();
    if (static_cast<std::size_t>(pl.visuals_size()) > kMaxParts) return fail("too many visuals");
    for (const pb::Robot::Visual& pv : pl.visuals()) {
      RobotVisual& v = l.visuals.emplace_back();
      if (pv.shape() < 0 || pv.shape() > static_cast<int>(RobotVisual::Shape::Mesh)) return fail("a visual of an unknown shape");
      v.shape = static_cast<RobotVisual::Shape>(pv.shape());
      if (pv.size_size() != 3 || pv.color_size() != 4) return fail("a visual without its size or colour");
      v.size = {pv.size(0), pv.size(1), pv.size(2)};
      v.color = {pv.color(0), pv.color(1), pv.color(2), pv.color(3)};
      if (pv.has_mesh()) {
        const pb::Robot::Mesh& pm = pv.mesh();
        const std::size_t n = static_cast<std::size_t>(pm.vertices_size()) / 3;
        if (pm.vertices_size() % 3 || pm.triangles_size() % 3 || n > kMaxVertices ||
            (pm.normals_size() != 0 && pm.normals_size() != pm.vertices_size()))
          return fail("a mesh whose numbers do not make vertices and triangles");
        auto mesh = std::make_shared<RobotMesh>();
        for (std::size_t i = 0; i < n; ++i)
          mesh->vertices.emplace_back(pm.vertices(3 * i), pm.vertices(3 * i + 1), pm.vertices(3 * i + 2));
        for (int i = 0; i < pm.triangles_size(); i += 3) {
          for (int k = 0; k < 3; ++k)
            if (!inRange(pm.triangles(i + k), n)) return fail("a triangle of a vertex the mesh does not have");
          mesh->triangles.emplace_back(pm.triangles(i), pm.triangles(i + 1), pm.triangles(i + 2));
        }
        for (int i = 0; i < pm.normals_size(); i += 3) mesh->normals.emplace_back(pm.normals(i), pm.normals(i + 1), pm.normals(i + 2));
        v.mesh = std::move(mesh);
      } else if (v.shape == RobotVisual::Shape::Mesh) {
        return fail("a mesh visual without its mesh");
      }
      v.meshFile = pv.mesh_file();
      v.texture = pv.texture();
      if (!getPose(pv.origin(), v.origin, error)) return {};
    }
  }
  for (const pb::Robot::Joint& pj : r.joints()) {
    RobotJoint& j = m.joints.emplace_back();
    j.name = pj.name();
    if (pj.type() < 0 || pj.type() > static_cast<int>(RobotJoint::Type::Prismatic)) return fail("a joint of an unknown type");
    j.type = static_cast<RobotJoint::Type>(pj.type());
    if (!inRange(pj.parent(), links) || !inRange(pj.child(), links) || !inRange(pj.mimic(), joints, true))
      return fail("a joint between links it does not have");
    j.parent = pj.parent();
    j.child = pj.child();
    if (!getPose(pj.origin(), j.origin, error)) return {};
    if (pj.axis_size() != 3) return fail("a joint without its axis");
    j.axis = {pj.axis(0), pj.axis(1), pj.axis(2)};
    j.lower = pj.lower();
    j.upper = pj.upper();
    j.velocity = pj.velocity();
    j.effort = pj.effort();
    j.mimic = pj.mimic();
    j.multiplier = pj.multiplier();
    j.offset = pj.offset();
  }
  if (links > 0 && !inRange(r.root(), links)) return fail("a root link it does not have");
  m.root = r.root();
  for (int i : r.movable()) {
    if (!inRange(i, joints)) return fail("a movable joint it does not have");
    m.movable.push_back(i);
  }
  if (r.values_size() != 0 && static_cast<std::size_t>(r.values_size()) != joints) return fail("joint values that are not one per joint");
  m.values.assign(r.values().begin(), r.values().end());
  if (r.link_poses_size() != 0 && static_cast<std::size_t>(r.link_poses_size()) != links) return fail("link poses that are not one per link");
  for (const pb::Pose& p : r.link_poses())
    if (!getPose(p, m.linkPoses.emplace_back(), error)) return {};
  if (r.has_base() && !getPose(r.base(), m.base, error)) return {};
  return Value::make<RobotModel>(type::Robot, std::move(m));
}

}  // namespace inet::remote
