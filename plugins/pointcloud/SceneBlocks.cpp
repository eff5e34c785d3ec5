// Clouds from depth images, and a synthetic table scene rendered by ray casting with its
// ground truth.

#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <random>

#include "CloudCommon.h"
#include "PointCloudBlocks.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Checks.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"

namespace inet::pointcloud {

// ---- CloudFromDepth ------------------------------------------------------------------------

BlockInfo CloudFromDepth::describe() {
  return BlockInfo("PointCloud/CloudFromDepth",
                   "Back-projects a depth image through a pinhole camera model into a 3-D point cloud: the pixel "
                   "(u, v) with depth z becomes ((u - cx) z / fx, (v - cy) z / fy, z) in the camera frame (x right, "
                   "y down, z forward), moved to world coordinates by the camera's pose if 'frame' is world. Lens "
                   "distortion of the model is removed. Pixels with depth 0, NaN or outside [minDepth, maxDepth] "
                   "give no point (or a NaN point if 'organized'). Points take the colour of the optional image.")
      .in(kDepth, inet::type::Image,
          "Depth along the optical axis: CV_32F or CV_64F in metres, or CV_16U in units of 'scale' (millimetres by default)")
      .in(kCamera, inet::type::Camera,
          "The depth camera: K, distortion, image size (must equal the depth image's) and pose (camera-to-world)")
      .in(kColor, inet::type::Image,
          "Optional 8-bit BGR, BGRA or gray image registered with the depth image, same size", true)
      .out(kCloud, inet::type::PointCloud, "The points, in metres (white when no colour image is linked)")
      .out(kPoints, inet::type::Int, "Number of valid points")
      .param(ParamSpec::real("scale", 0.001, 1e-9, 1e3, 0.001)
                 .withDoc("Metres per unit of a CV_16U depth image (0.001: millimetres); floating-point depths are in metres"))
      .param(ParamSpec::choice("frame", {"world", "camera"}, "world")
                 .withDoc("Coordinates of the output points")
                 .withChoiceDocs({"the camera model's pose applied (camera-to-world)", "x right, y down, z forward from the camera"}))
      .param(ParamSpec::real("minDepth", 0.0, 0.0, 1e4, 0.01).withDoc("Nearest depth kept, in metres (0 itself never is)"))
      .param(ParamSpec::real("maxDepth", 10.0, 0.0, 1e4, 0.1).withDoc("Farthest depth kept, in metres"))
      .param(ParamSpec::boolean("organized", false)
                 .withDoc("true: a width x height cloud with NaN points where the depth is invalid; false: only valid points"));
}

void CloudFromDepth::process(ProcessContext& ctx) {
  const cv::Mat& depth = requireImage(ctx, kDepth);
  requireChannels(ctx, kDepth, {1}, "a one-channel depth image");
  requireDepth(ctx, kDepth, {CV_32F, CV_64F, CV_16U},
               "a CV_32F/CV_64F depth in metres or a CV_16U depth in units of 'scale'");
  const CameraModel& cam = ctx.in<CameraModel>(kCamera);
  if (cam.imageSize.area() > 0 && cam.imageSize != depth.size())
    throw Error("input 'depth' is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
                " but input 'camera' is a model for " + std::to_string(cam.imageSize.width) + "x" +
                std::to_string(cam.imageSize.height) + " images");
  const double fx = cam.K(0, 0), fy = cam.K(1, 1), cx = cam.K(0, 2), cy = cam.K(1, 2);
  if (!(fx > 0) || !(fy > 0)) throw Error("input 'camera' has no valid focal length (fx = " + std::to_string(fx) + ")");
  cv::Mat color;
  if (ctx.has(kColor)) {
    color = requireImage(ctx, kColor);
    requireDepth(ctx, kColor, {CV_8U}, "an 8-bit BGR, BGRA or gray image");
    requireChannels(ctx, kColor, {1, 3, 4}, "an 8-bit BGR, BGRA or gray image");
    requireSameSize(ctx, kDepth, kColor);
  }
  const double lo = param<double>("minDepth"), hi = param<double>("maxDepth");
  if (lo > hi) throw Error("parameter 'minDepth' is larger than 'maxDepth'");
  const double scale = param<double>("scale");
  const bool world = param<int>("frame") == 0, organized = param<bool>("organized");

  // Normalised image coordinates of every pixel: exact pinhole, or undistorted by OpenCV.
  bool distorted = !cam.distortion.empty() && cv::countNonZero(cam.distortion.reshape(1) != 0) > 0;
  cv::Mat undist;  // rows*cols x 1 CV_64FC2
  if (distorted) {
    cv::Mat px(depth.rows * depth.cols, 1, CV_64FC2);
    for (int v = 0, i = 0; v < depth.rows; ++v)
      for (int u = 0; u < depth.cols; ++u, ++i) px.at<cv::Vec2d>(i) = cv::Vec2d(u, v);
    cv::undistortPoints(px, undist, cv::Mat(cam.K), cam.distortion);
  }
  const Eigen::Matrix3d R = cam.pose.linear();
  const Eigen::Vector3d t = cam.pose.translation();
  const float nan = std::numeric_limits<float>::quiet_NaN();

  PointCloud cloud;
  cloud.reserve(depth.total());
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      double z = 0;
      switch (depth.depth()) {
        case CV_32F: z = depth.at<float>(v, u); break;
        case CV_64F: z = depth.at<double>(v, u); break;
        default: z = depth.at<std::uint16_t>(v, u) * scale; break;
      }
      pcl::PointXYZRGB p;
      if (!(z > 0) || !std::isfinite(z) || z < lo || z > hi) {
        if (!organized) continue;
        p.x = p.y = p.z = nan;
      } else {
        double xn, yn;
        if (distorted) {
          const cv::Vec2d& n = undist.at<cv::Vec2d>(v * depth.cols + u);
          xn = n[0];
          yn = n[1];
        } else {
          xn = (u - cx) / fx;
          yn = (v - cy) / fy;
        }
        Eigen::Vector3d q(xn * z, yn * z, z);
        if (world) q = R * q + t;
        p.x = static_cast<float>(q.x());
        p.y = static_cast<float>(q.y());
        p.z = static_cast<float>(q.z());
      }
      if (color.empty()) {
        p.r = p.g = p.b = 255;
      } else if (color.channels() == 1) {
        p.r = p.g = p.b = color.at<std::uint8_t>(v, u);
      } else {
        const std::uint8_t* c = color.ptr<std::uint8_t>(v) + u * color.channels();
        p.b = c[0];
        p.g = c[1];
        p.r = c[2];
      }
      p.a = 255;
      cloud.push_back(p);
    }
  }
  if (organized) {
    cloud.width = static_cast<std::uint32_t>(depth.cols);
    cloud.height = static_cast<std::uint32_t>(depth.rows);
    cloud.is_dense = allFinite(cloud);
  } else {
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    cloud.height = 1;
    cloud.is_dense = true;
  }
  std::int64_t valid = 0;
  for (const auto& p : cloud.points) valid += std::isfinite(p.z);
  if (valid == 0)
    throw Error("input 'depth' has no valid depth in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "] m (is it in metres? a CV_16U depth is scaled by 'scale')");
  ctx.out(kCloud, std::move(cloud));
  ctx.out<std::int64_t>(kPoints, valid);
}

// ---- SyntheticTableScene -------------------------------------------------------------------

namespace {

struct SceneBox {
  double cx, cy, sx, sy, sz, yaw;
};

// Uniform in [0, 1) from the generator's bits: the same on every standard library.
double uniform(std::mt19937& g) { return (g() >> 5) * (1.0 / 134217728.0); }

// Ray (o + t d) against a box standing on z = 0: the entry distance and the face normal (world).
bool hitBox(const SceneBox& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& tHit, Eigen::Vector3d& n) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  // World to box frame: rotate by -yaw about z around the box centre.
  Eigen::Vector3d ro(c * (o.x() - b.cx) + s * (o.y() - b.cy), -s * (o.x() - b.cx) + c * (o.y() - b.cy), o.z() - b.sz / 2);
  Eigen::Vector3d rd(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const double half[3] = {b.sx / 2, b.sy / 2, b.sz / 2};
  double t0 = -1e300, t1 = 1e300;
  int axis = -1;
  double sign = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(rd[k]) < 1e-15) {
      if (std::abs(ro[k]) > half[k]) return false;
      continue;
    }
    double ta = (-half[k] - ro[k]) / rd[k], tb = (half[k] - ro[k]) / rd[k];
    double enterSign = -1;  // entering through the -half face
    if (ta > tb) {
      std::swap(ta, tb);
      enterSign = 1;
    }
    if (ta > t0) {
      t0 = ta;
      axis = k;
      sign = enterSign;
    }
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t0 <= 0 || axis < 0) return false;
  Eigen::Vector3d ln = Eigen::Vector3d::Zero();
  ln[axis] = sign;
  n = Eigen::Vector3d(c * ln.x() - s * ln.y(), s * ln.x() + c * ln.y(), ln.z());
  tHit = t0;
  return true;
}

}  // namespace

BlockInfo SyntheticTableScene::describe() {
  return BlockInfo("PointCloud/SyntheticTableScene",
                   "Renders a test scene with known geometry: a square table top (the plane z = 0 of the world) "
                   "with box-shaped objects standing on it, seen by a pinhole depth camera that looks at the "
                   "table's centre from 'cameraHeight' metres up, tilted 'tilt' degrees from looking straight "
                   "down. Each pixel's ray is intersected exactly with the table and the boxes (ray casting), so "
                   "the result is deterministic; Gaussian noise can be added to the depth. Box sizes, positions "
                   "and orientations are drawn from 'seed'; boxes stand at least 5 cm apart. Outputs the ground truth for "
                   "testing a segmentation: the box centroids and the boxes themselves.")
      .out(kDepth, inet::type::Image, "CV_32F depth along the optical axis in metres; 0 where the ray misses the table")
      .out(kImage, inet::type::Image,
           "8-bit BGR colour image: gray table, each box its own colour, shaded by the view angle")
      .out(kCamera, inet::type::Camera, "The camera model: K, no distortion, image size, pose (camera-to-world)")
      .out(kCentroids, inet::type::Matrix, "N x 3 CV_64F: the centre of each box (solid centroid) in world metres")
      .out(kBoxes, inet::type::Matrix,
           "N x 7 CV_64F: centre x y z, size along its own x y z, yaw about world z in radians")
      .out(kCount, inet::type::Int, "Number of boxes")
      .param(ParamSpec::integer("boxes", 3, 0, 12).withDoc("Number of boxes on the table, in [0, 12]"))
      .param(ParamSpec::integer("seed", 1, 0, 1000000).withDoc("Seed of the sizes, positions and orientations"))
      .param(ParamSpec::real("minSize", 0.06, 0.005, 1.0, 0.01).withDoc("Smallest edge of a box, in metres"))
      .param(ParamSpec::real("maxSize", 0.14, 0.005, 1.0, 0.01).withDoc("Largest edge of a box, in metres (>= minSize)"))
      .param(ParamSpec::real("spread", 0.25, 0.0, 5.0, 0.01)
                 .withDoc("Box centres lie in [-spread, spread] in x and y, in metres"))
      .param(ParamSpec::real("tableSize", 1.2, 0.1, 20.0, 0.1).withDoc("Edge of the square table top, in metres"))
      .param(ParamSpec::real("cameraHeight", 0.8, 0.1, 20.0, 0.05).withDoc("Height of the camera above the table, in metres"))
      .param(ParamSpec::real("tilt", 30.0, 0.0, 80.0, 1.0)
                 .withDoc("Angle between the optical axis and the downward vertical, in degrees, in [0, 80]"))
      .param(ParamSpec::integer("width", 640, 16, 8192).withDoc("Image width in pixels"))
      .param(ParamSpec::integer("height", 480, 16, 8192).withDoc("Image height in pixels"))
      .param(ParamSpec::real("focal", 525.0, 10.0, 100000.0, 1.0).withDoc("Focal length fx = fy in pixels"))
      .param(ParamSpec::real("noise", 0.0, 0.0, 0.1, 0.001)
                 .withDoc("Standard deviation of Gaussian noise added to the depth, in metres (0: exact)"))
      .flag(Source);
}

void SyntheticTableScene::process(ProcessContext& ctx) {
  const int n = param<int>("boxes"), w = param<int>("width"), h = param<int>("height");
  const double minS = param<double>("minSize"), maxS = param<double>("maxSize"), spread = param<double>("spread");
  const double table = param<double>("tableSize"), H = param<double>("cameraHeight");
  const double tilt = param<double>("tilt") * M_PI / 180.0, f = param<double>("focal"), noise = param<double>("noise");
  if (minS > maxS) throw Error("parameter 'minSize' is larger than 'maxSize'");

  // Boxes: rejection sampling of non-overlapping footprints (circumscribed circles + 5 cm).
  std::mt19937 rng(static_cast<std::uint32_t>(param<int>("seed")));
  std::vector<SceneBox> boxes;
  for (int attempt = 0; static_cast<int>(boxes.size()) < n; ++attempt) {
    if (attempt > 10000)
      throw Error("cannot place " + std::to_string(n) + " boxes of up to " + std::to_string(maxS) +
                  " m without overlap within 'spread' = " + std::to_string(spread) + " m: increase 'spread'");
    SceneBox b;
    b.sx = minS + (maxS - minS) * uniform(rng);
    b.sy = minS + (maxS - minS) * uniform(rng);
    b.sz = minS + (maxS - minS) * uniform(rng);
    b.cx = spread * (2 * uniform(rng) - 1);
    b.cy = spread * (2 * uniform(rng) - 1);
    b.yaw = M_PI * uniform(rng) - M_PI / 2;
    double r = 0.5 * std::hypot(b.sx, b.sy);
    bool ok = std::abs(b.cx) + r <= table / 2 && std::abs(b.cy) + r <= table / 2;
    for (const auto& o : boxes)
      if (std::hypot(b.cx - o.cx, b.cy - o.cy) < r + 0.5 * std::hypot(o.sx, o.sy) + 0.05) ok = false;
    if (ok) boxes.push_back(b);
  }

  // Camera: at (0, -H tan(tilt), H), looking at the origin; x right, y down, z forward.
  CameraModel cam;
  cam.imageSize = cv::Size(w, h);
  cam.K = cv::Matx33d(f, 0, (w - 1) / 2.0, 0, f, (h - 1) / 2.0, 0, 0, 1);
  cam.distortion = cv::Mat::zeros(1, 5, CV_64F);
  const Eigen::Vector3d C(0, -H * std::tan(tilt), H);
  const Eigen::Vector3d fwd = (-C).normalized();
  Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  const Eigen::Vector3d down = fwd.cross(right);
  cam.pose = Pose::Identity();
  cam.pose.linear().col(0) = right;
  cam.pose.linear().col(1) = down;
  cam.pose.linear().col(2) = fwd;
  cam.pose.translation() = C;
  const Eigen::Matrix3d R = cam.pose.linear();

  static const std::array<cv::Vec3b, 6> kColours = {cv::Vec3b(40, 40, 220), cv::Vec3b(40, 180, 40), cv::Vec3b(220, 90, 30),
                                                    cv::Vec3b(30, 200, 230), cv::Vec3b(200, 60, 200), cv::Vec3b(200, 200, 40)};
  const cv::Vec3b tableColour(170, 170, 170);
  cv::Mat depth(h, w, CV_32F, cv::Scalar(0)), image(h, w, CV_8UC3, cv::Scalar(30, 30, 30));
  std::mt19937 noiseRng(static_cast<std::uint32_t>(param<int>("seed")) * 2654435761u + 1u);
  for (int v = 0; v < h; ++v) {
    if (ctx.cancelled()) return;
    for (int u = 0; u < w; ++u) {
      // The camera-frame direction has z = 1, so the ray parameter t is the depth itself.
      const Eigen::Vector3d dc((u - cam.K(0, 2)) / f, (v - cam.K(1, 2)) / f, 1.0);
      const Eigen::Vector3d d = R * dc;
      double best = std::numeric_limits<double>::infinity();
      Eigen::Vector3d normal(0, 0, 1);
      int hit = -1;  // -1 nothing, 0 table, 1 + i box i
      if (d.z() < 0) {
        double t = -C.z() / d.z();
        Eigen::Vector3d p = C + t * d;
        if (std::abs(p.x()) <= table / 2 && std::abs(p.y()) <= table / 2) {
          best = t;
          hit = 0;
        }
      }
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        double t;
        Eigen::Vector3d nb;
        if (hitBox(boxes[i], C, d, t, nb) && t < best) {
          best = t;
          normal = nb;
          hit = 1 + static_cast<int>(i);
        }
      }
      if (hit < 0) continue;
      if (hit == 0) normal = Eigen::Vector3d::UnitZ();
      double z = best;
      if (noise > 0) {
        // Box-Muller from the generator's bits.
        double u1 = std::max(uniform(noiseRng), 1e-12), u2 = uniform(noiseRng);
        z += noise * std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
      }
      depth.at<float>(v, u) = static_cast<float>(z);
      const cv::Vec3b base = hit == 0 ? tableColour : kColours[static_cast<std::size_t>(hit - 1) % kColours.size()];
      double shade = 0.35 + 0.65 * std::abs(normal.dot(d.normalized()));
      image.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<uchar>(base[0] * shade), cv::saturate_cast<uchar>(base[1] * shade),
                                            cv::saturate_cast<uchar>(base[2] * shade));
    }
  }
  cv::Mat centroids(n, 3, CV_64F), truth(n, 7, CV_64F);
  for (int i = 0; i < n; ++i) {
    const SceneBox& b = boxes[static_cast<std::size_t>(i)];
    double row[7] = {b.cx, b.cy, b.sz / 2, b.sx, b.sy, b.sz, b.yaw};
    for (int k = 0; k < 7; ++k) truth.at<double>(i, k) = row[k];
    for (int k = 0; k < 3; ++k) centroids.at<double>(i, k) = row[k];
  }
  ctx.out(kDepth, std::move(depth));
  ctx.out(kImage, std::move(image));
  ctx.out(kCamera, std::move(cam));
  ctx.out(kCentroids, std::move(centroids));
  ctx.out(kBoxes, std::move(truth));
  ctx.out<std::int64_t>(kCount, n);
}

}  // namespace inet::pointcloud
