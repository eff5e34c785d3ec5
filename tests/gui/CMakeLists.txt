# QTest GUI tests of the Designer: real widgets driven by mouse and keyboard events, under Xvfb
# (the offscreen platform cannot create OpenGL widgets). One ctest test per test function, learnt
# from the programs themselves (inet_discover_qtests).
# Read with include() from tests/CMakeLists.txt.
if(TARGET inet_designer_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
set(INET_GUI_TEST_DIR ${PROJECT_BINARY_DIR}/tests/gui)

# main() of every GUI test program: QTest's options over all the classes a program registers,
# and the listing of its test functions that inet_discover_qtests() reads (GuiTestMain.h).
add_library(inet_gui_test_main STATIC ${PROJECT_SOURCE_DIR}/tests/gui/GuiTestMain.cpp)
target_link_libraries(inet_gui_test_main PUBLIC Qt6::Test Qt6::Widgets)
target_include_directories(inet_gui_test_main PUBLIC ${PROJECT_SOURCE_DIR}/tests/gui)
inet_set_warnings(inet_gui_test_main)
include(InetQtTests)
# What the discovery relies on (the listing, the runs of chosen functions, the refusals), checked
# on two small programs of the GUI test main's own.
add_executable(inet_qtestmain_classes ${PROJECT_SOURCE_DIR}/tests/gui/qtestmain/QtTestMainClasses.cpp)
add_executable(inet_qtestmain_shared_name ${PROJECT_SOURCE_DIR}/tests/gui/qtestmain/QtTestMainSharedName.cpp)
foreach(t inet_qtestmain_classes inet_qtestmain_shared_name)
  set_target_properties(${t} PROPERTIES AUTOMOC ON)
  target_link_libraries(${t} PRIVATE inet_gui_test_main)
  inet_set_warnings(${t})
endforeach()
add_test(NAME TestTools.QtTestMainListsRunsAndRefuses
  COMMAND ${PROJECT_SOURCE_DIR}/tests/gui/qtestmain/check-qtest-main.sh $<TARGET_FILE:inet_qtestmain_classes>
          $<TARGET_FILE:inet_qtestmain_shared_name> ${CMAKE_COMMAND} ${INET_QTEST_FUNCTIONS_SCRIPT}
          ${CMAKE_CURRENT_BINARY_DIR}/qtestmain)
set_tests_properties(TestTools.QtTestMainListsRunsAndRefuses PROPERTIES TIMEOUT 60
  ENVIRONMENT "XDG_RUNTIME_DIR=${INET_GUI_TEST_DIR}/runtime")

# One ctest test PREFIX<function> per test function of GUI test program `target`, run under Xvfb
# with the test plug-ins and a configuration and runtime folder of the tests' own.
function(inet_discover_gui_tests target prefix)
  cmake_parse_arguments(G "" "VARIANT" "ENVIRONMENT" ${ARGN})
  inet_discover_qtests(${target} PREFIX ${prefix} VARIANT "${G_VARIANT}"
    LAUNCHER ${PROJECT_SOURCE_DIR}/tests/gui/xvfb-run.sh TIMEOUT 180
    ENVIRONMENT QT_QPA_PLATFORM=xcb INET_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/plugins
                XDG_CONFIG_HOME=${INET_GUI_TEST_DIR}/config XDG_RUNTIME_DIR=${INET_GUI_TEST_DIR}/runtime ${G_ENVIRONMENT})
endfunction()

# The Designer's main window, one QTest class per area over one fixture, in one executable (one
# link of the Designer library, not one per area).
add_executable(inet_designer_gui_tests
  ${PROJECT_SOURCE_DIR}/tests/gui/DesignerFixture.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerEditing.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerClipboard.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerRuns.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerContinuous.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerSubNets.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerAutosave.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerUndo.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerDemos.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerPalette.cpp)
set_target_properties(inet_designer_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_designer_gui_tests PRIVATE inet_gui_test_main imagenet_designer_lib Qt6::Test opencv_imgproc
  opencv_imgcodecs opencv_videoio opencv_features2d)
# A process that holds a QLockFile, as another running Designer does (the autosave tests).
add_executable(inet_lock_holder ${PROJECT_SOURCE_DIR}/tests/gui/LockHolder.cpp)
target_link_libraries(inet_lock_holder PRIVATE Qt6::Core)
inet_set_warnings(inet_lock_holder)
target_compile_definitions(inet_designer_gui_tests PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INET_LOCK_HOLDER="$<TARGET_FILE:inet_lock_holder>" INET_DESIGNER="$<TARGET_FILE:imagenet-designer>")
add_dependencies(inet_designer_gui_tests inet_lock_holder imagenet-designer inet-run)
inet_set_warnings(inet_designer_gui_tests)
add_dependencies(inet_designer_gui_tests inet_testblocks inet_io inet_capture inet_imgproc inet_segmentation inet_measure inet_viz inet_features inet_photo)
foreach(p inet_robot inet_pointcloud)
  if(TARGET ${p})
    add_dependencies(inet_designer_gui_tests ${p})
  endif()
endforeach()
# One ctest test Gui.Designer.<function> per test function; those tagged INET_RUN_SERIAL (they
# measure the event loop's gaps) run alone, not beside other tests on the cores.
inet_discover_gui_tests(inet_designer_gui_tests Gui.Designer.)
# The same tests with the nets run in an engine process of the Designer's own (Run > Run in a
# separate process): every feature of a run, through the engine service.
inet_discover_gui_tests(inet_designer_gui_tests Gui.DesignerIsolated. VARIANT _isolated ENVIRONMENT INET_DESIGNER_ISOLATED=1)
file(MAKE_DIRECTORY ${INET_GUI_TEST_DIR}/runtime)
file(CHMOD ${INET_GUI_TEST_DIR}/runtime PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# The 3D viewer's rendering tests (their own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/View3D.cmake OPTIONAL)
# The 2D viewer's and the minimap's tests (their own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/Viewer2D.cmake OPTIONAL)
# Feedback loops over several blocks edited in the property dock (their own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/DesignerFeedback.cmake OPTIONAL)
# The event log dock's tests (their own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/EventLog.cmake OPTIONAL)
# Editing while the net runs continuously (its own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/DesignerRunEdits.cmake OPTIONAL)
# The Designer attached to an engine elsewhere (its own executable).
include(${PROJECT_SOURCE_DIR}/tests/gui/DesignerRemote.cmake OPTIONAL)
