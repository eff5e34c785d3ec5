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

# A net as the work of a node (NetNode.h), for inet-ros and the nodelet.
add_library(inet_ros_net SHARED NetNode.cpp)
set_target_properties(inet_ros_net PROPERTIES CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN")
target_link_libraries(inet_ros_net PUBLIC inet_ros_node PRIVATE LogicNet LogicNetVision inet_ros1_values)
inet_set_warnings(inet_ros_net)
install(TARGETS inet_ros_net LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# inet-ros: a net as a ROS node.
add_executable(inet-ros inet-ros.cpp)
target_link_libraries(inet-ros PRIVATE LogicNet LogicNetVision inet_ros_net)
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

# imagenets/NetNodelet: nets in a nodelet manager. nodelet's CMake configuration needs catkin
# (through bondcpp): its library and headers are found directly.
find_library(INET_NODELET_LIBRARY nodeletlib)
find_path(INET_NODELET_INCLUDE_DIR nodelet/nodelet.h)
find_path(INET_PLUGINLIB_INCLUDE_DIR pluginlib/class_list_macros.hpp PATH_SUFFIXES pluginlib)
find_path(INET_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_library(INET_CLASS_LOADER_LIBRARY class_loader)
# (Debian's class_loader includes rcpputils and rcutils, from their own folders.)
find_path(INET_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(INET_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils)
if(INET_NODELET_LIBRARY AND INET_NODELET_INCLUDE_DIR AND INET_PLUGINLIB_INCLUDE_DIR AND INET_CLASS_LOADER_LIBRARY
   AND INET_CLASS_LOADER_INCLUDE_DIR AND INET_RCPPUTILS_INCLUDE_DIR AND INET_RCUTILS_INCLUDE_DIR)
  add_library(inet_nodelet SHARED NetNodelet.cpp)
  set_target_properties(inet_nodelet PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN")
  target_include_directories(inet_nodelet SYSTEM PRIVATE ${roscpp_INCLUDE_DIRS} ${INET_NODELET_INCLUDE_DIR}
    ${INET_PLUGINLIB_INCLUDE_DIR} ${INET_CLASS_LOADER_INCLUDE_DIR} ${INET_RCPPUTILS_INCLUDE_DIR} ${INET_RCUTILS_INCLUDE_DIR})
  target_link_libraries(inet_nodelet PRIVATE inet_ros_net ${INET_NODELET_LIBRARY} ${INET_CLASS_LOADER_LIBRARY}
    ${roscpp_LIBRARIES})
  inet_set_warnings(inet_nodelet)
  install(TARGETS inet_nodelet LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # pluginlib finds the library by a path relative to the package's folder (share/imagenets).
  set(INET_NODELET_PLUGIN ../../lib/libinet_nodelet)
  configure_file(nodelet_plugins.xml.in ${INET_ROS_PACKAGE_DIR}/nodelet_plugins.xml @ONLY)
  set(INET_NODELET_PLUGIN ../../${CMAKE_INSTALL_LIBDIR}/libinet_nodelet)
  configure_file(nodelet_plugins.xml.in ${CMAKE_CURRENT_BINARY_DIR}/installed/nodelet_plugins.xml @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/installed/nodelet_plugins.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/imagenets)
  add_dependencies(inet-ros inet_nodelet)
else()
  message(STATUS "ros plug-in: nodelet or pluginlib missing; the nodelet imagenets/NetNodelet is not built")
endif()
