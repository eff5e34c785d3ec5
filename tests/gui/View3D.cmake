# The 3D viewer's tests: the scene model's conversions and rendering under Xvfb (Mesa's llvmpipe).
# One ctest test per test function, learnt from the program. Read with include() from
# tests/gui/CMakeLists.txt.
if(TARGET inet_view3d_gui_tests OR NOT EXISTS ${PROJECT_SOURCE_DIR}/designer/view3d/View3D.cmake)
  return()
endif()
add_executable(inet_view3d_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestView3D.cpp)
set_target_properties(inet_view3d_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_view3d_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib LogicNetPointCloud Qt6::Test
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
target_compile_definitions(inet_view3d_gui_tests PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INET_VIEW3D_OUT_DIR="${PROJECT_BINARY_DIR}/tests/gui/view3d")
inet_set_warnings(inet_view3d_gui_tests)
add_dependencies(inet_view3d_gui_tests inet_io inet_imgproc inet_robot inet_pointcloud inet_stereo)

inet_discover_gui_tests(inet_view3d_gui_tests Gui.View3D.)
