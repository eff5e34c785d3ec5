# GUI tests of feedback loops edited in the Designer's property dock that span several blocks.
# One ctest test per test function. Read with include() from tests/gui/CMakeLists.txt.
if(TARGET inet_designer_feedback_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
add_executable(inet_designer_feedback_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerFeedback.cpp)
set_target_properties(inet_designer_feedback_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_designer_feedback_gui_tests PRIVATE imagenet_designer_lib Qt6::Test)
inet_set_warnings(inet_designer_feedback_gui_tests)
add_dependencies(inet_designer_feedback_gui_tests inet_testblocks)

set(INET_DESIGNER_FEEDBACK_TESTS
  ruleDrivesAParameterOfAnotherBlock
  strategyBoxListsEveryRegisteredStrategy
  onlyBlocksTheCriterionDependsOnAreOffered)
foreach(t ${INET_DESIGNER_FEEDBACK_TESTS})
  add_test(NAME Gui.DesignerFeedback.${t}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/gui/xvfb-run.sh $<TARGET_FILE:inet_designer_feedback_gui_tests> ${t})
  set_tests_properties(Gui.DesignerFeedback.${t} PROPERTIES TIMEOUT 180
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;INET_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/plugins;XDG_CONFIG_HOME=${INET_GUI_TEST_DIR}/config;XDG_RUNTIME_DIR=${INET_GUI_TEST_DIR}/runtime")
endforeach()
