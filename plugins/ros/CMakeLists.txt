# ROS 1 topics as blocks, through roscpp and tf2 (plain CMake, no catkin workspace).
find_package(roscpp QUIET)
# tf2_ros's CMake configuration needs catkin (through actionlib's messages): its library and
# headers are found directly.
find_library(INET_TF2_ROS_LIBRARY tf2_ros)
find_library(INET_TF2_LIBRARY tf2)
find_path(INET_TF2_ROS_INCLUDE_DIR tf2_ros/buffer.h)
if(NOT roscpp_FOUND OR NOT INET_TF2_ROS_LIBRARY OR NOT INET_TF2_LIBRARY OR NOT INET_TF2_ROS_INCLUDE_DIR
   OR NOT TARGET inet_ros1_messages)
  message(STATUS "ros plug-in: roscpp, tf2_ros or the ROS 1 message packages are missing; not built")
  return()
endif()
# The node (RosNode.cpp) includes roscpp: C++17 like ../ros1/Convert.cpp. A shared library:
# the plug-in and inet-ros in one process share one node.
find_path(INET_DIAGNOSTIC_MSGS_INCLUDE_DIR diagnostic_msgs/DiagnosticArray.h)
add_library(inet_ros_node SHARED RosNode.cpp)
set_target_properties(inet_ros_node PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN")
install(TARGETS inet_ros_node LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
target_include_directories(inet_ros_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(inet_ros_node SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS} ${INET_TF2_ROS_INCLUDE_DIR}
  ${INET_DIAGNOSTIC_MSGS_INCLUDE_DIR})
target_link_libraries(inet_ros_node PUBLIC inet_ros1_messages ${roscpp_LIBRARIES} ${INET_TF2_ROS_LIBRARY} ${INET_TF2_LIBRARY})
inet_set_warnings(inet_ros_node)
inet_add_plugin(inet_ros
  SOURCES RosPlugin.cpp RosBlocks.cpp
  LIBRARIES LogicNetVision inet_ros1_values inet_ros_node)

# inet-ros: a net as a ROS node.
add_executable(inet-ros inet-ros.cpp)
target_link_libraries(inet-ros PRIVATE LogicNet LogicNetVision inet_ros1_values inet_ros_node)
inet_set_warnings(inet-ros)
add_dependencies(inet-ros inet_ros)
install(TARGETS inet-ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The ROS package "imagenets" (launch files name inet-ros by it): share/imagenets holds its
# manifest and a link to inet-ros, in the build tree and installed. ROS finds packages in
# /usr/share, and in the folders of ROS_PACKAGE_PATH (the tests give it the build tree's share).
set(INET_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/share/imagenets)
configure_file(package.xml.in ${INET_ROS_PACKAGE_DIR}/package.xml @ONLY)
add_custom_command(TARGET inet-ros POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:inet-ros> ${INET_ROS_PACKAGE_DIR}/inet-ros)
install(FILES ${INET_ROS_PACKAGE_DIR}/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/imagenets)
install(CODE "file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/imagenets\")
  file(CREATE_LINK ../../${CMAKE_INSTALL_BINDIR}/inet-ros
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/imagenets/inet-ros\" SYMBOLIC)")
