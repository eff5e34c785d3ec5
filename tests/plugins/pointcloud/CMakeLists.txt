# The point cloud plug-in's tests. The test executable calls PCL's io module itself, to write
# the files the project's reader must read and to read back what its writer wrote. PCL's CMake package would pull in
# VTK (and Qt5::Core with it) for 'io', 'features' and 'segmentation'; their libraries do not
# need it, so those are linked by file.
find_package(PCL 1.13 REQUIRED COMPONENTS common filters sample_consensus search kdtree)
find_library(INET_PCL_IO pcl_io REQUIRED)
find_library(INET_PCL_FEATURES pcl_features REQUIRED)
find_library(INET_PCL_SEGMENTATION pcl_segmentation REQUIRED)
inet_add_block_tests(inet_pointcloud_tests
  SOURCES TestCloudFiles.cpp TestCloudFileFields.cpp TestCloudFilesMalformed.cpp TestCloudBlocks.cpp TestTableObjects.cpp
  LIBRARIES LogicNetCloudFiles opencv_core opencv_calib3d ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES}
    ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
    ${INET_PCL_IO} ${INET_PCL_FEATURES} ${INET_PCL_SEGMENTATION})
target_include_directories(inet_pointcloud_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_include_directories(inet_pointcloud_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/pointcloud)
add_dependencies(inet_pointcloud_tests inet_pointcloud)
