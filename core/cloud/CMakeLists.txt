# Point clouds, in two libraries so that code that only shows or processes clouds does not load
# PCL's io module (it brings VTK, though no Qt):
#  - LogicNetPointCloud: the cloud payloads (pcl::PointCloud<pcl::PointXYZRGB> and lists of
#    them) and their types' descriptions and 3D views, registered when the library is loaded;
#  - LogicNetCloudFiles: PCD and PLY files through PCL's io module, and the cloud types' file
#    formats (inet-run --save), added to the types when the library is loaded.
# Exported as the package's PointCloud component: find_package(ImageNets COMPONENTS PointCloud).
find_package(PCL 1.13 QUIET COMPONENTS common)
if(NOT PCL_FOUND)
  return()
endif()
add_library(LogicNetPointCloud SHARED src/CloudTypes.cpp)
add_library(ImageNets::PointCloud ALIAS LogicNetPointCloud)
target_include_directories(LogicNetPointCloud PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(LogicNetPointCloud SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(LogicNetPointCloud PUBLIC LogicNet ${PCL_COMMON_LIBRARIES})
set_target_properties(LogicNetPointCloud PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME PointCloud)
inet_set_warnings(LogicNetPointCloud)

# PCL's CMake package would add VTK's targets and Qt5::Core with them for 'io'; the library
# itself needs neither, so it is linked by file.
find_library(INET_PCL_IO pcl_io REQUIRED)
add_library(LogicNetCloudFiles SHARED
  src/CloudFiles.cpp
  src/CloudFormats.cpp
  src/CloudFromBlob.cpp
  src/CloudText.cpp
  src/PcdCheck.cpp
  src/PlyCheck.cpp
  src/QuietPclConsole.cpp)
add_library(ImageNets::CloudFiles ALIAS LogicNetCloudFiles)
target_include_directories(LogicNetCloudFiles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(LogicNetCloudFiles PUBLIC LogicNetPointCloud PRIVATE ${INET_PCL_IO})
set_target_properties(LogicNetCloudFiles PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME CloudFiles)
inet_set_warnings(LogicNetCloudFiles)

install(TARGETS LogicNetPointCloud LogicNetCloudFiles EXPORT ImageNetsPointCloudTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
