# GUI tests of the Designer attached to an engine in another process (inet-run --serve on
# loopback). Read with include() from tests/gui/CMakeLists.txt.
if(TARGET inet_designer_remote_gui_tests OR NOT TARGET imagenet_designer_lib OR NOT TARGET LogicNetRemote)
  return()
endif()
add_executable(inet_designer_remote_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/DesignerFixture.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerRemote.cpp)
set_target_properties(inet_designer_remote_gui_tests PROPERTIES AUTOMOC ON)
target_include_directories(inet_designer_remote_gui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(inet_designer_remote_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib Qt6::Test
  opencv_imgproc opencv_imgcodecs)
target_compile_definitions(inet_designer_remote_gui_tests PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INET_BINARY_DIR="${PROJECT_BINARY_DIR}" INET_RUN="$<TARGET_FILE:inet-run>")
inet_set_warnings(inet_designer_remote_gui_tests)
add_dependencies(inet_designer_remote_gui_tests inet-run inet_testblocks inet_io inet_imgproc inet_segmentation)
if(TARGET inet_pointcloud)
  add_dependencies(inet_designer_remote_gui_tests inet_pointcloud)
endif()
inet_discover_gui_tests(inet_designer_remote_gui_tests Gui.DesignerRemote.)
