inet_add_block_tests(inet_calib_tests
  SOURCES TestCalib.cpp TestCalibNets.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco)
add_dependencies(inet_calib_tests inet_calib inet_io)
