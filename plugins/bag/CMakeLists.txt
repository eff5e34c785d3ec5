# Record and replay in the ROS 1 bag format, with rosbag's own storage library (no ROS master
# needed); the messages are converted by ../ros1.
find_package(rosbag_storage QUIET)
if(NOT rosbag_storage_FOUND OR NOT TARGET inet_ros1_messages)
  message(STATUS "bag plug-in: rosbag_storage or the ROS 1 message packages are missing; not built")
  return()
endif()
# RosBag.cpp includes ROS 1's headers: C++17 like ../ros1/Convert.cpp, and no header of the project's.
add_library(inet_bag_ros1 OBJECT RosBag.cpp)
set_target_properties(inet_bag_ros1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(inet_bag_ros1 SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS})
target_link_libraries(inet_bag_ros1 PRIVATE inet_ros1_messages)
inet_set_warnings(inet_bag_ros1)
inet_add_plugin(inet_bag
  SOURCES BagPlugin.cpp BagBlocks.cpp $<TARGET_OBJECTS:inet_bag_ros1>
  LIBRARIES LogicNetVision LogicNetRobot LogicNetPointCloud opencv_imgproc inet_ros1_values inet_ros1_messages
            ${rosbag_storage_LIBRARIES})
# rosbag_storage_LIBRARIES lacks rostime and roscpp_serialization: sensor_msgs' variable (through
# inet_ros1_messages) has them.
