if(NOT TARGET inet_stereo)
  return()
endif()
inet_add_block_tests(inet_stereo_tests
  SOURCES TestStereoBlocks.cpp TestStereoNet.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_ximgproc LogicNetPointCloud)
add_dependencies(inet_stereo_tests inet_stereo inet_io inet_imgproc)
