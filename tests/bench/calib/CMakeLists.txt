# The calibration net (Fig. 7 of the paper) against the same OpenCV calls in a serial loop and
# against the same work as a hand-written oneTBB flow graph.
add_executable(inet_bench_calib BenchCalib.cpp)
target_include_directories(inet_bench_calib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(inet_bench_calib PRIVATE LogicNet LogicNetVision benchmark::benchmark TBB::tbb
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
target_compile_definitions(inet_bench_calib PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}"
  INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(inet_bench_calib inet_io inet_calib)
inet_set_warnings(inet_bench_calib)
add_test(NAME Bench.CalibSmoke COMMAND inet_bench_calib --benchmark_min_time=0.01)
set_tests_properties(Bench.CalibSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)
