#include "UrdfLoader.h"

#include "logicnet/ReadFile.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <console_bridge/console.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "logicnet/Error.h"

namespace inet::robot {

namespace fs = std::filesystem;

namespace {

struct Where {
  std::string file;
  std::string at(const tinyxml2::XMLElement* e) const { return file + ":" + std::to_string(e->GetLineNum()); }
};

std::string attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

/// Collects urdfdom's console messages, so that its reasons end up in our error.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  /// urdfdom's error messages: it reports a visual it cannot read and goes on without it.
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::mutex& urdfdomMutex() {
  static std::mutex m;
  return m;
}

Pose toPose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  out.linear() = q.normalized().toRotationMatrix();
  return out;
}

/// A mesh's file name resolved to a path: package://NAME/REST, file://PATH, absolute, or
/// relative to the URDF's folder.
std::string meshPath(const std::string& name, const fs::path& urdfDir, const std::string& packages,
                     const std::string& where) {
  const std::string pkg = "package://", file = "file://";
  if (name.rfind(pkg, 0) == 0) {
    if (packages.empty())
      throw Error(where + ": mesh '" + name + "' uses package://, so the parameter 'packages' must name the folder "
                  "that holds the package folders");
    return (fs::path(packages) / name.substr(pkg.size())).lexically_normal().string();
  }
  std::string p = name.rfind(file, 0) == 0 ? name.substr(file.size()) : name;
  fs::path fp(p);
  return (fp.is_absolute() ? fp : urdfDir / fp).lexically_normal().string();
}

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                RobotMesh& out) {
  aiMatrix4x4 t = parent * node->mTransformation;
  aiMatrix3x3 nt(t);
  nt.Inverse().Transpose();
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      aiVector3D p = t * mesh->mVertices[v];
      out.vertices.emplace_back(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()),
                                static_cast<float>(p.z * scale.z()));
      if (mesh->HasNormals()) {
        aiVector3D n = nt * mesh->mNormals[v];
        n.Normalize();
        out.normals.emplace_back(n.x, n.y, n.z);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a mixed mesh
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(scene, node->mChildren[c], t, scale, out);
}

std::shared_ptr<const RobotMesh> readMesh(const std::string& path, const Eigen::Vector3d& scale, const std::string& where) {
  // Assimp opens the file itself: only a regular file of at most 1 GiB.
  try {
    requireRegularFile(path, 1ull << 30, "mesh file");
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  Assimp::Importer importer;
  // URDF frames are z-up whatever a Collada file's <up_axis> says: as the ROS tools do, the up
  // axis is not applied (Assimp would turn a Z_UP file to y-up); <unit> and node transforms are.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_GenNormals | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw Error(where + ": cannot read mesh file '" + path + "': " + importer.GetErrorString());
  auto mesh = std::make_shared<RobotMesh>();
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  if (mesh->triangles.empty()) throw Error(where + ": mesh file '" + path + "' has no triangles");
  if (mesh->normals.size() != mesh->vertices.size()) mesh->normals.clear();
  return mesh;
}

/// tinyxml2's error in words, with the element or attribute it names.
std::string xmlError(const tinyxml2::XMLDocument& doc) {
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "an element is not closed, or closed with another name"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "an element cannot be read"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "an attribute cannot be read (missing quotes or '=')"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "text cannot be read"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "a comment is not closed"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "the <?xml ...?> declaration cannot be read"; break;
    default: what = doc.ErrorName(); break;
  }
  std::string detail = doc.ErrorStr();  // "Error=... ErrorID=... Line number=N: XMLElement name=link"
  auto colon = detail.find(": ", detail.find("Line number="));
  if (colon != std::string::npos) what += " (" + detail.substr(colon + 2) + ")";
  return what;
}

/// What the XML check learns: the document order of links and joints, and the lines.
struct Outline {
  std::vector<std::string> links, joints;
  std::map<std::string, int> linkLine, jointLine;
  std::map<std::string, std::vector<const tinyxml2::XMLElement*>> visuals;  // link -> <visual> elements
};

Outline checkXml(const tinyxml2::XMLDocument& doc, const Where& w) {
  Outline o;
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    throw Error(w.file + ": the root element must be <robot>, found <" + std::string(robot ? robot->Name() : "") + ">");
  if (attr(robot, "name").empty()) throw Error(w.at(robot) + ": <robot> has no name attribute");

  std::set<std::string> materials;
  for (auto* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material"))
    materials.insert(attr(m, "name"));

  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    std::string name = attr(l, "name");
    if (name.empty()) throw Error(w.at(l) + ": a <link> has no name attribute");
    if (o.linkLine.count(name))
      throw Error(w.at(l) + ": link '" + name + "' is defined twice (first at line " +
                  std::to_string(o.linkLine[name]) + ")");
    o.links.push_back(name);
    o.linkLine[name] = l->GetLineNum();
    for (auto* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
      const tinyxml2::XMLElement* g = v->FirstChildElement("geometry");
      if (!g) throw Error(w.at(v) + ": a <visual> of link '" + name + "' has no <geometry>");
      const tinyxml2::XMLElement* shape = g->FirstChildElement();
      if (!shape) throw Error(w.at(g) + ": the <geometry> of link '" + name + "' is empty");
      std::string s = shape->Name();
      if (s != "box" && s != "cylinder" && s != "sphere" && s != "mesh")
        throw Error(w.at(shape) + ": link '" + name + "' has an unsupported geometry <" + s +
                    "> (supported: box, cylinder, sphere, mesh)");
      if (shape->NextSiblingElement())
        throw Error(w.at(shape) + ": the <geometry> of link '" + name + "' has more than one shape");
      if (s == "mesh" && attr(shape, "filename").empty())
        throw Error(w.at(shape) + ": the <mesh> of link '" + name + "' has no filename attribute");
      if (const tinyxml2::XMLElement* mat = v->FirstChildElement("material")) {
        std::string mn = attr(mat, "name");
        if (!mat->FirstChildElement("color") && !mat->FirstChildElement("texture") && !mn.empty() &&
            !materials.count(mn))
          throw Error(w.at(mat) + ": link '" + name + "' uses material '" + mn +
                      "', which is not defined (define it under <robot> or give a <color rgba=\"...\">)");
      }
      o.visuals[name].push_back(v);
    }
  }
  if (o.links.empty()) throw Error(w.at(robot) + ": robot '" + attr(robot, "name") + "' has no <link>");

  std::map<std::string, std::string> parentJointOf;  // child link -> joint
  std::map<std::string, std::string> jointParent, jointChild;
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    std::string name = attr(j, "name");
    if (name.empty()) throw Error(w.at(j) + ": a <joint> has no name attribute");
    if (o.jointLine.count(name))
      throw Error(w.at(j) + ": joint '" + name + "' is defined twice (first at line " +
                  std::to_string(o.jointLine[name]) + ")");
    std::string type = attr(j, "type");
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed")
      throw Error(w.at(j) + ": joint '" + name + "' has type '" + type +
                  "'; supported are revolute, continuous, prismatic and fixed");
    auto linkOf = [&](const char* role) {
      const tinyxml2::XMLElement* e = j->FirstChildElement(role);
      if (!e || attr(e, "link").empty())
        throw Error(w.at(j) + ": joint '" + name + "' has no <" + role + " link=\"...\"/>");
      std::string l = attr(e, "link");
      if (!o.linkLine.count(l))
        throw Error(w.at(e) + ": the " + role + " link '" + l + "' of joint '" + name + "' does not exist");
      return l;
    };
    std::string parent = linkOf("parent"), child = linkOf("child");
    if (parent == child)
      throw Error(w.at(j) + ": joint '" + name + "' connects link '" + parent + "' to itself (a kinematic loop)");
    if (auto it = parentJointOf.find(child); it != parentJointOf.end())
      throw Error(w.at(j) + ": link '" + child + "' has two parents, through joints '" + it->second + "' and '" + name +
                  "' (a kinematic loop; URDF describes trees only)");
    if (type == "revolute" || type == "prismatic") {
      const tinyxml2::XMLElement* lim = j->FirstChildElement("limit");
      if (!lim) throw Error(w.at(j) + ": " + type + " joint '" + name + "' needs a <limit lower=\"..\" upper=\"..\"/>");
      double lo = lim->DoubleAttribute("lower", 0), hi = lim->DoubleAttribute("upper", 0);
      if (lo > hi)
        throw Error(w.at(lim) + ": joint '" + name + "' has its lower limit " + attr(lim, "lower") +
                    " above its upper limit " + attr(lim, "upper"));
    }
    parentJointOf[child] = name;
    jointParent[name] = parent;
    jointChild[name] = child;
    o.joints.push_back(name);
    o.jointLine[name] = j->GetLineNum();
  }

  std::vector<std::string> roots;
  for (const auto& l : o.links)
    if (!parentJointOf.count(l)) roots.push_back(l);
  if (roots.empty())
    throw Error(w.file + ": robot '" + attr(robot, "name") + "' has no root link: every link has a parent (a kinematic loop)");
  if (roots.size() > 1) {
    std::string list;
    for (const auto& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
    throw Error(w.file + ": robot '" + attr(robot, "name") + "' has several root links (" + list +
                "); every link but one needs a parent joint");
  }
  // With one parent per link and one root, a link that does not reach the root is on a loop.
  for (const auto& l : o.links) {
    std::set<std::string> seen;
    std::string at = l;
    while (parentJointOf.count(at)) {
      if (!seen.insert(at).second)
        throw Error(w.file + ":" + std::to_string(o.linkLine[l]) + ": link '" + l +
                    "' is on a kinematic loop (joint '" + parentJointOf[at] + "' leads back to it)");
      at = jointParent[parentJointOf[at]];
    }
  }
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    if (const tinyxml2::XMLElement* m = j->FirstChildElement("mimic")) {
      std::string master = attr(m, "joint");
      if (!jointParent.count(master))
        throw Error(w.at(m) + ": joint '" + attr(j, "name") + "' mimics joint '" + master + "', which does not exist");
    }
  return o;
}

}  // namespace

RobotModel loadUrdf(const std::string& path, const std::string& packages) {
  Where w{path};
  // At most 64 MiB, whatever the path is (/dev/zero, a FIFO, a file that grows).
  const std::string xml = readFileLimited(path, 64ull << 20, "URDF file");

  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(path + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + xmlError(doc));
  Outline o = checkXml(doc, w);

  urdf::ModelInterfaceSharedPtr m;
  std::string why;
  {
    std::lock_guard lock(urdfdomMutex());
    Capture capture;
    console_bridge::useOutputHandler(&capture);
    try {
      m = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      m.reset();
      why = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    if (why.empty()) why = capture.text();
  }
  if (!m || !why.empty()) throw Error(path + ": urdfdom cannot parse the robot: " + (why.empty() ? "no reason given" : why));

  RobotModel r;
  r.name = m->getName();
  r.file = path;
  fs::path urdfDir = fs::path(path).parent_path();
  for (const auto& name : o.links) {
    RobotLink link;
    link.name = name;
    urdf::LinkConstSharedPtr ul = m->getLink(name);
    if (!ul) throw Error(path + ":" + std::to_string(o.linkLine[name]) + ": urdfdom lost link '" + name + "'");
    const auto& xmlVisuals = o.visuals[name];
    for (std::size_t k = 0; k < ul->visual_array.size(); ++k) {
      const urdf::Visual& uv = *ul->visual_array[k];
      std::string where = k < xmlVisuals.size() ? w.at(xmlVisuals[k]) : path;
      where += ": link '" + name + "'";
      RobotVisual v;
      v.origin = toPose(uv.origin);
      if (uv.material) v.color = {uv.material->color.r, uv.material->color.g, uv.material->color.b, uv.material->color.a};
      if (uv.material && !uv.material->texture_filename.empty()) {
        v.texture = meshPath(uv.material->texture_filename, urdfDir, packages, where);
        std::error_code ec;
        if (!fs::is_regular_file(v.texture, ec))
          throw Error(where + ": texture file '" + v.texture + "' does not exist");
      }
      if (!uv.geometry) throw Error(where + ": a visual has no geometry");
      switch (uv.geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*uv.geometry);
          v.shape = RobotVisual::Shape::Box;
          v.size = {b.dim.x, b.dim.y, b.dim.z};
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*uv.geometry);
          v.shape = RobotVisual::Shape::Cylinder;
          v.size = {c.radius, c.radius, c.length};
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*uv.geometry);
          v.shape = RobotVisual::Shape::Sphere;
          v.size = Eigen::Vector3d::Constant(s.radius);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& me = static_cast<const urdf::Mesh&>(*uv.geometry);
          v.shape = RobotVisual::Shape::Mesh;
          v.size = {me.scale.x, me.scale.y, me.scale.z};
          v.meshFile = meshPath(me.filename, urdfDir, packages, where);
          std::error_code ec;
          if (!fs::is_regular_file(v.meshFile, ec))
            throw Error(where + ": mesh file '" + v.meshFile + "' does not exist");
          v.mesh = readMesh(v.meshFile, v.size, where);
          break;
        }
      }
      if ((v.size.array() <= 0).any() || !v.size.allFinite())
        throw Error(where + ": a visual has a size or scale that is not positive");
      link.visuals.push_back(std::move(v));
    }
    r.links.push_back(std::move(link));
  }

  // Joints from the root outwards, so that forward kinematics is one loop.
  std::vector<std::string> ordered;
  if (!m->getRoot()) throw Error(path + ": urdfdom found no root link");
  std::vector<std::string> frontier{m->getRoot()->name};
  while (!frontier.empty()) {
    std::vector<std::string> next;
    for (const auto& parent : frontier)
      for (const auto& jn : o.joints) {
        const auto& uj = m->getJoint(jn);
        if (!uj)  // urdfdom read the file differently from our checks (found by fuzzing)
          throw Error(path + ":" + std::to_string(o.jointLine[jn]) + ": urdfdom lost joint '" + jn + "'");
        if (uj->parent_link_name == parent) {
          ordered.push_back(jn);
          next.push_back(uj->child_link_name);
        }
      }
    frontier = std::move(next);
  }
  r.root = r.linkIndex(m->getRoot()->name);
  for (const auto& jn : ordered) {
    const urdf::Joint& uj = *m->getJoint(jn);
    RobotJoint j;
    j.name = jn;
    switch (uj.type) {
      case urdf::Joint::REVOLUTE: j.type = RobotJoint::Type::Revolute; break;
      case urdf::Joint::CONTINUOUS: j.type = RobotJoint::Type::Continuous; break;
      case urdf::Joint::PRISMATIC: j.type = RobotJoint::Type::Prismatic; break;
      default: j.type = RobotJoint::Type::Fixed; break;
    }
    j.parent = r.linkIndex(uj.parent_link_name);
    j.child = r.linkIndex(uj.child_link_name);
    j.origin = toPose(uj.parent_to_joint_origin_transform);
    Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (j.type != RobotJoint::Type::Fixed) {
      if (axis.norm() < 1e-12)
        throw Error(path + ":" + std::to_string(o.jointLine[jn]) + ": joint '" + jn + "' has a zero axis");
      j.axis = axis.normalized();
    }
    if (uj.limits) {
      j.lower = uj.limits->lower;
      j.upper = uj.limits->upper;
      j.velocity = uj.limits->velocity;
      j.effort = uj.limits->effort;
    }
    r.links[static_cast<std::size_t>(j.child)].parentJoint = static_cast<int>(r.joints.size());
    r.joints.push_back(std::move(j));
  }
  for (const auto& jn : ordered) {
    const urdf::Joint& uj = *m->getJoint(jn);
    if (!uj.mimic) continue;
    RobotJoint& j = r.joints[static_cast<std::size_t>(r.jointIndex(jn))];
    j.mimic = r.jointIndex(uj.mimic->joint_name);
    j.multiplier = uj.mimic->multiplier;
    j.offset = uj.mimic->offset;
    const RobotJoint& master = r.joints[static_cast<std::size_t>(j.mimic)];
    if (master.mimic >= 0 || master.type == RobotJoint::Type::Fixed || j.type == RobotJoint::Type::Fixed)
      throw Error(path + ":" + std::to_string(o.jointLine[jn]) + ": joint '" + jn + "' mimics '" + master.name +
                  "'; both must be movable and '" + master.name + "' must not mimic another joint");
  }
  for (const auto& jn : o.joints) {  // the URDF's order
    int k = r.jointIndex(jn);
    if (r.joints[static_cast<std::size_t>(k)].movable()) r.movable.push_back(k);
  }
  std::vector<double> zero(r.movable.size(), 0.0);
  r.pose(zero);
  return r;
}

}  // namespace inet::robot
