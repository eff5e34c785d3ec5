# GStreamer's own library checks pipeline descriptions before OpenCV's GStreamer back-end plays
# them (OpenCV can hang on a description it cannot play).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0)
# GigE Vision cameras, opened by address.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

inet_add_plugin(inet_capture
  SOURCES CapturePlugin.cpp CaptureBlocks.cpp CaptureThread.cpp GStreamerSource.cpp GenICamCamera.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_videoio PkgConfig::GSTREAMER PkgConfig::ARAVIS Threads::Threads)
