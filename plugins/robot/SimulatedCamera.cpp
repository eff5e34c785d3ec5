#include "SimulatedCamera.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"

namespace inet::robot {

namespace {

struct Primitive {
  RobotVisual::Shape shape;
  Eigen::Matrix3d Rinv;   ///< world-to-local rotation
  Eigen::Vector3d tinv;   ///< world-to-local translation
  Eigen::Matrix3d R;      ///< local-to-world rotation (normals)
  Eigen::Vector3d half;   ///< box: half sizes; cylinder: radius, radius, half length; sphere: radius
  Eigen::Vector3d centre; ///< world centre, for the bounding sphere
  double radius = 0;      ///< bounding sphere radius
  Eigen::Vector3d color;  ///< 0..255, BGR
  const cv::Mat* texture = nullptr;
  int textureAxis = 2;    ///< box: the (thinnest) axis whose two faces carry the texture
  const RobotMesh* mesh = nullptr;
  Eigen::Vector3d scale{1, 1, 1};
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal;  ///< world
  Eigen::Vector3d color;   ///< BGR 0..255, unlit
};

Eigen::Vector3d sampleTexture(const cv::Mat& tex, double u, double v) {
  double x = std::clamp(u, 0.0, 1.0) * tex.cols - 0.5, y = std::clamp(v, 0.0, 1.0) * tex.rows - 0.5;
  int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  double fx = x - x0, fy = y - y0;
  auto at = [&](int xx, int yy) {
    const cv::Vec3b& p = tex.at<cv::Vec3b>(std::clamp(yy, 0, tex.rows - 1), std::clamp(xx, 0, tex.cols - 1));
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

/// Intersects the ray o + t d (world, t > 0) with p; keeps the nearest hit.
void intersect(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit& hit) {
  // Bounding sphere first.
  Eigen::Vector3d oc = o - p.centre;
  double b = oc.dot(d), a = d.squaredNorm(), c = oc.squaredNorm() - p.radius * p.radius;
  if (b * b - a * c < 0) return;
  const Eigen::Vector3d lo = p.Rinv * o + p.tinv, ld = p.Rinv * d;  // the ray in the local frame
  constexpr double eps = 1e-9;
  switch (p.shape) {
    case RobotVisual::Shape::Box: {
      double tn = -INFINITY, tf = INFINITY;
      int axis = -1;
      double sign = 1;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(ld[k]) < 1e-300) {
          if (std::abs(lo[k]) > p.half[k]) return;
          continue;
        }
        double t1 = (-p.half[k] - lo[k]) / ld[k], t2 = (p.half[k] - lo[k]) / ld[k];
        double s = -1;
        if (t1 > t2) std::swap(t1, t2), s = 1;
        if (t1 > tn) tn = t1, axis = k, sign = s;
        tf = std::min(tf, t2);
      }
      if (tn > tf || tn <= eps || tn >= hit.t || axis < 0) return;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      hit.t = tn;
      hit.normal = p.R * n;
      hit.color = p.color;
      if (p.texture && axis == p.textureAxis) {
        // The face's own image coordinates: seen from outside, u to the right, v down.
        const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
        Eigen::Vector3d q = lo + tn * ld;
        double u = (q[ua] + p.half[ua]) / (2 * p.half[ua]), v = (p.half[va] - q[va]) / (2 * p.half[va]);
        if (sign < 0) u = 1 - u;  // the back face, seen from behind
        hit.color = sampleTexture(*p.texture, u, v);
      }
      return;
    }
    case RobotVisual::Shape::Sphere: {
      double r = p.half.x();
      double bb = lo.dot(ld), aa = ld.squaredNorm(), cc = lo.squaredNorm() - r * r, disc = bb * bb - aa * cc;
      if (disc < 0) return;
      double t = (-bb - std::sqrt(disc)) / aa;
      if (t <= eps) t = (-bb + std::sqrt(disc)) / aa;
      if (t <= eps || t >= hit.t) return;
      hit.t = t;
      hit.normal = p.R * (lo + t * ld).normalized();
      hit.color = p.color;
      return;
    }
    case RobotVisual::Shape::Cylinder: {
      double r = p.half.x(), h = p.half.z();
      double best = hit.t;
      Eigen::Vector3d n;
      double aa = ld.x() * ld.x() + ld.y() * ld.y();
      if (aa > 1e-300) {
        double bb = lo.x() * ld.x() + lo.y() * ld.y(), cc = lo.x() * lo.x() + lo.y() * lo.y() - r * r, disc = bb * bb - aa * cc;
        if (disc >= 0)
          for (double t : {(-bb - std::sqrt(disc)) / aa, (-bb + std::sqrt(disc)) / aa}) {
            double z = lo.z() + t * ld.z();
            if (t > eps && t < best && std::abs(z) <= h) {
              best = t;
              n = Eigen::Vector3d(lo.x() + t * ld.x(), lo.y() + t * ld.y(), 0).normalized();
              break;
            }
          }
      }
      if (std::abs(ld.z()) > 1e-300)
        for (double zc : {-h, h}) {
          double t = (zc - lo.z()) / ld.z();
          Eigen::Vector3d q = lo + t * ld;
          if (t > eps && t < best && q.x() * q.x() + q.y() * q.y() <= r * r) {
            best = t;
            n = Eigen::Vector3d(0, 0, zc > 0 ? 1 : -1);
          }
        }
      if (best >= hit.t) return;
      hit.t = best;
      hit.normal = p.R * n;
      hit.color = p.color;
      return;
    }
    case RobotVisual::Shape::Mesh: {
      if (!p.mesh) return;
      const auto& V = p.mesh->vertices;
      for (const auto& tri : p.mesh->triangles) {  // Moller-Trumbore
        Eigen::Vector3d v0 = V[static_cast<std::size_t>(tri[0])].cast<double>(), v1 = V[static_cast<std::size_t>(tri[1])].cast<double>(),
                        v2 = V[static_cast<std::size_t>(tri[2])].cast<double>();
        Eigen::Vector3d e1 = v1 - v0, e2 = v2 - v0, pv = ld.cross(e2);
        double det = e1.dot(pv);
        if (std::abs(det) < 1e-300) continue;
        Eigen::Vector3d tv = lo - v0;
        double u = tv.dot(pv) / det;
        if (u < 0 || u > 1) continue;
        Eigen::Vector3d qv = tv.cross(e1);
        double v = ld.dot(qv) / det;
        if (v < 0 || u + v > 1) continue;
        double t = e2.dot(qv) / det;
        if (t <= eps || t >= hit.t) continue;
        hit.t = t;
        hit.normal = (p.R * e1.cross(e2)).normalized();
        hit.color = p.color;
      }
      return;
    }
  }
}

}  // namespace

void renderScene(const std::vector<const RobotModel*>& models, const std::map<std::string, cv::Mat>& textures,
                 const CameraModel& camera, int samples, const cv::Vec3b& background, cv::Mat& image, cv::Mat& depth,
                 const RobotModel* hiddenModel, int hiddenLink) {
  std::vector<Primitive> prims;
  for (const RobotModel* m : models) {
    for (std::size_t l = 0; l < m->links.size(); ++l) {
      if (m == hiddenModel && static_cast<int>(l) == hiddenLink) continue;
      Pose link = l < m->linkPoses.size() ? m->linkPoses[l] : Pose::Identity();
      for (const RobotVisual& v : m->links[l].visuals) {
        if (v.color[3] <= 0) continue;  // fully transparent
        Pose W = link * v.origin;
        Primitive p;
        p.shape = v.shape;
        p.R = W.linear();
        p.Rinv = W.linear().transpose();
        p.tinv = -(p.Rinv * W.translation());
        p.color = Eigen::Vector3d(v.color[2], v.color[1], v.color[0]) * 255.0;
        p.centre = W.translation();
        switch (v.shape) {
          case RobotVisual::Shape::Box:
            p.half = v.size / 2;
            p.radius = p.half.norm();
            v.size.minCoeff(&p.textureAxis);
            break;
          case RobotVisual::Shape::Sphere:
            p.half = v.size;
            p.radius = v.size.x();
            break;
          case RobotVisual::Shape::Cylinder:
            p.half = Eigen::Vector3d(v.size.x(), v.size.x(), v.size.z() / 2);
            p.radius = std::hypot(v.size.x(), v.size.z() / 2);
            break;
          case RobotVisual::Shape::Mesh: {
            if (!v.mesh || v.mesh->vertices.empty()) continue;
            p.mesh = v.mesh.get();
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
            for (const auto& x : v.mesh->vertices) lo = lo.cwiseMin(x.cast<double>()), hi = hi.cwiseMax(x.cast<double>());
            p.centre = W * ((lo + hi) / 2);
            p.radius = (hi - lo).norm() / 2 + 1e-9;
            break;
          }
        }
        if (!v.texture.empty()) {
          auto it = textures.find(v.texture);
          if (it != textures.end() && !it->second.empty()) p.texture = &it->second;
        }
        prims.push_back(p);
      }
    }
  }
  const cv::Size size = camera.imageSize;
  image.create(size, CV_8UC3);
  depth.create(size, CV_32FC1);
  const cv::Matx33d Kinv = camera.K.inv();
  const Eigen::Matrix3d Rc = camera.pose.linear();
  const Eigen::Vector3d o = camera.pose.translation();
  // A light fixed in the world (from above, in front): the same colours seen from any camera.
  const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  const int n = std::max(1, samples);
  auto trace = [&](double u, double v, Hit& hit) {
    cv::Vec3d dc = Kinv * cv::Vec3d(u, v, 1.0);
    Eigen::Vector3d d = Rc * Eigen::Vector3d(dc[0] / dc[2], dc[1] / dc[2], 1.0);  // z = 1: t is the depth
    for (const Primitive& p : prims) intersect(p, o, d, hit);
  };
  auto shade = [&](const Hit& hit) {
    double lambert = std::abs(hit.normal.dot(light));
    return hit.color * (0.45 + 0.55 * lambert);
  };
  cv::parallel_for_(cv::Range(0, size.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      auto* px = image.ptr<cv::Vec3b>(y);
      auto* dz = depth.ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        Hit centre;
        trace(x, y, centre);
        dz[x] = std::isfinite(centre.t) ? static_cast<float>(centre.t) : std::numeric_limits<float>::quiet_NaN();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        const Eigen::Vector3d bg(background[0], background[1], background[2]);
        if (n == 1) {
          sum = std::isfinite(centre.t) ? shade(centre) : bg;
        } else {
          for (int sy = 0; sy < n; ++sy)
            for (int sx = 0; sx < n; ++sx) {
              Hit h;
              trace(x + (sx + 0.5) / n - 0.5, y + (sy + 0.5) / n - 0.5, h);
              sum += std::isfinite(h.t) ? shade(h) : bg;
            }
          sum /= n * n;
        }
        for (int c = 0; c < 3; ++c) px[x][c] = cv::saturate_cast<uchar>(sum[c]);
      }
    }
  });
}

// ---- the block ------------------------------------------------------------------------------

BlockInfo SimulatedCamera::describe() {
  return BlockInfo("Robot/SimulatedCamera",
                   "A simulated camera on a robot link: renders what it sees of a scene and of the robot itself "
                   "by ray casting, one ray through each pixel centre (or samples x samples rays per pixel, "
                   "averaged, for smooth edges), with a ground-truth depth image. The scene is a robot model too "
                   "(a URDF of fixed links, e.g. nets/scenes/shelf.urdf read by Robot/LoadRobot): boxes, "
                   "cylinders, spheres and meshes with their material colours, lit by a light fixed in the world "
                   "so every camera sees the same colours; a box with a material texture shows the image on its "
                   "two largest faces, upright seen from outside with the face's next axis to the right (the +z "
                   "face of a box thinnest along z: x right, y up). The camera is at the link's pose (optical "
                   "convention: z forward, x right, y down) in the posed robot, the link's own visuals (the "
                   "camera's housing) not drawn, or at the 'pose' input; its "
                   "intrinsics come from the 'camera' input (distortion is not simulated) or from 'width', "
                   "'height' and 'fov'.")
      .in(kRobot, inet::type::Robot, "Optional: the posed robot: where the camera link is, and what of the robot is seen", true)
      .in(kScene, inet::type::Robot, "Optional: the scene, a model of fixed links (from Robot/LoadRobot)", true)
      .in(kCamera, inet::type::Camera, "Optional: the intrinsics and image size (its pose is not used)", true)
      .in(kPose, inet::type::Pose, "Optional: the camera-to-world pose, instead of the link's", true)
      .out(kImage, inet::type::Image, "What the camera sees, CV_8UC3 (BGR)")
      .out(kDepth, inet::type::Image, "Depth along the optical axis at each pixel centre, m, CV_32FC1; NaN where the ray meets nothing")
      .out(kCameraOut, inet::type::Camera, "The camera: intrinsics, image size and its world pose")
      .out(kPoseOut, inet::type::Pose, "The camera-to-world pose")
      .param(ParamSpec::text("link", "gripper_camera").withDoc("The robot link the camera is on, in the optical convention"))
      .param(ParamSpec::integer("width", 640, 16, 4096).withDoc("Image width without a 'camera' input, pixels, in [16, 4096]"))
      .param(ParamSpec::integer("height", 480, 16, 4096).withDoc("Image height without a 'camera' input, pixels, in [16, 4096]"))
      .param(ParamSpec::real("fov", 60, 5, 170, 1)
                 .withDoc("Horizontal field of view without a 'camera' input, degrees, in [5, 170]; square pixels, "
                          "the principal point at the image centre"))
      .param(ParamSpec::integer("samples", 1, 1, 4)
                 .withDoc("Rays per pixel along each axis, in [1, 4]: 1 gives hard edges, 3 smooth ones (9 times the work)"))
      .param(ParamSpec::boolean("showRobot", true).withDoc("true: the robot's own links are seen (and hide what is behind them)"))
      .param(ParamSpec::integer("background", 40, 0, 255).withDoc("Gray level where a ray meets nothing, in [0, 255]"));
}

void SimulatedCamera::process(ProcessContext& ctx) {
  CameraModel cam;
  if (ctx.has(kCamera)) {
    const CameraModel& in = ctx.in<CameraModel>(kCamera);
    if (in.imageSize.width <= 0 || in.imageSize.height <= 0) throw Error("input 'camera' has no image size");
    cam.K = in.K;
    cam.imageSize = in.imageSize;
  } else {
    int w = param<int>("width"), h = param<int>("height");
    double f = (w / 2.0) / std::tan(param<double>("fov") * M_PI / 360.0);
    cam.K = cv::Matx33d(f, 0, (w - 1) / 2.0, 0, f, (h - 1) / 2.0, 0, 0, 1);
    cam.imageSize = cv::Size(w, h);
  }
  const RobotModel* robot = ctx.has(kRobot) ? &ctx.in<RobotModel>(kRobot) : nullptr;
  int li = -1;  // the camera's link, not drawn
  if (ctx.has(kPose)) {
    cam.pose = ctx.in<Pose>(kPose);
    if (!cam.pose.matrix().allFinite()) throw Error("input 'pose' has non-finite entries");
  } else {
    if (!robot) throw Error("link input 'robot' (the camera is on one of its links) or input 'pose'");
    std::string link = param<std::string>("link");
    li = robot->linkIndex(link);
    if (li < 0) {
      std::string names;
      for (const auto& l : robot->links) names += (names.empty() ? "" : ", ") + l.name;
      throw Error("parameter 'link': robot '" + robot->name + "' has no link '" + link + "'; its links are " + names);
    }
    if (static_cast<std::size_t>(li) >= robot->linkPoses.size()) throw Error("input 'robot' is not posed");
    cam.pose = robot->linkPoses[static_cast<std::size_t>(li)];
  }
  std::vector<const RobotModel*> models;
  if (ctx.has(kScene)) models.push_back(&ctx.in<RobotModel>(kScene));
  if (robot && param<bool>("showRobot")) models.push_back(robot);
  for (const RobotModel* m : models)
    for (const auto& l : m->links)
      for (const auto& v : l.visuals) {
        if (v.texture.empty() || textures_.count(v.texture)) continue;
        cv::Mat t = cv::imread(v.texture, cv::IMREAD_COLOR);
        if (t.empty()) throw Error("link '" + l.name + "' of '" + m->name + "': cannot read texture '" + v.texture + "'");
        textures_[v.texture] = t;
      }
  int g = param<int>("background");
  cv::Mat image, depth;
  renderScene(models, textures_, cam, param<int>("samples"), cv::Vec3b(g, g, g), image, depth, robot, li);
  ctx.out(kImage, image);
  ctx.out(kDepth, depth);
  ctx.out(kPoseOut, cam.pose);
  ctx.out(kCameraOut, cam);
}

}  // namespace inet::robot
