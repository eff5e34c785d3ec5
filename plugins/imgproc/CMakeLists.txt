inet_add_plugin(inet_imgproc
  SOURCES
    ImgprocPlugin.cpp
    ImgprocCommon.cpp
    ImgprocFunctions.cpp
    ColorBlocks.cpp
    GeometryBlocks.cpp
    ArithmeticBlocks.cpp
    FilterBlocks.cpp
    MorphologyBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc)
