# The ImageNet Designer: the node editor. Qt Widgets on the core library; never computes on the
# GUI thread.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent)

add_executable(imagenet-designer
  main.cpp
  MainWindow.cpp
  NetScene.cpp
  NetView.cpp
  PaletteWidget.cpp
  PropertyWidget.cpp
  RunController.cpp
  ViewerWidget.cpp
  Commands.cpp
)
set_target_properties(imagenet-designer PROPERTIES AUTOMOC ON)
target_link_libraries(imagenet-designer PRIVATE LogicNet inet_valuewriter Qt6::Widgets Qt6::Concurrent opencv_imgproc)
target_compile_definitions(imagenet-designer PRIVATE INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
inet_set_warnings(imagenet-designer)
install(TARGETS imagenet-designer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
