# LogicNet: the core library. QtCore only (plug-in loading); never QtGui or QtWidgets.
add_library(LogicNet SHARED
  src/Block.cpp
  src/BlockInfo.cpp
  src/BlockRegistry.cpp
  src/Checks.cpp
  src/CoreBlocks.cpp
  src/Events.cpp
  src/Executor.cpp
  src/FeedbackDriver.cpp
  src/NetMirror.cpp
  src/Plan.cpp
  src/RunData.cpp
  src/Scheduler.cpp
  src/FeedbackController.cpp
  src/feedback/BisectStrategy.cpp
  src/feedback/FeedbackStrategy.cpp
  src/feedback/FeedbackStrategyRegistry.cpp
  src/feedback/GoldenStrategy.cpp
  src/feedback/NelderMeadStrategy.cpp
  src/feedback/SweepStrategy.cpp
  src/Memory.cpp
  src/Net.cpp
  src/NetFile.cpp
  src/Param.cpp
  src/PluginManager.cpp
  src/Session.cpp
  src/SubNetSplit.cpp
  src/Threads.cpp
  src/Types.cpp
  src/Value.cpp
)
add_library(ImageNets::LogicNet ALIAS LogicNet)
target_include_directories(LogicNet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(LogicNet
  PUBLIC Qt6::Core opencv_core Eigen3::Eigen
  PRIVATE TBB::tbb tinyxml2::tinyxml2 ${CMAKE_DL_LIBS})
target_compile_definitions(LogicNet PRIVATE INET_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
set_target_properties(LogicNet PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME LogicNet)
inet_set_warnings(LogicNet)

# The point-cloud payload type, for the code that uses clouds (a header: PCL's common module).
find_package(PCL 1.13 QUIET COMPONENTS common)
if(PCL_FOUND)
  add_library(LogicNetPointCloud INTERFACE)
  add_library(ImageNets::PointCloud ALIAS LogicNetPointCloud)
  target_link_libraries(LogicNetPointCloud INTERFACE LogicNet ${PCL_COMMON_LIBRARIES})
  target_include_directories(LogicNetPointCloud SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})

  # Point cloud files (PCD, PLY) through PCL's io module, for the code that reads or writes
  # them (the point cloud plug-in, inet-run --save): libpcl_io brings VTK (but no Qt) into the
  # process, so the payload above does not link it. PCL's CMake package would add VTK's targets
  # and Qt5::Core with them for 'io'; the library itself needs neither, so it is linked by file.
  find_library(INET_PCL_IO pcl_io REQUIRED)
  add_library(LogicNetCloudFiles STATIC
    src/CloudFiles.cpp
    src/cloud/CloudFromBlob.cpp
    src/cloud/CloudText.cpp
    src/cloud/PcdCheck.cpp
    src/cloud/PlyCheck.cpp
    src/cloud/QuietPclConsole.cpp)
  add_library(ImageNets::CloudFiles ALIAS LogicNetCloudFiles)
  set_target_properties(LogicNetCloudFiles PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(LogicNetCloudFiles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(LogicNetCloudFiles PUBLIC LogicNetPointCloud PRIVATE ${INET_PCL_IO})
  inet_set_warnings(LogicNetCloudFiles)
endif()

install(TARGETS LogicNet EXPORT ImageNetsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(tools)
