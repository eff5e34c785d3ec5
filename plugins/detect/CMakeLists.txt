inet_add_plugin(inet_detect
  SOURCES DetectPlugin.cpp DetectBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_objdetect opencv_aruco opencv_wechat_qrcode)
