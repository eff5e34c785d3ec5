inet_add_plugin(inet_segmentation
  SOURCES SegmentationPlugin.cpp ThresholdBlocks.cpp RegionBlocks.cpp EdgeBlocks.cpp HoughBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc)
