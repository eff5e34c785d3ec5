if(NOT TARGET inet_robot)
  return()
endif()
inet_add_block_tests(inet_robot_tests
  SOURCES TestRobot.cpp
  LIBRARIES LogicNetRobot LogicNetPointCloud)
add_dependencies(inet_robot_tests inet_robot inet_io inet_imgproc inet_stereo inet_pointcloud)

# Benchmarks against hand-written Eigen/PCL code (figures printed, never asserted).
if(INET_BUILD_BENCHMARKS AND TARGET inet_pointcloud)
  find_package(benchmark REQUIRED)
  add_executable(inet_robot_bench BenchRobot.cpp)
  target_include_directories(inet_robot_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
  target_link_libraries(inet_robot_bench PRIVATE LogicNet LogicNetRobot LogicNetPointCloud benchmark::benchmark)
  target_compile_definitions(inet_robot_bench PRIVATE
    INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(inet_robot_bench inet_robot inet_io inet_imgproc inet_stereo inet_pointcloud)
  inet_set_warnings(inet_robot_bench)
  add_test(NAME Bench.RobotSmoke COMMAND inet_robot_bench --benchmark_min_time=0.01)
  set_tests_properties(Bench.RobotSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)
endif()
