inet_add_block_tests(inet_viz_tests
  SOURCES TestViz.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d)
add_dependencies(inet_viz_tests inet_viz)
