inet_add_plugin(inet_io
  SOURCES IoPlugin.cpp ImageFileBlocks.cpp FileListBlocks.cpp StreamBlocks.cpp PatternBlocks.cpp TableBlocks.cpp
  LIBRARIES LogicNetVision opencv_imgcodecs opencv_imgproc)
