#pragma once
// Robot/SimulatedCamera: what a camera on a robot link sees of a synthetic scene and of the
// robot itself, by CPU ray casting: one ray per pixel centre (or n x n per pixel, averaged), the
// nearest visual hit gives the colour (its texture or its material colour, lit by a fixed light)
// and the depth along the optical axis. Exact, headless and deterministic.

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

#include "logicnet/Block.h"
#include "logicnet/CameraModel.h"
#include "logicnet/RobotModel.h"

namespace inet::robot {

/// Renders the visuals of `models` (posed) seen by `camera` (K, imageSize, pose camera-to-world,
/// optical convention). `textures` maps a visual's texture file to its image (BGR). Pixels that
/// see nothing get `background` and depth NaN. `samples` rays per pixel along each axis. The
/// visuals of link `hiddenLink` of `hiddenModel` (the camera's own housing) are not drawn.
void renderScene(const std::vector<const RobotModel*>& models, const std::map<std::string, cv::Mat>& textures,
                 const CameraModel& camera, int samples, const cv::Vec3b& background, cv::Mat& image, cv::Mat& depth,
                 const RobotModel* hiddenModel = nullptr, int hiddenLink = -1);

class SimulatedCamera : public Block {
  static constexpr In kRobot{0, "robot"}, kScene{1, "scene"}, kCamera{2, "camera"}, kPose{3, "pose"};
  static constexpr Out kImage{0, "image"}, kDepth{1, "depth"}, kCameraOut{2, "camera"}, kPoseOut{3, "pose"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  std::map<std::string, cv::Mat> textures_;  ///< read once per file
};

}  // namespace inet::robot
