# LogicNetRobot: the robot model blocks exchange (links, joints, forward kinematics), a header
# on Eigen and the poses of LogicNetVision. The robot plug-in registers its type.
add_library(LogicNetRobot INTERFACE)
add_library(ImageNets::Robot ALIAS LogicNetRobot)
target_include_directories(LogicNetRobot INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(LogicNetRobot INTERFACE LogicNetVision)
set_target_properties(LogicNetRobot PROPERTIES EXPORT_NAME Robot)
install(TARGETS LogicNetRobot EXPORT ImageNetsTargets)
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
