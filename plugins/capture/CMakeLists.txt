inet_add_plugin(inet_capture
  SOURCES CapturePlugin.cpp CaptureBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_videoio)
