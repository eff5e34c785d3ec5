# ROS 1 messages as the project's values, shared by the bag plug-in (recordings) and the ros
# plug-in (live topics). ROS's CMake configurations import Python modules that only Debian's own
# python3 has. Not a plug-in: two static libraries linked into them.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "")
find_package(sensor_msgs QUIET)
find_package(geometry_msgs QUIET)
find_package(std_msgs QUIET)
find_package(cv_bridge QUIET)
find_package(PCL 1.13 QUIET COMPONENTS common)
if(NOT sensor_msgs_FOUND OR NOT geometry_msgs_FOUND OR NOT cv_bridge_FOUND OR NOT TARGET LogicNetPointCloud)
  message(STATUS "ROS 1 messages: sensor_msgs, geometry_msgs or cv_bridge missing; the bag and ros plug-ins are not built")
  return()
endif()
# cv_bridge's library itself: its CMake variable lists every OpenCV module, highgui among them,
# which loads Qt5 where the linker keeps what it is given (sanitizer builds, clang).
find_library(INET_CV_BRIDGE_LIBRARY cv_bridge PATHS ${cv_bridge_LIBRARY_DIRS} REQUIRED)

# The C++17 side: ROS 1's message headers do not compile as C++20 (std::allocator<void>::rebind).
add_library(inet_ros1_messages STATIC Convert.cpp)
set_target_properties(inet_ros1_messages PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(inet_ros1_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(inet_ros1_messages SYSTEM PUBLIC ${sensor_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS}
  ${cv_bridge_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_link_libraries(inet_ros1_messages PUBLIC opencv_core opencv_imgproc opencv_imgcodecs Eigen3::Eigen pcl_common
  ${INET_CV_BRIDGE_LIBRARY} ${sensor_msgs_LIBRARIES})
inet_set_warnings(inet_ros1_messages)

# The C++20 side: messages to and from values.
add_library(inet_ros1_values STATIC MessageValues.cpp)
set_target_properties(inet_ros1_values PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(inet_ros1_values PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(inet_ros1_values SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(inet_ros1_values PUBLIC LogicNet LogicNetVision LogicNetRobot LogicNetPointCloud opencv_core)
inet_set_warnings(inet_ros1_values)
