inet_add_plugin(inet_calib
  SOURCES CalibPlugin.cpp DetectBlocks.cpp CalibrateBlocks.cpp CameraBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_calib3d opencv_aruco)
