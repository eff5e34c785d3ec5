inet_add_plugin(inet_segmentation
  SOURCES SegmentationPlugin.cpp ThresholdBlocks.cpp
  LIBRARIES opencv_imgproc)
