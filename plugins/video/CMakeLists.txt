inet_add_plugin(inet_video
  SOURCES VideoPlugin.cpp MotionBlocks.cpp FlowBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_video)
