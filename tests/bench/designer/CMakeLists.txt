# The Designer at scale: a generated net of 500 blocks and about 600 links opened in the canvas,
# one full redraw of the canvas at several zoom levels, a pan step and the minimap's redraw, each
# against a hand-written QPainter drawing of the same boxes and curves. Runs under Xvfb.
if(NOT TARGET imagenet_designer_lib)
  return()
endif()
add_executable(inet_bench_designer BenchDesigner.cpp)
target_link_libraries(inet_bench_designer PRIVATE imagenet_designer_lib benchmark::benchmark opencv_imgcodecs opencv_imgproc)
target_compile_definitions(inet_bench_designer PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(inet_bench_designer inet_io inet_imgproc inet_segmentation)
inet_set_warnings(inet_bench_designer)
add_dependencies(inet_bench_designer inet_testblocks)
add_test(NAME Bench.Designer.Smoke
  COMMAND ${PROJECT_SOURCE_DIR}/tests/gui/xvfb-run.sh $<TARGET_FILE:inet_bench_designer> --benchmark_min_time=0.01)
set_tests_properties(Bench.Designer.Smoke PROPERTIES TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;INET_PLUGIN_PATH=${INET_TEST_PLUGIN_DIR};XDG_RUNTIME_DIR=${PROJECT_BINARY_DIR}/tests/gui/runtime")

# Whole-process floor of the Designer's start-up (tests/bench/perfpage.py times both).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(inet_start_baseline StartBaseline.cpp)
target_link_libraries(inet_start_baseline PRIVATE Qt6::Widgets)
inet_set_warnings(inet_start_baseline)
