if(NOT TARGET inet_robot)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(INET_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
inet_add_block_tests(inet_robot_tests
  SOURCES TestRobot.cpp TestSimulatedCamera.cpp TestMonoCameraDepth.cpp
  LIBRARIES LogicNetRobot LogicNetPointCloud opencv_calib3d)
add_dependencies(inet_robot_tests inet_robot inet_io inet_imgproc inet_calib inet_stereo inet_pointcloud)

# Benchmarks against hand-written Eigen/PCL code (figures printed, never asserted).
if(INET_BUILD_BENCHMARKS AND TARGET inet_pointcloud)
  find_package(benchmark REQUIRED)
  add_executable(inet_robot_bench BenchRobot.cpp)
  target_include_directories(inet_robot_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
  target_link_libraries(inet_robot_bench PRIVATE LogicNet LogicNetRobot LogicNetPointCloud benchmark::benchmark
    PkgConfig::INET_KDL)
  target_compile_definitions(inet_robot_bench PRIVATE
    INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(inet_robot_bench inet_robot inet_io inet_imgproc inet_stereo inet_pointcloud)
  inet_set_warnings(inet_robot_bench)
  add_test(NAME Bench.RobotSmoke COMMAND inet_robot_bench --benchmark_min_time=0.01)
  set_tests_properties(Bench.RobotSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)
endif()

# The device interface, the simulated driver and the kinematics, tested through their classes
# (compiled in) and through the blocks (the plug-in); ROS's URDF-to-KDL parser is the reference
# for the chain (the plug-in itself does not link it: it brings roscpp and Python).
# (Its pkg-config file needs pluginlib's, which Debian does not ship: the library is found directly.)
find_library(INET_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(INET_KDL_PARSER_INCLUDE kdl_parser/kdl_parser.hpp REQUIRED)
inet_add_block_tests(inet_robot_device_tests
  SOURCES TestDevices.cpp ${PROJECT_SOURCE_DIR}/plugins/robot/SimulatedDevice.cpp
          ${PROJECT_SOURCE_DIR}/plugins/robot/Kinematics.cpp
  LIBRARIES LogicNetRobot PkgConfig::INET_KDL ${INET_KDL_PARSER_LIBRARY})
target_include_directories(inet_robot_device_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/robot ${INET_KDL_PARSER_INCLUDE})
add_dependencies(inet_robot_device_tests inet_robot)
