# The 3D viewer: frame time and upload time of a 1,000,000-point cloud, against a plain
# hand-written OpenGL baseline drawing the same vertex buffer. Needs a display: run it under
# tests/gui/xvfb-run.sh (Mesa's llvmpipe there).
if(NOT TARGET imagenet_designer_lib OR NOT EXISTS ${PROJECT_SOURCE_DIR}/designer/view3d/View3D.cmake)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS OpenGL Test)
add_executable(inet_bench_view3d BenchView3D.cpp)
target_include_directories(inet_bench_view3d PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
target_link_libraries(inet_bench_view3d PRIVATE imagenet_designer_lib LogicNetPointCloud benchmark::benchmark
  Qt6::OpenGL Qt6::Test)
inet_set_warnings(inet_bench_view3d)
add_test(NAME Bench.View3D.Smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tests/gui/xvfb-run.sh $<TARGET_FILE:inet_bench_view3d> --benchmark_min_time=0.01)
set_tests_properties(Bench.View3D.Smoke PROPERTIES TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/tests/gui/runtime")
