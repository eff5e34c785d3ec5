# One folder a plug-in; each folder's CMakeLists.txt calls inet_add_plugin().
foreach(plugin io capture imgproc segmentation shape features video detect measure scalar sync viz calib stereo pointcloud robot bag)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
    add_subdirectory(${plugin})
  endif()
endforeach()
