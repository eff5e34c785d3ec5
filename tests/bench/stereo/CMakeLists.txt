if(NOT TARGET inet_stereo)
  return()
endif()
add_executable(inet_bench_stereo BenchStereo.cpp)
target_include_directories(inet_bench_stereo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(inet_bench_stereo PRIVATE LogicNet LogicNetVision LogicNetPointCloud benchmark::benchmark
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
target_compile_definitions(inet_bench_stereo PRIVATE
  INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(inet_bench_stereo inet_stereo inet_io inet_imgproc)
inet_set_warnings(inet_bench_stereo)
add_test(NAME Bench.StereoSmoke COMMAND inet_bench_stereo --benchmark_min_time=0.01)
set_tests_properties(Bench.StereoSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 600)
