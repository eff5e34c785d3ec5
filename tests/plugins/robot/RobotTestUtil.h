#pragma once
// Helpers of the robot plug-in's tests: robot models read with Robot/LoadRobot.

#include <string>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/RobotModel.h"

namespace inet::test {

/// nets/robots/imagenets-arm.urdf in the source tree.
inline std::string armUrdf() { return sourceDir() + "/nets/robots/imagenets-arm.urdf"; }

/// The model Robot/LoadRobot reads from `path` (posed at zero); a failure fails the test.
inline RobotModel loadRobotFile(const std::string& path) {
  Harness h("Robot/LoadRobot");
  h.set("path", path);
  const bool ok = h.run();
  EXPECT_TRUE(ok) << h.error();
  return ok ? h.out<RobotModel>("robot") : RobotModel{};
}

/// The shipped arm, read once.
inline const RobotModel& shippedArm() {
  static const RobotModel m = loadRobotFile(armUrdf());
  return m;
}

}  // namespace inet::test
