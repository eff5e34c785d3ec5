# GStreamer pipelines are played with GStreamer's own appsink API, which can wait with a
# timeout (OpenCV's GStreamer back-end cannot: a stalled source would hang the net).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-video-1.0)
# GigE Vision cameras, opened by address.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

inet_add_plugin(inet_capture
  SOURCES CapturePlugin.cpp CaptureBlocks.cpp GStreamerSource.cpp GenICamCamera.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_videoio PkgConfig::GSTREAMER PkgConfig::ARAVIS Threads::Threads)
