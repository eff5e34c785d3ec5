inet_add_block_tests(inet_video_tests
  SOURCES TestVideo.cpp
  LIBRARIES opencv_core opencv_video opencv_videoio)
add_dependencies(inet_video_tests inet_video)
