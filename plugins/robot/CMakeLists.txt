# The robot plug-in: URDF robot models (urdfdom, with our own XML checks in tinyxml2),
# meshes through Assimp, forward kinematics with Eigen, inverse kinematics with orocos KDL.
# None of these pulls in Qt. (KDL's URDF parser is not used: it links roscpp and Python; the
# chain is built from the model urdfdom read, and a test checks it against that parser.)
find_package(PkgConfig REQUIRED)
pkg_check_modules(INET_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(INET_ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(INET_TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(INET_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
inet_add_plugin(inet_robot
  SOURCES RobotPlugin.cpp RobotBlocks.cpp UrdfLoader.cpp DeviceBlocks.cpp SimulatedDevice.cpp Kinematics.cpp
          SimulatedCamera.cpp
  LIBRARIES LogicNetRobot PkgConfig::INET_URDFDOM PkgConfig::INET_ASSIMP PkgConfig::INET_TINYXML2 PkgConfig::INET_KDL
            opencv_imgcodecs)
