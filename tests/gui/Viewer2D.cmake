# GUI tests of the 2D viewer (image views, histograms, colour maps, overlays, plots, tables,
# pinning) and of the canvas minimap: their own executable, one ctest test per test function,
# under Xvfb like the Designer's tests. Read with include() from tests/gui/CMakeLists.txt.
if(TARGET inet_viewer2d_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
add_executable(inet_viewer2d_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestViewer2D.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestViewerTypes.cpp)
set_target_properties(inet_viewer2d_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_viewer2d_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib Qt6::Test opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(inet_viewer2d_gui_tests PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inet_set_warnings(inet_viewer2d_gui_tests)
add_dependencies(inet_viewer2d_gui_tests inet_testblocks inet_io inet_capture inet_imgproc inet_segmentation inet_measure inet_viz inet_shape)

inet_discover_gui_tests(inet_viewer2d_gui_tests Gui.Viewer2D.)
