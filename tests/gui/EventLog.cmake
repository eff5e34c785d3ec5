# GUI tests of the Designer's event log widget (filters, counters, the count diagram, row
# clicks, the row cap, colours, a large log): their own executable, one ctest test per test
# function (learnt from the program), under Xvfb like the Designer's tests. Read with include()
# from tests/gui/CMakeLists.txt.
if(TARGET inet_eventlog_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
add_executable(inet_eventlog_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestEventLog.cpp)
set_target_properties(inet_eventlog_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_eventlog_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib Qt6::Test)
inet_set_warnings(inet_eventlog_gui_tests)

inet_discover_gui_tests(inet_eventlog_gui_tests Gui.EventLog.)
