# The CMake package that robot applications and out-of-tree plug-ins use:
#   find_package(ImageNets REQUIRED)                          # or COMPONENTS PointCloud
#   target_link_libraries(app PRIVATE ImageNets::LogicNet ImageNets::Vision)
#   inet_add_plugin(myblocks SOURCES ... LIBRARIES ImageNets::Vision)
# Targets: LogicNet (the engine), Vision (images, points, cameras, poses, checks), Robot (robot
# models), Remote (the engine service and its client); with the PointCloud component, PointCloud
# (cloud payloads) and CloudFiles (PCD, PLY).
include(CMakePackageConfigHelpers)
set(INET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ImageNets)
install(EXPORT ImageNetsTargets NAMESPACE ImageNets:: DESTINATION ${INET_CMAKE_DIR})
if(TARGET LogicNetPointCloud)
  install(EXPORT ImageNetsPointCloudTargets NAMESPACE ImageNets:: DESTINATION ${INET_CMAKE_DIR})
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ImageNetsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ImageNetsConfig.cmake INSTALL_DESTINATION ${INET_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ImageNetsConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ImageNetsConfig.cmake ${PROJECT_BINARY_DIR}/ImageNetsConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/InetPlugin.cmake DESTINATION ${INET_CMAKE_DIR})
