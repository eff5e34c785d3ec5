inet_add_plugin(inet_features
  SOURCES FeaturesPlugin.cpp CornerBlocks.cpp DescriptorBlocks.cpp MatchBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_features2d opencv_calib3d)
