inet_add_plugin(inet_io
  SOURCES IoPlugin.cpp ImageFileBlocks.cpp
  LIBRARIES opencv_imgcodecs opencv_imgproc)
