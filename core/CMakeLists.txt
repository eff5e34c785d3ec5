# LogicNet: the engine (nets, plans, executor, files, plug-in loading, values and their types).
# QtCore only (plug-in loading); never QtGui or QtWidgets, and no OpenCV, Eigen or PCL: the
# vocabularies blocks exchange are the libraries of vision/, cloud/ and robot/.
add_library(LogicNet SHARED
  src/Block.cpp
  src/BlockInfo.cpp
  src/BlockRegistry.cpp
  src/CoreBlocks.cpp
  src/CrashReport.cpp
  src/DataPath.cpp
  src/Events.cpp
  src/ForEachBlock.cpp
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
  src/PluginScan.cpp
  src/Session.cpp
  src/SubNetSplit.cpp
  src/Threads.cpp
  src/Lists.cpp
  src/Types.cpp
  src/Value.cpp
  src/ReadFile.cpp
)
add_library(ImageNets::LogicNet ALIAS LogicNet)
target_include_directories(LogicNet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(LogicNet
  PUBLIC Qt6::Core
  PRIVATE TBB::tbb tinyxml2::tinyxml2 ${CMAKE_DL_LIBS})
target_compile_definitions(LogicNet PRIVATE INET_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  INET_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/imagenets/data")
set_target_properties(LogicNet PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME LogicNet)
inet_set_warnings(LogicNet)

install(TARGETS LogicNet EXPORT ImageNetsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(vision)
add_subdirectory(robot)
add_subdirectory(cloud)
add_subdirectory(remote)
add_subdirectory(tools)
