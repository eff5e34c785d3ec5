# One folder a plug-in; each folder's CMakeLists.txt calls inet_add_plugin() (ros1 holds the
# ROS 1 message conversions the bag and ros plug-ins share).
foreach(plugin io capture imgproc photo ximgproc analysis segmentation shape features video detect measure scalar sync viz calib stereo pointcloud robot ros1 bag ros)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
    add_subdirectory(${plugin})
  endif()
endforeach()
