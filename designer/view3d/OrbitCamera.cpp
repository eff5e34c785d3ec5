#include "view3d/OrbitCamera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inet::designer {

namespace {
constexpr float kHalfPi = std::numbers::pi_v<float> / 2;
}

void OrbitCamera::orbit(float dx, float dy, int viewportHeight) {
  leaveCamera();
  float perPixel = std::numbers::pi_v<float> / static_cast<float>(std::max(viewportHeight, 1));
  yaw -= dx * perPixel;
  pitch = std::clamp(pitch + dy * perPixel, -kHalfPi, kHalfPi);
}

void OrbitCamera::pan(float dx, float dy, int viewportHeight) {
  leaveCamera();
  Eigen::Matrix4f V = view();
  Eigen::Vector3f right = V.block<1, 3>(0, 0).transpose(), up = V.block<1, 3>(1, 0).transpose();
  float perPixel = 2.0f * distance * std::tan(fovY / 2) / static_cast<float>(std::max(viewportHeight, 1));
  target += (-dx * right + dy * up) * perPixel;
}

void OrbitCamera::zoom(float factor) {
  leaveCamera();
  if (factor > 0 && std::isfinite(factor)) distance = std::clamp(distance * factor, 1e-4f, 1e6f);
}

void OrbitCamera::fit(const Eigen::AlignedBox3f& box, float aspect) {
  leaveCamera();
  if (box.isEmpty()) return;
  target = box.center();
  float radius = std::max(0.5f * box.diagonal().norm(), 1e-3f);
  float fovX = 2.0f * std::atan(std::max(aspect, 1e-3f) * std::tan(fovY / 2));
  float half = std::min(fovY, fovX) / 2;
  distance = radius / std::sin(half) * 1.05f;
}

void OrbitCamera::viewTop() {
  leaveCamera();
  yaw = -kHalfPi;
  pitch = kHalfPi;
}
void OrbitCamera::viewFront() {
  leaveCamera();
  yaw = -kHalfPi;
  pitch = 0;
}
void OrbitCamera::viewSide() {
  leaveCamera();
  yaw = 0;
  pitch = 0;
}

void OrbitCamera::setFromCamera(const CameraModel& cam) {
  cam_ = cam;
  fromCamera_ = true;
}

void OrbitCamera::leaveCamera() {
  if (!fromCamera_) return;
  fromCamera_ = false;
  Eigen::Vector3f c = cam_.pose.translation().cast<float>();
  Eigen::Vector3f f = (cam_.pose.linear() * Eigen::Vector3d::UnitZ()).cast<float>().normalized();
  Eigen::Vector3f d = -f;
  pitch = std::asin(std::clamp(d.z(), -1.0f, 1.0f));
  yaw = std::atan2(d.y(), d.x());
  target = c + f * distance;
}

Eigen::Vector3f OrbitCamera::eye() const {
  if (fromCamera_) return cam_.pose.translation().cast<float>();
  Eigen::Vector3f d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  return target + distance * d;
}

Eigen::Matrix4f OrbitCamera::view() const {
  Eigen::Matrix4f V = Eigen::Matrix4f::Identity();
  if (fromCamera_) {
    // World to OpenCV camera, then OpenCV (x right, y down, z forward) to OpenGL (y up, z back).
    Eigen::Matrix4d w2c = cam_.pose.inverse().matrix();
    Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
    flip(1, 1) = -1;
    flip(2, 2) = -1;
    return (flip * w2c).cast<float>();
  }
  Eigen::Vector3f d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  Eigen::Vector3f f = -d;
  Eigen::Vector3f r(-std::sin(yaw), std::cos(yaw), 0.0f);
  Eigen::Vector3f u = r.cross(f);
  Eigen::Vector3f e = target + distance * d;
  V.block<1, 3>(0, 0) = r.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = d.transpose();
  V(0, 3) = -r.dot(e);
  V(1, 3) = -u.dot(e);
  V(2, 3) = -d.dot(e);
  return V;
}

Eigen::Matrix4f OrbitCamera::projection(int w, int h) const {
  w = std::max(w, 1);
  h = std::max(h, 1);
  if (fromCamera_) {
    cv::Size size = cam_.imageSize;
    if (size.width <= 0 || size.height <= 0)
      size = cv::Size(std::max(1, static_cast<int>(std::lround(2 * cam_.K(0, 2)))),
                      std::max(1, static_cast<int>(std::lround(2 * cam_.K(1, 2)))));
    return pinholeProjection(cam_.K, size, w, h, near_, far_);
  }
  float aspect = static_cast<float>(w) / static_cast<float>(h);
  float t = 1.0f / std::tan(fovY / 2);
  Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = -(far_ + near_) / (far_ - near_);
  P(2, 3) = -2.0f * far_ * near_ / (far_ - near_);
  P(3, 2) = -1.0f;
  return P;
}

Eigen::Matrix4f OrbitCamera::pinholeProjection(const cv::Matx33d& K, cv::Size imageSize, int w, int h, float nearZ,
                                               float farZ) {
  const double iw = std::max(imageSize.width, 1), ih = std::max(imageSize.height, 1);
  const double k = std::min(w / iw, h / ih);  // image pixels to window pixels
  const double ox = (w - k * iw) / 2, oy = (h - k * ih) / 2;
  const double A = 2 * k / w, B = 2 * k / h;
  const double fx = K(0, 0), fy = K(1, 1), s = K(0, 1), cx = K(0, 2), cy = K(1, 2);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  // Window x (from the left) of OpenCV's u is k (u + 0.5) + ox, window y (from the top) of v is
  // k (v + 0.5) + oy; OpenCV's camera (X, Y, Z) is OpenGL's eye (x, -y, -z).
  P(0, 0) = A * fx;
  P(0, 1) = -A * s;
  P(0, 2) = -(A * (cx + 0.5) + 2 * ox / w - 1);
  P(1, 1) = B * fy;
  P(1, 2) = B * (cy + 0.5) + 2 * oy / h - 1;
  P(2, 2) = -(double(farZ) + nearZ) / (double(farZ) - nearZ);
  P(2, 3) = -2.0 * farZ * nearZ / (double(farZ) - nearZ);
  P(3, 2) = -1;
  return P.cast<float>();
}

}  // namespace inet::designer
