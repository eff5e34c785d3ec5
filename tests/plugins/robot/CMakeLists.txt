if(NOT TARGET inet_robot)
  return()
endif()
inet_add_block_tests(inet_robot_tests
  SOURCES TestRobot.cpp
  LIBRARIES LogicNetPointCloud)
add_dependencies(inet_robot_tests inet_robot inet_io inet_imgproc inet_stereo inet_pointcloud)
