inet_add_block_tests(inet_measure_tests
  SOURCES TestMeasure.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs)
add_dependencies(inet_measure_tests inet_measure)
