# The 2D viewer's parts and the canvas minimap (read with include() from designer/CMakeLists.txt).
target_sources(imagenet_designer_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/PlotWidget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/HistogramWidget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Minimap.cpp)
