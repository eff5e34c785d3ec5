inet_add_plugin(inet_analysis
  SOURCES
    AnalysisPlugin.cpp
    AnalysisCommon.cpp
    BackgroundBlocks.cpp
    SaliencyBlocks.cpp
    HashBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_bgsegm opencv_saliency opencv_img_hash)
