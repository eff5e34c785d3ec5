# The 2D viewer's parts, the canvas minimap and the event log (read with include() from designer/CMakeLists.txt).
target_sources(imagenet_designer_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/PlotWidget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/HistogramWidget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Minimap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EventLogWidget.cpp)
