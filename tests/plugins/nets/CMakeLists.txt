# Every demo net in nets/ runs here and its results are checked against plain OpenCV.
inet_add_block_tests(inet_net_tests SOURCES TestDemoNets.cpp TestFeedbackNets.cpp
  LIBRARIES opencv_features2d opencv_calib3d opencv_objdetect opencv_video opencv_videoio)
# Every demo net runs here: every product plug-in must be built first (the sanitizer builds
# build only the test programs they name).
add_dependencies(inet_net_tests inet_plugins)
