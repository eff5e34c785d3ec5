# The ximgproc blocks, each checked against the same calls to plain OpenCV, their refusals of
# bad input, and the demo net nets/superpixels.inet (which needs the io and imgproc plug-ins).
inet_add_block_tests(inet_ximgproc_tests
  SOURCES TestXimgproc.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_ximgproc)
add_dependencies(inet_ximgproc_tests inet_ximgproc inet_io inet_imgproc)
