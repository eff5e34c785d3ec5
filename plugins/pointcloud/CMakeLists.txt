# The point cloud plug-in: PCL's filters, features, segmentation and search, without
# visualization. PCD and PLY files are read and written through PCL's io module by
# LogicNetCloudFiles (core/src/CloudFiles.cpp).
#
# PCL's CMake package resolves the optional VTK dependency of its 'features' and
# 'segmentation' components (through the header-only '2d'), and Debian's VTK brings Qt5::Core
# into the targets that link them. Their shared libraries themselves need neither VTK nor Qt,
# so those two are linked by file; the other components come from the package.
find_package(PCL 1.13 REQUIRED COMPONENTS common filters sample_consensus search kdtree)
find_library(INET_PCL_FEATURES pcl_features REQUIRED)
find_library(INET_PCL_SEGMENTATION pcl_segmentation REQUIRED)
set(INET_PCL_LIBS ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
  ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${INET_PCL_FEATURES} ${INET_PCL_SEGMENTATION}
  CACHE INTERNAL "PCL libraries of the point cloud plug-in (io comes with LogicNetCloudFiles)")
inet_add_plugin(inet_pointcloud
  SOURCES PointCloudPlugin.cpp FileBlocks.cpp FilterBlocks.cpp SegmentBlocks.cpp SceneBlocks.cpp
  LIBRARIES LogicNetCloudFiles LogicNetVision opencv_core opencv_imgproc opencv_calib3d ${INET_PCL_LIBS})
target_include_directories(inet_pointcloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
