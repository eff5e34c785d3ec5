# LogicNetVision: the image-processing vocabulary blocks exchange (images and matrices as
# cv::Mat, points, shapes, histograms, camera models, poses) with their types' descriptions,
# files and views, and the input checks for block authors. Its types register themselves when
# the library is loaded.
add_library(LogicNetVision SHARED src/Checks.cpp src/VisionTypes.cpp src/OpenCvThreads.cpp src/CameraFile.cpp)
add_library(ImageNets::Vision ALIAS LogicNetVision)
target_include_directories(LogicNetVision PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(LogicNetVision PUBLIC LogicNet opencv_core Eigen3::Eigen PRIVATE opencv_imgcodecs TBB::tbb tinyxml2::tinyxml2)
set_target_properties(LogicNetVision PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME Vision)
inet_set_warnings(LogicNetVision)
install(TARGETS LogicNetVision EXPORT ImageNetsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
