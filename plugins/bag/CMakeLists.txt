# Record and replay in the ROS 1 bag format, with rosbag's own storage library (no ROS master
# needed). ROS's CMake configurations import Python modules that only Debian's own python3 has.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
find_package(rosbag_storage QUIET)
find_package(sensor_msgs QUIET)
find_package(geometry_msgs QUIET)
find_package(std_msgs QUIET)
find_package(PCL 1.13 QUIET COMPONENTS common)
if(NOT rosbag_storage_FOUND OR NOT sensor_msgs_FOUND OR NOT TARGET LogicNetPointCloud)
  message(STATUS "bag plug-in: rosbag_storage or the message packages are missing; not built")
  return()
endif()
# ROS 1's message headers do not compile as C++20: RosBag.cpp, the only file that includes
# them, is C++17 and includes nothing of the project's.
add_library(inet_bag_ros1 OBJECT RosBag.cpp)
set_target_properties(inet_bag_ros1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(inet_bag_ros1 SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS}
  ${PCL_INCLUDE_DIRS})
target_link_libraries(inet_bag_ros1 PRIVATE opencv_core opencv_imgproc Eigen3::Eigen)
inet_set_warnings(inet_bag_ros1)
inet_add_plugin(inet_bag
  SOURCES BagPlugin.cpp BagBlocks.cpp $<TARGET_OBJECTS:inet_bag_ros1>
  LIBRARIES LogicNetVision LogicNetRobot LogicNetPointCloud opencv_imgproc
            ${rosbag_storage_LIBRARIES} ${sensor_msgs_LIBRARIES})
# rosbag_storage_LIBRARIES lacks rostime and roscpp_serialization: sensor_msgs' variable has them.
