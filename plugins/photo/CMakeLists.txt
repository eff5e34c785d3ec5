inet_add_plugin(inet_photo
  SOURCES
    PhotoPlugin.cpp
    PhotoCommon.cpp
    DenoiseBlocks.cpp
    InpaintBlocks.cpp
    RenderBlocks.cpp
    ToneBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_photo opencv_xphoto)
