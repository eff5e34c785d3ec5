# GUI test of editing while the Designer runs a net (its own executable: two windows of its
# own). One ctest test per test function, learnt from the program. Read with include() from
# tests/gui/CMakeLists.txt.
if(TARGET inet_designer_runedits_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
add_executable(inet_designer_runedits_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerRunEdits.cpp)
set_target_properties(inet_designer_runedits_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_designer_runedits_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib Qt6::Test)
inet_set_warnings(inet_designer_runedits_gui_tests)
add_dependencies(inet_designer_runedits_gui_tests inet_testblocks)

inet_discover_gui_tests(inet_designer_runedits_gui_tests Gui.DesignerRunEdits.)
inet_discover_gui_tests(inet_designer_runedits_gui_tests Gui.DesignerIsolatedRunEdits. VARIANT _isolated ENVIRONMENT INET_DESIGNER_ISOLATED=1)
