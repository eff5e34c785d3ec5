inet_add_plugin(inet_imgproc
  SOURCES ImgprocPlugin.cpp ColorBlocks.cpp FilterBlocks.cpp
  LIBRARIES opencv_imgproc)
