find_package(benchmark REQUIRED)
add_executable(inet_bench BenchMain.cpp BenchEngine.cpp BenchImage.cpp BenchBlocks.cpp BenchFeedback.cpp)
target_link_libraries(inet_bench PRIVATE LogicNet LogicNetVision benchmark::benchmark TBB::tbb opencv_imgproc opencv_imgcodecs)
target_compile_definitions(inet_bench PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(inet_bench inet_testblocks inet_io inet_imgproc inet_segmentation inet_measure inet_viz)
inet_set_warnings(inet_bench)

# Allocation and resident-set checks: asserted, since they do not depend on the machine's speed.
add_executable(inet_memory_tests MemoryTests.cpp)
target_link_libraries(inet_memory_tests PRIVATE LogicNet GTest::gtest)
target_compile_definitions(inet_memory_tests PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}")
add_dependencies(inet_memory_tests inet_testblocks inet_imgproc)
inet_set_warnings(inet_memory_tests)
gtest_discover_tests(inet_memory_tests PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The benchmarks run (briefly) as a test so that they keep working; their figures are printed,
# never asserted. Run build/<preset>/bin/inet_bench for the full figures.
add_test(NAME Bench.Smoke COMMAND inet_bench --benchmark_min_time=0.01)
set_tests_properties(Bench.Smoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)

# Benchmarks of the robot-vision plug-ins and the Designer, one folder each (bench/<plugin>/CMakeLists.txt).
foreach(sub calib stereo pointcloud robot designer view3d)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
