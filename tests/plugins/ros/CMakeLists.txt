# The ros plug-in against ROS's own tools, each test in a network namespace of its process
# (RosTestMain.cpp) with a master of its own: test names start with "Ros.".
if(NOT TARGET inet_ros)
  return()
endif()
# (PCL's io by file: its CMake component would pull in VTK and Qt5::Core.)
find_package(PCL 1.13 REQUIRED COMPONENTS common)
find_library(INET_PCL_IO pcl_io REQUIRED)
add_executable(inet_ros_tests RosTestMain.cpp TestRos.cpp)
target_include_directories(inet_ros_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/core)
target_include_directories(inet_ros_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(inet_ros_tests PRIVATE LogicNet LogicNetVision LogicNetPointCloud GTest::gtest opencv_imgproc
  opencv_imgcodecs opencv_videoio ${INET_PCL_IO} ${PCL_COMMON_LIBRARIES})
target_compile_definitions(inet_ros_tests PRIVATE
  INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INET_BINARY_DIR="${PROJECT_BINARY_DIR}"
  INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_RUN="$<TARGET_FILE:inet-run>" INET_ROS="$<TARGET_FILE:inet-ros>")
inet_set_warnings(inet_ros_tests)
add_dependencies(inet_ros_tests inet_ros inet_testblocks inet-run inet-ros inet_io inet_capture inet_imgproc
  inet_segmentation inet_pointcloud)
gtest_discover_tests(inet_ros_tests PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" LABELS ros TIMEOUT 120
  DISCOVERY_TIMEOUT 60)

# The cost of ROS hops (BenchRos.cpp), for the performance page; a short run is a test.
if(INET_BUILD_BENCHMARKS AND TARGET inet_nodelet)
  find_package(benchmark REQUIRED)
  find_package(roscpp REQUIRED)
  add_library(inet_ros_bench_nodelet OBJECT BenchNodelet.cpp)
  set_target_properties(inet_ros_bench_nodelet PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_include_directories(inet_ros_bench_nodelet SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS} ${INET_NODELET_INCLUDE_DIR})
  inet_set_warnings(inet_ros_bench_nodelet)
  add_executable(inet_ros_bench BenchRos.cpp $<TARGET_OBJECTS:inet_ros_bench_nodelet>)
  target_include_directories(inet_ros_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/bench)
  target_link_libraries(inet_ros_bench PRIVATE LogicNet LogicNetVision inet_ros1_values inet_ros_node benchmark::benchmark
    opencv_imgproc opencv_imgcodecs ${INET_NODELET_LIBRARY} ${roscpp_LIBRARIES})
  target_compile_definitions(inet_ros_bench PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}"
    INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INET_BINARY_DIR="${PROJECT_BINARY_DIR}" INET_ROS="$<TARGET_FILE:inet-ros>")
  add_dependencies(inet_ros_bench inet_ros inet-ros inet_nodelet inet_io inet_capture inet_imgproc inet_segmentation)
  inet_set_warnings(inet_ros_bench)
  add_test(NAME Ros.BenchSmoke COMMAND inet_ros_bench --benchmark_min_time=0.01)
  set_tests_properties(Ros.BenchSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 300 LABELS ros)
endif()
