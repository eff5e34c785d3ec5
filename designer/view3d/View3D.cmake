# The Designer's 3D viewer (OpenGL 3.3 core profile): read with include() from designer/CMakeLists.txt.
find_package(Qt6 6.4 REQUIRED COMPONENTS OpenGL)
target_sources(imagenet_designer_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Scene3D.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Scene3DCloud.cpp
  ${CMAKE_CURRENT_LIST_DIR}/OrbitCamera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/View3DWindow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/View3DPanel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Scene3D.h
  ${CMAKE_CURRENT_LIST_DIR}/OrbitCamera.h
  ${CMAKE_CURRENT_LIST_DIR}/View3DWindow.h
  ${CMAKE_CURRENT_LIST_DIR}/View3DPanel.h)
target_link_libraries(imagenet_designer_lib PUBLIC Qt6::OpenGL)
target_link_libraries(imagenet_designer_lib PRIVATE LogicNetPointCloud opencv_imgproc)
