inet_add_plugin(inet_shape
  SOURCES ShapePlugin.cpp ContourBlocks.cpp ShapeBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc)
