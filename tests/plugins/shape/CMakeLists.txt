inet_add_block_tests(inet_shape_tests
  SOURCES TestContours.cpp TestShapes.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs)
add_dependencies(inet_shape_tests inet_shape inet_segmentation)
