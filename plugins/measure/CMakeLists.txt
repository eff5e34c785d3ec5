inet_add_plugin(inet_measure
  SOURCES MeasurePlugin.cpp MeasureBlocks.cpp QualityBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc)
