# The photo blocks, each checked against the same calls to plain OpenCV, their refusals of bad
# input, and the demo net nets/photo-restore.inet (which needs the io plug-in's blocks).
inet_add_block_tests(inet_photo_tests
  SOURCES TestPhoto.cpp
  LIBRARIES opencv_core opencv_imgproc opencv_imgcodecs opencv_photo opencv_xphoto)
add_dependencies(inet_photo_tests inet_photo inet_io)
