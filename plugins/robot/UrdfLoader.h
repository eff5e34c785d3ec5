#pragma once
// Reads a URDF robot description into an inet::RobotModel.

#include <string>

#include "logicnet/RobotModel.h"

namespace inet::robot {

/// Reads the URDF file `path`. Mesh file names are resolved against the URDF's folder;
/// package://NAME/REST against `packages`/NAME/REST. Checks the XML and the kinematic tree
/// first (every message names the file, the line and the link or joint), then lets urdfdom
/// parse the numbers, and reads meshes with Assimp. Throws inet::Error.
RobotModel loadUrdf(const std::string& path, const std::string& packages);

}  // namespace inet::robot
