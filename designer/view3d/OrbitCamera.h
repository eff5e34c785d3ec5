#pragma once
// The 3D viewer's camera, free of OpenGL: an orbit around a target point (z is up), or the
// exact view of an inet::CameraModel. Produces OpenGL view and projection matrices.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "logicnet/CameraModel.h"

namespace inet::designer {

class OrbitCamera {
 public:
  /// The orbit: the eye sits at target + distance * (cos p cos y, cos p sin y, sin p).
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  float distance = 3.0f;  ///< m, > 0
  float yaw = -2.2f;      ///< rad, around world z
  float pitch = 0.5f;     ///< rad, in [-pi/2, pi/2]
  float fovY = 0.7854f;   ///< vertical field of view in rad (45 degrees)

  /// Turns the orbit by pixel deltas (a full widget width turns by about a half circle).
  void orbit(float dxPixels, float dyPixels, int viewportHeight);
  /// Moves the target in the view plane by pixel deltas, so that the point under the mouse follows it.
  void pan(float dxPixels, float dyPixels, int viewportHeight);
  /// Multiplies the distance by factor (< 1 comes closer).
  void zoom(float factor);
  /// Places the target at the box's centre and the distance so that the box fills the view.
  void fit(const Eigen::AlignedBox3f& box, float aspect);
  /// Looks straight down (-z, x to the right, y up), from the front (from -y: x to the right,
  /// z up) or from the side (from +x: y to the right, z up); keeps target and distance.
  void viewTop();
  void viewFront();
  void viewSide();

  /// Takes the view of a camera: a world point is drawn where the pinhole model (K, pose, no
  /// distortion) puts it, on a viewport of the camera's image size (if the viewport differs, the
  /// image is scaled to fit it, centred). The orbit controls leave this view.
  void setFromCamera(const CameraModel& cam);
  bool fromCamera() const { return fromCamera_; }
  /// Back to the orbit (the orbit's eye placed at the camera's centre looking the same way).
  void leaveCamera();

  /// Near and far clipping distances in m (set from the scene's size).
  void setClip(float nearZ, float farZ) {
    near_ = nearZ;
    far_ = farZ;
  }
  float nearClip() const { return near_; }
  float farClip() const { return far_; }

  Eigen::Vector3f eye() const;
  /// World-to-eye (OpenGL eye frame: x right, y up, looking along -z).
  Eigen::Matrix4f view() const;
  /// Eye-to-clip for a viewport of w x h pixels.
  Eigen::Matrix4f projection(int w, int h) const;

  /// The OpenGL projection of a pinhole camera (K, image of imageSize) on a viewport of w x h
  /// pixels: OpenCV's pixel (u, v) (centre of the pixel at integer coordinates, v downwards)
  /// maps to window pixel (u, v) counted from the top-left when w x h equals imageSize.
  static Eigen::Matrix4f pinholeProjection(const cv::Matx33d& K, cv::Size imageSize, int w, int h, float nearZ,
                                           float farZ);

 private:
  bool fromCamera_ = false;
  CameraModel cam_;
  float near_ = 0.01f, far_ = 1000.0f;
};

}  // namespace inet::designer
