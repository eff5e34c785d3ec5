# QTest GUI tests of the Designer: real widgets driven by mouse and keyboard events, under Xvfb
# (the offscreen platform cannot create OpenGL widgets). One ctest test per test function.
# Read with include() from tests/CMakeLists.txt.
if(TARGET inet_designer_gui_tests OR NOT TARGET imagenet_designer_lib)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
set(INET_GUI_TEST_DIR ${PROJECT_BINARY_DIR}/tests/gui)

add_executable(inet_designer_gui_tests ${PROJECT_SOURCE_DIR}/tests/gui/TestDesignerGui.cpp)
set_target_properties(inet_designer_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(inet_designer_gui_tests PRIVATE imagenet_designer_lib Qt6::Test opencv_imgproc opencv_imgcodecs opencv_videoio
  opencv_features2d)
target_compile_definitions(inet_designer_gui_tests PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inet_set_warnings(inet_designer_gui_tests)
add_dependencies(inet_designer_gui_tests inet_testblocks inet_io inet_imgproc inet_segmentation inet_measure inet_viz inet_features)
foreach(p inet_robot inet_pointcloud)
  if(TARGET ${p})
    add_dependencies(inet_designer_gui_tests ${p})
  endif()
endforeach()

set(INET_GUI_TESTS
  buildTable4NetWithMouseAndKeyboard
  undoEverythingThenRedoEverything
  saveReopenIsByteForByte
  refusedLinkSaysWhy
  linkDroppedOnBlockBodyTakesFirstFreeInput
  failingBlockShowsMessageAndBadge
  guiStaysResponsiveDuringLongRun
  guiStaysResponsiveDuringHeavyRun
  viewsFollowResultsDuringTheRun
  copyPasteKeepsInnerLinks
  copyPasteOfFeedbackLoopRuns
  feedbackLoopMadeInThePropertyDock
  cutPasteRestores
  duplicateLeavesClipboard
  deleteRemovesBlocksWithLinks
  pasteRefusesForeignText
  tabOpensSearchAtCursor
  linkDroppedOnCanvasOffersMatchingBlocks
  groupSelectionIntoSubNet
  enterEditSaveAndComeBack
  resultsGoToViewersAndThe3DView
  exposeParameterAndSetItOutside
  insertNetAsBlock
  groupingThatCutsAFeedbackLoopIsRefused
  autosaveWrittenAndRestored
  autosaveLockOfAnotherProcess
  editorsPassingTheFocusChangeNothing
  missingInputsAreMarkedAndTheRunSaysWhy
  paletteEntryDroppedOnTheCanvas
  portRemovedInsideDropsItsOuterLink
  enteredSubNetShowsTheOuterRunsValues
  runContinuouslyFollowsTheVideo
  runContinuouslyEndsWithTheStream
  runContinuouslyWithoutAStream
  blockThumbnails)
foreach(t ${INET_GUI_TESTS})
  add_test(NAME Gui.Designer.${t}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/gui/xvfb-run.sh $<TARGET_FILE:inet_designer_gui_tests> ${t})
  set_tests_properties(Gui.Designer.${t} PROPERTIES TIMEOUT 180
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;INET_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/plugins;XDG_CONFIG_HOME=${INET_GUI_TEST_DIR}/config;XDG_RUNTIME_DIR=${INET_GUI_TEST_DIR}/runtime")
endforeach()
# The tests that measure the event loop's gaps run alone, not beside other tests on the cores.
set_tests_properties(Gui.Designer.guiStaysResponsiveDuringLongRun Gui.Designer.guiStaysResponsiveDuringHeavyRun
  Gui.Designer.runContinuouslyFollowsTheVideo
  PROPERTIES RUN_SERIAL TRUE)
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
