inet_add_plugin(inet_viz
  SOURCES VizPlugin.cpp VizCommon.cpp DrawBlocks.cpp ViewBlocks.cpp PlotBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_features2d)
