find_package(GTest REQUIRED)

add_subdirectory(plugins/testblocks)
add_subdirectory(plugins/broken)
add_subdirectory(plugins/hostile)

set(INET_TEST_ENV
  "INET_PLUGIN_PATH=${INET_TEST_PLUGIN_DIR}"
  "INET_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "INET_BINARY_DIR=${PROJECT_BINARY_DIR}")

add_executable(inet_core_tests
  core/TestMain.cpp
  core/TestParam.cpp
  core/TestPorts.cpp
  core/TestTypes.cpp
  core/TestNet.cpp
  core/TestNetFile.cpp
  core/TestMalformed.cpp
  core/TestExecutor.cpp
  core/TestPasses.cpp
  core/TestDetached.cpp
  core/TestFeedback.cpp
  core/TestFeedbackStrategies.cpp
  core/TestForEach.cpp
  core/TestSubNet.cpp
  core/TestSubNetSplit.cpp
  core/TestPlugins.cpp
  core/TestSession.cpp
  core/TestStamps.cpp
  core/TestUnbounded.cpp
  core/TestImgproc.cpp
  core/TestValueWriter.cpp
  core/TestChecks.cpp
  core/TestOpenCvThreads.cpp
)
target_link_libraries(inet_core_tests PRIVATE LogicNet LogicNetVision GTest::gtest opencv_imgproc opencv_imgcodecs TBB::tbb)
target_compile_definitions(inet_core_tests PRIVATE
  INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INET_BINARY_DIR="${PROJECT_BINARY_DIR}"
  INET_BROKEN_PLUGIN_DIR="${INET_BROKEN_PLUGIN_DIR}"
  INET_HOSTILE_PLUGIN_DIR="${INET_HOSTILE_PLUGIN_DIR}"
  INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}"
  INET_RUN="$<TARGET_FILE:inet-run>")
target_include_directories(inet_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
inet_set_warnings(inet_core_tests)
add_dependencies(inet_core_tests inet_testblocks inet_io inet_capture inet_imgproc inet_segmentation inet-run inet-inspect
  inet_broken_notaplugin inet_broken_wrongiid inet_broken_missingsymbol inet_broken_throws
  inet_hostile_crash inet_hostile_exit inet_hostile_hang)
# A program that links LogicNet alone, as the smallest robot application does.
add_executable(inet_core_only_run core/CoreOnlyRun.cpp)
target_link_libraries(inet_core_only_run PRIVATE LogicNet)
inet_set_warnings(inet_core_only_run)
add_dependencies(inet_core_tests inet_core_only_run)
target_compile_definitions(inet_core_tests PRIVATE INET_CORE_ONLY_RUN="$<TARGET_FILE:inet_core_only_run>")
include(GoogleTest)
# (Labels: tests/sanitizers.sh runs the suites labelled core and blocks under AddressSanitizer.)
gtest_discover_tests(inet_core_tests PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" LABELS core DISCOVERY_TIMEOUT 60)

# Dependency rules, checked on the built files.
add_test(NAME Deps.NoBinaryLoadsQt5
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-no-qt5.sh ${PROJECT_BINARY_DIR})
add_test(NAME Deps.CoreLinksNoQtGuiOrWidgets
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-core-deps.sh $<TARGET_FILE:LogicNet>)

add_test(NAME Deps.EngineBuildsWithoutOpenCvEigenOrPcl
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-layers.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:LogicNet>
          "$<TARGET_PROPERTY:Qt6::Core,INTERFACE_INCLUDE_DIRECTORIES>"
  COMMAND_EXPAND_LISTS)

add_test(NAME Deps.BlocksAddressPortsByHandle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-port-handles.sh ${PROJECT_SOURCE_DIR})

# The tools, as a user calls them.
add_test(NAME Tools.InspectListsBlocks COMMAND inet-inspect)
set_tests_properties(Tools.InspectListsBlocks PROPERTIES PASS_REGULAR_EXPRESSION "Segmentation/Threshold")
add_test(NAME Tools.InspectUnknownType COMMAND inet-inspect No/Such)
set_tests_properties(Tools.InspectUnknownType PROPERTIES WILL_FAIL TRUE)
add_test(NAME Tools.RunHelp COMMAND inet-run --help)
set_tests_properties(Tools.RunHelp PROPERTIES PASS_REGULAR_EXPRESSION "Exit codes")
add_test(NAME Tools.RunUsageError COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/expect-exit.sh 2 $<TARGET_FILE:inet-run> --frobnicate)
add_test(NAME Tools.RunMissingNet COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/expect-exit.sh 2 $<TARGET_FILE:inet-run> /no/such.inet)
add_test(NAME Tools.RunBadParam COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/expect-exit.sh 2 $<TARGET_FILE:inet-run>
  ${PROJECT_SOURCE_DIR}/nets/gray-threshold.inet --set threshold.value=300)
add_test(NAME Tools.RunFailingBlock COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/expect-exit.sh 1 $<TARGET_FILE:inet-run>
  ${PROJECT_SOURCE_DIR}/nets/gray-threshold.inet --set load.path=/no/such.png)
# A stream whose every source fails stops at once (exit 1) instead of failing pass after pass.
add_test(NAME Tools.RunStopsWhenEveryStreamSourceFails COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/expect-exit.sh 1
  $<TARGET_FILE:inet-run> ${CMAKE_CURRENT_SOURCE_DIR}/nets/missing-camera.inet)
set_tests_properties(Tools.RunStopsWhenEveryStreamSourceFails PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 30
  PASS_REGULAR_EXPRESSION "/dev/video63.*every stream source failed in pass 1" FAIL_REGULAR_EXPRESSION "FAIL:")
add_test(NAME Tools.RunSigintCancels COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-sigint.sh $<TARGET_FILE:inet-run>
  ${CMAKE_CURRENT_SOURCE_DIR}/nets/sleep.inet)
set_tests_properties(Tools.RunSigintCancels PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 120)

add_test(NAME Tools.RunFramesSavesEachFrame
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-frames.sh $<TARGET_FILE:inet-run> ${CMAKE_CURRENT_SOURCE_DIR}/nets/counter.inet)
set_tests_properties(Tools.RunFramesSavesEachFrame PROPERTIES ENVIRONMENT "${INET_TEST_ENV}")

# The installed package, used out of tree as a robot application and a plug-in author would.
# (Not in sanitizer builds: the examples are built without the sanitizer runtime.)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME Package.OutOfTreeExample
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check-out-of-tree.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(Package.OutOfTreeExample PROPERTIES TIMEOUT 600)
endif()

# inet_add_block_tests(NAME SOURCES src... [LIBRARIES lib...]): a GoogleTest suite for the
# blocks of one plug-in, with the block harness (support/BlockHarness.h) and the plug-ins loaded.
function(inet_add_block_tests name)
  cmake_parse_arguments(T "" "RESOURCE_LOCK" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/support/PluginTestMain.cpp ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/core)
  target_link_libraries(${name} PRIVATE LogicNet LogicNetVision GTest::gtest opencv_imgproc opencv_imgcodecs ${T_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INET_BINARY_DIR="${PROJECT_BINARY_DIR}"
    INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}" INET_RUN="$<TARGET_FILE:inet-run>")
  inet_set_warnings(${name})
  add_dependencies(${name} inet_testblocks inet-run)
  if(T_RESOURCE_LOCK)  # tests that hold one resource of the machine (a loopback port) one at a time
    gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" RESOURCE_LOCK ${T_RESOURCE_LOCK}
      LABELS blocks DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" LABELS blocks DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Blocks that take their process down (Test/Crash), named by the crash report of inet-run.
inet_add_block_tests(inet_crash_tests SOURCES core/TestCrashReport.cpp core/TestFaults.cpp)

foreach(plugin io genicam imgproc photo ximgproc analysis segmentation shape features video detect measure scalar sync viz calib stereo pointcloud robot bag ros nets)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${plugin}/CMakeLists.txt)
    add_subdirectory(plugins/${plugin})
  endif()
endforeach()

add_subdirectory(remote)

if(INET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Designer, run for real under Xvfb (the offscreen platform cannot create OpenGL widgets):
# QTest GUI tests driven by mouse and keyboard, and the command line as docs/designer.md shows it.
if(TARGET imagenet_designer_lib)
  include(${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
endif()
if(TARGET imagenet-designer)
  add_test(NAME Gui.DesignerRunsTheTable4Net
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/check-designer.sh $<TARGET_FILE:imagenet-designer> $<TARGET_FILE:inet-run>
            ${PROJECT_SOURCE_DIR}/nets/gray-threshold.inet ${PROJECT_BINARY_DIR}/screenshots)
  set_tests_properties(Gui.DesignerRunsTheTable4Net PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;INET_PLUGIN_PATH=${INET_TEST_PLUGIN_DIR}")
endif()

# docs/blocks is generated from the blocks' own descriptions and must match them.
add_test(NAME Docs.BlockReferenceIsCurrent
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/check-block-docs.sh $<TARGET_FILE:inet-inspect> ${PROJECT_SOURCE_DIR}/docs/blocks)
