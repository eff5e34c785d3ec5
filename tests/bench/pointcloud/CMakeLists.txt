# The table-objects pipeline as a net against the same PCL calls written by hand.
find_package(benchmark REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters sample_consensus search kdtree)
find_library(INET_PCL_FEATURES pcl_features REQUIRED)
find_library(INET_PCL_SEGMENTATION pcl_segmentation REQUIRED)
add_executable(inet_bench_pointcloud BenchPointCloud.cpp)
target_include_directories(inet_bench_pointcloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_include_directories(inet_bench_pointcloud PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench
  ${PROJECT_SOURCE_DIR}/tests/plugins/pointcloud)
target_link_libraries(inet_bench_pointcloud PRIVATE LogicNet LogicNetVision LogicNetPointCloud benchmark::benchmark opencv_core opencv_imgproc
  ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
  ${PCL_KDTREE_LIBRARIES} ${INET_PCL_FEATURES} ${INET_PCL_SEGMENTATION})
target_compile_definitions(inet_bench_pointcloud PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}"
  INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(inet_bench_pointcloud inet_pointcloud)
inet_set_warnings(inet_bench_pointcloud)
add_test(NAME Bench.PointCloudSmoke COMMAND inet_bench_pointcloud --benchmark_min_time=0.01)
set_tests_properties(Bench.PointCloudSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)
