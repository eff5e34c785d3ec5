inet_add_plugin(inet_ximgproc
  SOURCES
    XimgprocPlugin.cpp
    XimgprocCommon.cpp
    FilterBlocks.cpp
    SegmentationBlocks.cpp
    StructureBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_ximgproc)
