# The robot plug-in: URDF robot models (urdfdom, with our own XML checks in tinyxml2),
# meshes through Assimp, forward kinematics with Eigen. None of these pulls in Qt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(INET_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(INET_ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(INET_TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
inet_add_plugin(inet_robot
  SOURCES RobotPlugin.cpp RobotBlocks.cpp UrdfLoader.cpp
  LIBRARIES LogicNetRobot PkgConfig::INET_URDFDOM PkgConfig::INET_ASSIMP PkgConfig::INET_TINYXML2)
