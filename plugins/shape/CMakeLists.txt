inet_add_plugin(inet_shape
  SOURCES ShapePlugin.cpp ContourBlocks.cpp ShapeBlocks.cpp
  LIBRARIES opencv_core opencv_imgproc)
