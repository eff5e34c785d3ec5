# Stereo depth: block matching, semi-global matching, disparity filters, depth, colour maps
# and coloured point clouds. The cloud block needs PCL's point type (LogicNetPointCloud).
if(NOT TARGET LogicNetPointCloud)
  message(STATUS "stereo plug-in skipped: PCL (common) not found")
  return()
endif()
inet_add_plugin(inet_stereo
  SOURCES StereoPlugin.cpp StereoCommon.cpp MatchBlocks.cpp FilterBlocks.cpp DepthBlocks.cpp CloudBlocks.cpp
  LIBRARIES LogicNetVision opencv_core opencv_imgproc opencv_calib3d opencv_ximgproc LogicNetPointCloud)
