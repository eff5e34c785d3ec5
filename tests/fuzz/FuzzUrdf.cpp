// libFuzzer harness of URDF loading (our XML checks, urdfdom, meshes through Assimp): a robot
// model or an inet::Error, nothing else.

#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "UrdfLoader.h"
#include "logicnet/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = inet::fuzz::asFile(data, size, "robot.urdf");
  try {
    inet::RobotModel m = inet::robot::loadUrdf(path, inet::fuzz::folder().string());
    if (!m.links.empty()) m.pose(std::vector<double>(m.movable.size(), 0.1));
  } catch (const inet::Error&) {
  }
  return 0;
}
