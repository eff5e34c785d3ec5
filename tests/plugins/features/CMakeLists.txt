inet_add_block_tests(inet_features_tests
  SOURCES TestFeatures.cpp
  LIBRARIES opencv_core opencv_features2d opencv_calib3d)
add_dependencies(inet_features_tests inet_features)
