# The ImageNet Designer: the node editor. Qt Widgets on the core library; never computes on the
# GUI thread. Everything but main() is the library imagenet_designer_lib, which the program and
# the GUI tests (tests/gui) link.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent)

add_library(imagenet_designer_lib STATIC
  MainWindow.cpp
  Document.cpp
  DemosMenu.cpp
  Clipboard.cpp
  Autosave.cpp
  DiskWatch.cpp
  SubNetNavigator.cpp
  RunDisplay.cpp
  NetScene.cpp
  NetView.cpp
  PaletteWidget.cpp
  PropertyWidget.cpp
  RunController.cpp
  ViewerWidget.cpp
  Commands.cpp
  BlockSearchPopup.cpp
  ResultViews.cpp
  RemoteEngine.cpp
  EngineProcess.cpp
)
set_target_properties(imagenet_designer_lib PROPERTIES AUTOMOC ON)
# The 3D viewer (OpenGL core profile): its sources and libraries.
include(${CMAKE_CURRENT_SOURCE_DIR}/view3d/View3D.cmake OPTIONAL)
# The 2D viewer's parts (plots, histograms) and the minimap.
include(${CMAKE_CURRENT_SOURCE_DIR}/Viewer2D.cmake OPTIONAL)
target_include_directories(imagenet_designer_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imagenet_designer_lib PUBLIC LogicNet LogicNetVision LogicNetRobot LogicNetRemote Qt6::Widgets Qt6::Concurrent opencv_imgproc)
target_compile_definitions(imagenet_designer_lib PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inet_set_warnings(imagenet_designer_lib)

add_executable(imagenet-designer main.cpp)
set_target_properties(imagenet-designer PROPERTIES AUTOMOC ON)
target_link_libraries(imagenet-designer PRIVATE imagenet_designer_lib)
# Nets run in an inet-run child process (EngineProcess), found beside the Designer.
add_dependencies(imagenet-designer inet-run)
inet_set_warnings(imagenet-designer)
install(TARGETS imagenet-designer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
